#include "core/storage/EdfAnnotationJournal.h"

#include "core/storage/EdfFileLayout.h"

#include <QByteArrayList>
#include <QFile>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace sare::storage {

namespace {

const QByteArray kJournalHeader = QByteArrayLiteral("# SARE Studio EDF+ annotation journal v1\n");

QString systemError()
{
    return QString::fromLocal8Bit(std::strerror(errno));
}

bool writeAll(int fd, const QByteArray &bytes)
{
    qsizetype done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.constData() + done, std::size_t(bytes.size() - done));
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        done += n;
    }
    return true;
}

} // namespace

EdfAnnotationJournal::~EdfAnnotationJournal()
{
    close();
}

bool EdfAnnotationJournal::create(const QString &journalPath, const QByteArray &edfHeader)
{
    close();
    m_identity = {};
    m_path = journalPath;
    m_fd = ::open(QFile::encodeName(journalPath).constData(),
                  O_WRONLY | O_CREAT | O_EXCL | O_APPEND | O_CLOEXEC, 0644);
    if (m_fd < 0) {
        m_error =
            errno == EEXIST
                ? QStringLiteral("%1: already exists: another run records to the same file, or an "
                                 "earlier one left it for `sare recover`")
                      .arg(journalPath)
                : QStringLiteral("%1: cannot create annotation journal: %2").arg(journalPath, systemError());
        return false;
    }
    m_identity = FileIdentity::ofDescriptor(m_fd);
    const QByteArray opening =
        kJournalHeader + (edfHeader.isEmpty() ? QByteArray() : "H " + edfHeader.toHex() + '\n');
    if (!lockExclusively(m_fd, kLockWaitMs) || !writeAll(m_fd, opening)) {
        m_error = QStringLiteral("%1: cannot write annotation journal: %2").arg(journalPath, systemError());
        close();
        return false;
    }
    return true;
}

bool EdfAnnotationJournal::append(const EdfAnnotationEntry &entry)
{
    if (m_fd < 0) {
        m_error = QStringLiteral("annotation journal is not open");
        return false;
    }
    const QByteArray line = "A " + QByteArray::number(entry.onset100us) + ' ' +
                            QByteArray::number(entry.duration100us) + ' ' +
                            entry.text.toUtf8().toPercentEncoding() + '\n';
    if (!writeAll(m_fd, line)) {
        m_error = QStringLiteral("%1: cannot append to annotation journal: %2").arg(m_path, systemError());
        return false;
    }
    return true;
}

bool EdfAnnotationJournal::syncToDisk()
{
    if (m_fd >= 0 && ::fdatasync(m_fd) != 0) {
        m_error = QStringLiteral("%1: cannot sync annotation journal: %2").arg(m_path, systemError());
        return false;
    }
    return true;
}

void EdfAnnotationJournal::close()
{
    if (m_fd >= 0)
        ::close(m_fd);
    m_fd = -1;
}

bool EdfAnnotationJournal::lockExclusively(int fd, int waitMs)
{
    // The file is this run's (O_EXCL), but another run that lost the race to create it may be
    // asking isHeldByRecorder() at this moment, which holds a shared lock for a few microseconds:
    // wait that out instead of failing, or both runs lose (issue 23's race test, 1 pair in ~700).
    for (int waited = 0;; ++waited) {
        if (::flock(fd, LOCK_EX | LOCK_NB) == 0)
            return true;
        if (errno != EWOULDBLOCK || waited >= waitMs)
            return false;
        ::usleep(1000);
    }
}

bool EdfAnnotationJournal::isHeldByRecorder(const QString &journalPath)
{
    const int fd = ::open(QFile::encodeName(journalPath).constData(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return false;
    const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
    ::close(fd);
    return held;
}

EdfAnnotationJournal::Contents EdfAnnotationJournal::read(const QString &journalPath)
{
    QFile file(journalPath);
    if (!file.open(QIODevice::ReadOnly))
        throw EdfFileError(
            QStringLiteral("%1: cannot read annotation journal: %2").arg(journalPath, file.errorString()));
    const QByteArray all = file.readAll();
    if (!all.startsWith(kJournalHeader))
        throw EdfFileError(QStringLiteral("%1: not a SARE annotation journal (first line)").arg(journalPath));

    Contents contents;
    const QByteArray body = all.mid(kJournalHeader.size());
    const QByteArrayList lines = body.split('\n');
    // The piece after the last newline is empty, or a line cut short by a kill.
    for (qsizetype i = 0; i < lines.size(); ++i) {
        const QByteArray &line = lines.at(i);
        const bool complete = i + 1 < lines.size();
        if (line.isEmpty() && !complete)
            continue;
        const QByteArrayList parts = line.split(' ');
        bool onsetOk = false;
        bool durationOk = false;
        EdfAnnotationEntry entry;
        if (complete && parts.size() == 2 && parts.at(0) == "H" && contents.edfHeader.isEmpty()) {
            contents.edfHeader = QByteArray::fromHex(parts.at(1));
            if (!contents.edfHeader.isEmpty())
                continue;
        }
        if (complete && parts.size() == 4 && parts.at(0) == "A") {
            entry.onset100us = parts.at(1).toLongLong(&onsetOk);
            entry.duration100us = parts.at(2).toLongLong(&durationOk);
            entry.text = QString::fromUtf8(QByteArray::fromPercentEncoding(parts.at(3)));
        }
        if (onsetOk && durationOk && entry.onset100us >= 0)
            contents.entries.push_back(entry);
        else
            ++contents.rejectedLines;
    }
    return contents;
}

} // namespace sare::storage
