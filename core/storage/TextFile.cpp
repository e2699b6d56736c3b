#include "core/storage/TextFile.h"

#include "core/storage/ImportError.h"

namespace sare::storage {

namespace {
constexpr qint64 kProgressStepBytes = 4 * 1024 * 1024;
}

TextFile::TextFile(const QString &path) : m_file(path)
{
    if (!m_file.open(QIODevice::ReadOnly))
        throw ImportError::inFile(path, QStringLiteral("cannot open: %1").arg(m_file.errorString()));
    const qint64 size = m_file.size();
    if (size <= 0) {
        // Pipes and special files report 0: read what is there before calling it empty.
        m_copy = m_file.readAll();
        if (m_copy.isEmpty())
            throw ImportError::inFile(path, QStringLiteral("file is empty"));
        m_bytes = std::string_view(m_copy.constData(), std::size_t(m_copy.size()));
        return;
    }
    if (const uchar *mapped = m_file.map(0, size)) {
        m_bytes = std::string_view(reinterpret_cast<const char *>(mapped), std::size_t(size));
        return;
    }
    m_copy = m_file.readAll();
    if (m_copy.size() != size)
        throw ImportError::inFile(path, QStringLiteral("read error: %1").arg(m_file.errorString()));
    m_bytes = std::string_view(m_copy.constData(), std::size_t(m_copy.size()));
}

ProgressReporter::ProgressReporter(const ImportProgress &callback, qint64 total, QString file)
    : m_callback(callback), m_total(total), m_next(callback ? kProgressStepBytes : total + 1),
      m_file(std::move(file))
{
}

void ProgressReporter::report(qint64 done)
{
    if (!m_callback)
        return;
    m_next = done + kProgressStepBytes;
    if (!m_callback(done, m_total))
        throw ImportError::cancelled(m_file);
}

} // namespace sare::storage
