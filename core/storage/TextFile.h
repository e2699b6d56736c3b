#pragma once
// A whole input file as one byte range: memory-mapped when the system allows,
// read fully otherwise. Text importers parse straight from these bytes.

#include "core/storage/ImportOptions.h"

#include <QByteArray>
#include <QFile>
#include <string_view>

namespace sare::storage {

class TextFile {
public:
    // Throws ImportError when the file cannot be opened or read, or is empty.
    explicit TextFile(const QString &path);
    TextFile(const TextFile &) = delete;
    TextFile &operator=(const TextFile &) = delete;

    std::string_view bytes() const { return m_bytes; }

private:
    QFile m_file;
    QByteArray m_copy; // used when mapping fails
    std::string_view m_bytes;
};

// Calls the caller's progress callback every few megabytes; throws
// ImportError::cancelled when it returns false.
class ProgressReporter {
public:
    ProgressReporter(const ImportProgress &callback, qint64 total, QString file);
    void update(qint64 done)
    {
        if (done >= m_next)
            report(done);
    }
    void finish() { report(m_total); }

private:
    void report(qint64 done);

    const ImportProgress &m_callback;
    qint64 m_total;
    qint64 m_next;
    QString m_file;
};

} // namespace sare::storage
