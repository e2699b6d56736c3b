#include "core/storage/EdfRecovery.h"

#include "core/storage/EdfAnnotationJournal.h"
#include "core/storage/EdfRewriter.h"

#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <edflib.h>
#include <fcntl.h>
#include <memory>
#include <unistd.h>

namespace sare::storage {

namespace {

QString systemError()
{
    return QString::fromLocal8Bit(std::strerror(errno));
}

void syncPath(const QString &path)
{
    const int fd = ::open(QFile::encodeName(path).constData(), O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
}

// Drops the partial trailing record and writes the true record count.
void fixRecordCount(const EdfFileLayout &layout, qint64 records)
{
    QFile file(layout.path);
    if (!file.open(QIODevice::ReadWrite))
        throw EdfFileError(
            QStringLiteral("%1: cannot open for repair: %2").arg(layout.path, file.errorString()));
    const QByteArray count = QByteArray::number(records).leftJustified(8, ' ');
    if (!file.resize(layout.headerBytes + records * layout.recordBytes()) ||
        !file.seek(EdfFileLayout::kRecordCountOffset) || file.write(count) != count.size() || !file.flush())
        throw EdfFileError(QStringLiteral("%1: cannot repair: %2").arg(layout.path, file.errorString()));
    if (::fsync(file.handle()) != 0)
        throw EdfFileError(QStringLiteral("%1: cannot sync the repair: %2").arg(layout.path, systemError()));
}

// Journal entries that the file does not hold yet (each file annotation matches one entry).
std::vector<EdfAnnotationEntry> missingFrom(std::vector<EdfAnnotationEntry> inFile,
                                            const std::vector<EdfAnnotationEntry> &journal)
{
    std::vector<EdfAnnotationEntry> missing;
    for (const EdfAnnotationEntry &entry : journal) {
        const auto match = std::find(inFile.begin(), inFile.end(), entry);
        if (match != inFile.end())
            inFile.erase(match);
        else
            missing.push_back(entry);
    }
    return missing;
}

// Rebuilds the file with the merged annotations and swaps it in atomically.
EdfRewriteResult mergeAnnotations(const QString &path, std::vector<EdfAnnotationEntry> all)
{
    std::stable_sort(all.begin(), all.end(), [](const EdfAnnotationEntry &a, const EdfAnnotationEntry &b) {
        return a.onset100us < b.onset100us;
    });
    const QString temporary = path + QStringLiteral(".repair-tmp");
    QFile::remove(temporary); // left by a repair that was itself interrupted
    const EdfRewriteResult result = rewriteEdfWithAnnotations(path, temporary, all);
    syncPath(temporary);
    if (std::rename(QFile::encodeName(temporary).constData(), QFile::encodeName(path).constData()) != 0) {
        const QString why = systemError();
        QFile::remove(temporary);
        throw EdfFileError(QStringLiteral("%1: cannot replace with the repaired copy: %2").arg(path, why));
    }
    syncPath(QFileInfo(path).absolutePath());
    return result;
}

// EDFlib opens the file and every signal's last sample is readable.
void verifyReadable(const QString &path, EdfRepairReport &report)
{
    auto header = std::make_unique<edf_hdr_struct>();
    if (edfopen_file_readonly(QFile::encodeName(path).constData(), header.get(),
                              EDFLIB_READ_ALL_ANNOTATIONS) != 0)
        throw EdfFileError(QStringLiteral("%1: still not readable by EDFlib after repair (error %2)")
                               .arg(path)
                               .arg(header->filetype));
    bool readable = header->datarecords_in_file == report.recordsKept;
    std::vector<double> last;
    for (int s = 0; readable && s < header->edfsignals; ++s) {
        const edf_param_struct &p = header->signalparam[s];
        last.resize(std::size_t(p.smp_in_datarecord));
        readable = edfseek(header->handle, s, p.smp_in_file - p.smp_in_datarecord, EDFSEEK_SET) >= 0 &&
                   edfread_physical_samples(header->handle, s, p.smp_in_datarecord, last.data()) ==
                       p.smp_in_datarecord;
    }
    report.annotationsInFile = int(header->annotations_in_file);
    edfclose_file(header->handle);
    if (!readable)
        throw EdfFileError(QStringLiteral("%1: EDFlib cannot read every signal after repair").arg(path));
}

} // namespace

bool EdfRecovery::needsRepair(const QString &path)
{
    try {
        const QString journal = EdfAnnotationJournal::pathFor(path);
        if (EdfAnnotationJournal::isHeldByRecorder(journal))
            return false; // being recorded right now, not broken
        const EdfFileLayout layout = EdfFileLayout::read(path);
        return !layout.consistent() || QFileInfo::exists(journal);
    } catch (const EdfFileError &) {
        return false;
    }
}

EdfRepairReport EdfRecovery::repair(const QString &path)
{
    EdfRepairReport report;
    report.path = path;
    const QString journal = EdfAnnotationJournal::pathFor(path);
    if (EdfAnnotationJournal::isHeldByRecorder(journal))
        throw EdfFileError(QStringLiteral("%1: a recorder is still writing it; not repaired").arg(path));

    const EdfFileLayout layout = EdfFileLayout::read(path);
    report.headerRecordsBefore = layout.headerRecordCount;
    const qint64 records = layout.completeRecordsOnDisk();
    if (records < 1)
        throw EdfFileError(
            QStringLiteral("%1: no complete data record to keep (%2 bytes after the header, a record "
                           "is %3 bytes)")
                .arg(path)
                .arg(std::max<qint64>(0, layout.fileSizeBytes - layout.headerBytes))
                .arg(layout.recordBytes()));
    if (!layout.consistent()) {
        report.bytesDropped = layout.trailingBytes();
        report.samplesDropped = layout.samplesInTrailingBytes();
        fixRecordCount(layout, records);
        report.repaired = true;
    }
    report.recordsKept = records;
    report.durationKeptS = double(records) * layout.recordDurationS;

    if (QFileInfo::exists(journal)) {
        const EdfAnnotationJournal::Contents contents = EdfAnnotationJournal::read(journal);
        report.journalLinesRejected = contents.rejectedLines;
        std::vector<EdfAnnotationEntry> all = readEdfAnnotations(path);
        const std::vector<EdfAnnotationEntry> missing = missingFrom(all, contents.entries);
        if (!missing.empty()) {
            if (layout.discontinuous)
                throw EdfFileError(
                    QStringLiteral("%1: cannot merge the journal %2 into an EDF+D (discontinuous) file")
                        .arg(path, journal));
            if (!layout.edfPlus)
                throw EdfFileError(QStringLiteral("%1: plain EDF has no annotation signal for the journal %2")
                                       .arg(path, journal));
            all.insert(all.end(), missing.begin(), missing.end());
            const EdfRewriteResult merged = mergeAnnotations(path, all);
            report.annotationsNotRestored = merged.annotationsNotWritten;
            report.annotationsRestored = int(missing.size()) - merged.annotationsNotWritten;
        }
        if (!QFile::remove(journal))
            throw EdfFileError(
                QStringLiteral("%1: repaired, but cannot remove the journal %2").arg(path, journal));
        report.journalRemoved = true;
        report.repaired = true;
    }
    verifyReadable(path, report);
    return report;
}

} // namespace sare::storage
