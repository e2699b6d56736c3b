#pragma once
// A whole input as one byte range, read exactly once: a regular file is
// memory-mapped (read fully if mapping fails); a pipe, FIFO, device or stdin
// ("-") is read into memory up to ImportOptions::maxStreamBytes, so format
// sniffing and parsing see the same bytes and nothing is consumed twice.
// Text importers parse straight from these bytes, the mapped ones through a
// MappedReadWindow so that only the part being read is resident.

#include "core/storage/ImportOptions.h"

#include <QByteArray>
#include <QFile>
#include <string_view>

namespace sare::storage {

class TextFile {
public:
    static constexpr const char *kStdinPath = "-";

    // Throws ImportError when the input cannot be opened or read, is empty, is
    // over a limit, or is a stream whose first bytes are binary but not EDF
    // (/dev/zero, say: refused at once rather than read until the limit).
    explicit TextFile(const QString &path, const ImportOptions &options = {});
    TextFile(const TextFile &) = delete;
    TextFile &operator=(const TextFile &) = delete;

    std::string_view bytes() const { return m_bytes; }
    // "-" is shown as "<stdin>"; every other path as given.
    const QString &name() const { return m_name; }
    // False for pipes, FIFOs, devices and stdin: readers that need to open
    // the path again (EDFlib) cannot read those.
    bool isRegularFile() const { return m_regular; }
    // True when bytes() is a read-only mapping of the file (MappedReadWindow
    // may drop its pages); false for a copy in memory.
    bool isMapped() const { return m_mapped; }

    static QString displayName(const QString &path);

private:
    void readStream(int fd, const ImportOptions &options);

    QString m_name;
    QFile m_file;
    QByteArray m_copy; // a stream's bytes, or a file that could not be mapped
    std::string_view m_bytes;
    bool m_regular = true;
    bool m_mapped = false;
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
