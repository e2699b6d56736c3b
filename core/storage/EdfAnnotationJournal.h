#pragma once
// Sidecar journal of a recording's annotations (FILE.edf.events).
//
// EDFlib 1.23 keeps annotations in memory and writes them into the "EDF
// Annotations" signal only in edfclose_file(), so a killed recorder would lose
// every one of them. The recorder therefore also appends each annotation here
// with one write(2) the moment it is made; EdfRecovery merges the journal
// back into the EDF+ file. One line per annotation, UTF-8:
//   A <onset, 100 us units> <duration, 100 us units or -1> <percent-encoded text>
// A line cut short by a kill (no trailing newline) is ignored on reading.
// The first line after the title may be
//   H <the EDF+ header the recording will have, hex>
// written with the title in one write(2) before the EDF file exists: EDFlib
// writes its header only with the first data record, so after a kill in the
// first second this is the only description of the signals recovery has.

#include "core/storage/CreatedFile.h"

#include <QByteArray>
#include <QString>
#include <QtGlobal>
#include <vector>

namespace sare::storage {

struct EdfAnnotationEntry {
    qint64 onset100us = 0;
    qint64 duration100us = -1; // -1: an instant (EDFlib: duration not applicable)
    QString text;

    bool operator==(const EdfAnnotationEntry &) const = default;
};

class EdfAnnotationJournal {
public:
    EdfAnnotationJournal() = default;
    ~EdfAnnotationJournal();
    EdfAnnotationJournal(const EdfAnnotationJournal &) = delete;
    EdfAnnotationJournal &operator=(const EdfAnnotationJournal &) = delete;

    static QString pathFor(const QString &edfPath) { return edfPath + QStringLiteral(".events"); }

    // Creates the journal and holds an exclusive flock on it while recording (the
    // kernel drops it when the process dies); fails if it already exists (a
    // previous run's journal holds annotations that recovery has not merged yet).
    bool create(const QString &journalPath, const QByteArray &edfHeader = {});
    bool append(const EdfAnnotationEntry &entry); // one write(2): survives a kill at once
    bool syncToDisk();                            // fdatasync: survives power loss
    void close();
    bool isOpen() const { return m_fd >= 0; }
    QString errorString() const { return m_error; }
    // The journal file this object created (kept after close): cleanup removes only it.
    const FileIdentity &identity() const { return m_identity; }

    struct Contents {
        std::vector<EdfAnnotationEntry> entries;
        int rejectedLines = 0; // malformed or cut-short lines
        QByteArray edfHeader;  // the "H" line: empty in journals without one
    };
    // True while a live recorder holds the journal: its EDF file must not be repaired.
    static bool isHeldByRecorder(const QString &journalPath);
    // The recorder's exclusive lock on its new journal, waiting up to waitMs for a prober's
    // shared one to go (errno EWOULDBLOCK when it does not).
    static bool lockExclusively(int fd, int waitMs);
    static constexpr int kLockWaitMs = 1000;
    // Throws EdfFileError when the journal cannot be read.
    static Contents read(const QString &journalPath);

private:
    int m_fd = -1;
    QString m_path;
    QString m_error;
    FileIdentity m_identity;
};

} // namespace sare::storage
