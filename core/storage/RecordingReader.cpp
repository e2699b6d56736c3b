#include "core/storage/RecordingReader.h"

#include "core/storage/CsvReader.h"
#include "core/storage/EdfReader.h"
#include "core/storage/ImportError.h"
#include "core/storage/LabChartTextReader.h"
#include "core/storage/TextFile.h"

#include <QFile>
#include <QFileInfo>
#include <QStringList>

namespace sare::storage {

namespace {
constexpr qint64 kSniffBytes = 64 * 1024;
}

RecordingReader::RecordingReader(ImportOptions options) : m_options(std::move(options)) {}

Recording RecordingReader::read(const QString &path) const
{
    return reportingOutOfMemory(TextFile::displayName(path), [&] {
        // One read of the input serves sniffing and parsing, so a pipe or stdin
        // is not half consumed by the sniffing (a regular file is only mapped here).
        const TextFile file(path, m_options);
        const std::string_view bytes = file.bytes();
        const ImportFormat format = m_options.format == ImportFormat::Auto
                                        ? detectFormat(bytes.substr(0, std::size_t(kSniffBytes)), file.name())
                                        : m_options.format;
        switch (format) {
        case ImportFormat::Edf:
            if (!file.isRegularFile())
                throw ImportError::inFile(file.name(),
                                          QStringLiteral("EDF cannot be read from a pipe or device "
                                                         "(EDFlib opens the file by name); save "
                                                         "it to a file first"));
            return EdfReader(m_options).read(path);
        case ImportFormat::LabChart: return LabChartTextReader(m_options).parse(file);
        case ImportFormat::Csv:
        case ImportFormat::Auto: break;
        }
        return CsvReader(m_options).parse(file);
    });
}

ImportFormat RecordingReader::detectFormat(const QString &path)
{
    QFile file(path);
    if (!file.exists())
        throw ImportError::inFile(path, QStringLiteral("no such file"));
    if (!file.open(QIODevice::ReadOnly))
        throw ImportError::inFile(path, QStringLiteral("cannot open: %1").arg(file.errorString()));
    const QByteArray head = file.read(kSniffBytes);
    if (head.isEmpty())
        throw ImportError::inFile(path, QStringLiteral("file is empty"));
    return detectFormat(std::string_view(head.constData(), std::size_t(head.size())), path);
}

ImportFormat RecordingReader::detectFormat(std::string_view head, const QString &fileName)
{
    if (EdfReader::looksLikeEdf(head))
        return ImportFormat::Edf;
    const QString suffix = QFileInfo(fileName).suffix().toLower();
    if (suffix == QLatin1String("edf"))
        return ImportFormat::Edf;
    if (LabChartTextReader::looksLikeLabChart(head))
        return ImportFormat::LabChart;
    if (head.find('\0') != std::string_view::npos)
        throw ImportError::inFile(fileName, QStringLiteral("binary content that is neither EDF nor text "
                                                           "(LabChart text export, CSV)"));
    return ImportFormat::Csv;
}

const Channel &RecordingReader::requireChannel(const Recording &recording, const QString &nameOrIndex)
{
    if (const Channel *c = recording.findChannel(nameOrIndex))
        return *c;
    QStringList names;
    for (const Channel &c : recording.channels)
        names << QStringLiteral("'%1'").arg(c.name);
    throw ImportError::inFile(recording.sourcePath,
                              recording.channels.empty()
                                  ? QStringLiteral("no such channel: the file has no signals")
                                  : QStringLiteral("no such channel; the file has %1 (or a number 1 to %2)")
                                        .arg(names.join(QStringLiteral(", ")))
                                        .arg(recording.channels.size()),
                              nameOrIndex);
}

} // namespace sare::storage
