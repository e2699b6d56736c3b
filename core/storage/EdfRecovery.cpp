#include "core/storage/EdfRecovery.h"

#include "core/storage/EdfAnnotationJournal.h"
#include "core/storage/EdfHeader.h"
#include "core/storage/EdfJournalHeader.h"
#include "core/storage/EdfReader.h"
#include "core/storage/EdfRewriter.h"
#include "core/storage/ImportError.h"
#include "core/storage/SafeFileReplace.h"

#include <QFile>
#include <QFileInfo>

#include "core/storage/EdfLibTable.h"
#include <algorithm>
#include <cmath>

#include <edflib.h>
#include <memory>

namespace sare::storage {

namespace {

// Writes the true record count into the repair copy (already cut to the complete records).
void writeRecordCount(const QString &copy, qint64 records)
{
    QFile file(copy);
    if (!file.open(QIODevice::ReadWrite))
        throw EdfFileError(
            QStringLiteral("%1: cannot open the repair copy: %2").arg(copy, file.errorString()));
    const QByteArray count = QByteArray::number(records).leftJustified(8, ' ');
    if (!file.seek(EdfFileLayout::kRecordCountOffset))
        throw EdfFileError(
            QStringLiteral("%1: cannot write the record count: %2").arg(copy, file.errorString()));
    writeFully(file, count);
    flushFully(file);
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

// The repaired copy must read back as the importers read it before it may
// replace anything: EDFlib opens it and every signal's last sample is readable
// (EDF+D, which EDFlib does not open, goes through sare's own reader).
void verifyReadable(const QString &copy, const EdfFileLayout &layout, EdfRepairReport &report)
{
    const QString &original = report.path;
    try {
        if (layout.discontinuous) {
            report.annotationsInFile = int(EdfReader().read(copy).events.size());
            return;
        }
        EdfHeader::read(copy); // the importer's header rules, without decoding every sample
    } catch (const ImportError &e) {
        throw EdfFileError(
            QStringLiteral("the result does not read back: %1").arg(e.text().replace(copy, original)));
    }
    auto header = std::make_unique<edf_hdr_struct>();
    std::unique_lock table(edflibTable()); // open to close (EdfLibTable.h)
    if (edfopen_file_readonly(QFile::encodeName(copy).constData(), header.get(),
                              EDFLIB_READ_ALL_ANNOTATIONS) != 0)
        throw EdfFileError(QStringLiteral("EDFlib cannot open the result (error %1)").arg(header->filetype));
    // A file rebuilt from its journal alone holds one made-up record.
    bool readable = header->datarecords_in_file == std::max<qint64>(report.recordsKept, 1);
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
    table.unlock();
    if (!readable)
        throw EdfFileError(QStringLiteral("EDFlib cannot read every signal of the result"));
}

// The journal goes with the backup (FILE.edf.bak.events) when the file was
// replaced, so the backup pair is exactly what was found; a journal whose
// entries the file already held is simply removed.
bool retireJournal(const QString &journal, const QString &backup)
{
    if (!backup.isEmpty()) {
        const QString kept = EdfAnnotationJournal::pathFor(backup);
        if (!QFileInfo::exists(kept) && QFile::rename(journal, kept))
            return true;
    }
    return QFile::remove(journal);
}

// Makes the repaired version in scratch files and returns the one that holds
// it (target itself when nothing needs to change); each result is read back.
// source is the file as found, or the journal's header copy when none reached it.
QString buildRepaired(const QString &source, const EdfFileLayout &layout, const QString &journal,
                      const EdfAnnotationJournal::Contents *contents, const ScratchFile &countFixed,
                      const ScratchFile &merged, EdfRepairReport &report)
{
    const qint64 records = report.recordsKept;
    if (records == 0) {
        // Nothing EDFlib can open: build the file from the header and the journal at once.
        std::vector<EdfAnnotationEntry> all = contents->entries;
        all.push_back({0, -1, QStringLiteral("recovered: no data was recorded")});
        const EdfRewriteResult result = rewriteEdfWithAnnotations(source, merged.path(), all);
        report.paddedRecord = result.paddedRecord;
        report.annotationsRestored = int(contents->entries.size());
        verifyReadable(merged.path(), layout, report);
        return merged.path();
    }
    QString candidate = source;
    if (!layout.consistent()) {
        report.bytesDropped = layout.trailingBytes();
        report.samplesDropped = layout.samplesInTrailingBytes();
        copyFilePrefix(source, countFixed.path(), layout.headerBytes + records * layout.recordBytes());
        writeRecordCount(countFixed.path(), records);
        candidate = countFixed.path();
    }
    verifyReadable(candidate, layout, report); // before EDFlib reads its annotations below

    if (contents != nullptr) {
        if (layout.discontinuous && !contents->entries.empty())
            throw EdfFileError(
                QStringLiteral("cannot merge the journal %1 into an EDF+D (discontinuous) file")
                    .arg(journal));
        std::vector<EdfAnnotationEntry> all = readEdfAnnotations(candidate);
        const std::vector<EdfAnnotationEntry> missing = missingFrom(all, contents->entries);
        if (!missing.empty()) {
            if (!layout.edfPlus)
                throw EdfFileError(
                    QStringLiteral("plain EDF has no annotation signal for the journal %1").arg(journal));
            all.insert(all.end(), missing.begin(), missing.end());
            const EdfRewriteResult result = rewriteEdfWithAnnotations(candidate, merged.path(), all);
            report.annotationsNotRestored = result.annotationsNotWritten;
            report.annotationsRestored = int(missing.size()) - result.annotationsNotWritten;
            candidate = merged.path();
            verifyReadable(candidate, layout, report);
        }
    }
    return candidate;
}

// The journal's header copy, written to `scratch` over the file's data records, when the
// file's own header is damaged (`fileProblem`, or layout fields that differ from the copy) or
// was never written. False when the file's header is the copy's (nothing to restore). Throws
// when the file's header differs from the copy in too many fields to be its recording.
bool restoreHeaderFromJournal(const QString &path, const QByteArray &copy, const QString &fileProblem,
                              const ScratchFile &scratch, EdfFileLayout &layout, EdfRepairReport &report)
{
    QFile file(path);
    QByteArray found;
    if (file.open(QIODevice::ReadOnly))
        found = file.read(copy.size());
    const qint64 fileSize = file.exists() ? file.size() : 0;
    // Killed before EDFlib wrote its header (a file whose own header reads is never that).
    const bool noHeader = !fileProblem.isEmpty() && found.size() < copy.size();
    const QStringList differing = noHeader ? QStringList() : differingLayoutFields(found, copy);
    if (!noHeader && differing.isEmpty() && fileProblem.isEmpty())
        return false;
    if (differing.size() > kMaxDamagedHeaderFields)
        throw EdfFileError(
            QStringLiteral("%1: not repaired (left as it was): %2its header differs from the journal's "
                           "copy in %3 fields (%4), so the journal is not this recording's")
                .arg(path, fileProblem.isEmpty() ? QString() : fileProblem + QStringLiteral("; "))
                .arg(differing.size())
                .arg(differing.join(QStringLiteral(", "))));
    if (noHeader) {
        QFile out(scratch.path());
        if (!out.open(QIODevice::WriteOnly | QIODevice::NewOnly))
            throw EdfFileError(QStringLiteral("%1: cannot write the header from the journal: %2")
                                   .arg(scratch.path(), out.errorString()));
        writeFully(out, copy);
        flushFully(out);
    }
    EdfFileLayout restored;
    const auto readRestored = [&] {
        try {
            restored = EdfFileLayout::read(scratch.path());
        } catch (const EdfFileError &j) {
            throw EdfFileError(QStringLiteral("%1 (and the journal's header copy: %2)")
                                   .arg(fileProblem.isEmpty() ? path : fileProblem, j.message()));
        }
        if (restored.headerBytes != copy.size())
            throw EdfFileError(QStringLiteral("%1: the journal's header copy is %2 bytes, its header size "
                                              "field says %3; not repaired (left as it was)")
                                   .arg(path)
                                   .arg(copy.size())
                                   .arg(restored.headerBytes));
    };
    if (!noHeader) {
        // The header copy's layout over the file's bytes: how many whole records they hold.
        QFile out(scratch.path());
        if (!out.open(QIODevice::WriteOnly | QIODevice::NewOnly))
            throw EdfFileError(QStringLiteral("%1: cannot write the header from the journal: %2")
                                   .arg(scratch.path(), out.errorString()));
        writeFully(out, copy);
        flushFully(out);
        out.close();
        readRestored();
        const qint64 records = (fileSize - restored.headerBytes) / restored.recordBytes();
        report.bytesDropped = (fileSize - restored.headerBytes) % restored.recordBytes();
        QFile::remove(scratch.path());
        copyWithHeader(copy, path, restored.headerBytes, records * restored.recordBytes(), scratch.path());
        writeRecordCount(scratch.path(), records);
        report.headerFieldsRestored = differing.isEmpty() ? QStringList{fileProblem} : differing;
        // What the damaged header said, for the report.
        report.headerRecordCountText =
            QString::fromLatin1(found.mid(EdfFileLayout::kRecordCountOffset, 8)).trimmed();
        bool ok = false;
        report.headerRecordsBefore = report.headerRecordCountText.toLongLong(&ok);
        if (!ok)
            report.headerRecordsBefore = EdfFileLayout::kUnreadableRecordCount;
    }
    readRestored();
    if (noHeader)
        report.headerRecordsBefore = restored.headerRecordCount;
    layout = restored;
    report.headerFromJournal = true;
    return true;
}

// Journal entries whose onset (or end) lies outside the recording cannot be its annotations:
// a damaged line (an onset of 9e18 s would be copied into a file no reader then opens). The
// journal runs ahead of the records by the recorder's lag (a silent channel holds records back
// for up to an hour: SuitSessionRecording, ClosedLoopRun) and the record a kill cut short, so
// "past the end" is past the records kept by more than that.
constexpr double kMaxJournalLeadS = 3600.0;

void dropEntriesOutside(EdfAnnotationJournal::Contents &contents, const EdfFileLayout &layout,
                        EdfRepairReport &report)
{
    const qint64 records = std::max<qint64>(layout.completeRecordsOnDisk(), 1) + 1;
    const double endS = double(records) * layout.recordDurationS + kMaxJournalLeadS;
    const auto end100us = qint64(std::min(endS * 1e4, 9e18));
    auto &entries = contents.entries;
    const auto outside = [&](const EdfAnnotationEntry &e) {
        return e.onset100us < 0 || e.onset100us > end100us || e.duration100us < -1 ||
               e.duration100us > end100us - e.onset100us;
    };
    const auto first = std::remove_if(entries.begin(), entries.end(), outside);
    report.journalEntriesOutside = int(entries.end() - first);
    report.journalLinesRejected += report.journalEntriesOutside;
    entries.erase(first, entries.end());
}

} // namespace

bool EdfRecovery::needsRepair(const QString &path)
{
    try {
        const QString journal = EdfAnnotationJournal::pathFor(path);
        if (EdfAnnotationJournal::isHeldByRecorder(journal))
            return false; // being recorded right now, not broken
        const bool hasJournal = QFileInfo::exists(journal);
        try {
            const EdfFileLayout layout = EdfFileLayout::read(path);
            return !layout.consistent() || hasJournal;
        } catch (const EdfFileError &) {
            return hasJournal; // killed before the header was written: the journal has it
        }
    } catch (const EdfFileError &) {
        return false;
    }
}

EdfRepairReport EdfRecovery::repair(const QString &path, const EdfRepairOptions &options)
{
    EdfRepairReport report;
    report.path = path;
    const QString journal = EdfAnnotationJournal::pathFor(path);
    if (EdfAnnotationJournal::isHeldByRecorder(journal))
        throw EdfFileError(QStringLiteral("%1: a recorder is still writing it; not repaired").arg(path));
    const bool hasJournal = QFileInfo::exists(journal);
    EdfAnnotationJournal::Contents contents;
    if (hasJournal)
        contents = EdfAnnotationJournal::read(journal);
    report.journalLinesRejected = contents.rejectedLines;

    // Every change is made to copies next to the file (a symlink's target, so
    // the link stays a link); the original is replaced only at the very end.
    const QFileInfo info(path);
    const QString target = info.isSymLink() ? info.canonicalFilePath() : path;
    ScratchFile fromJournal(target + QStringLiteral(".repair-tmp0"));
    ScratchFile countFixed(target + QStringLiteral(".repair-tmp"));
    ScratchFile merged(target + QStringLiteral(".repair-tmp2"));

    QString source = target;
    EdfFileLayout layout;
    QString fileProblem; // why the file's own header does not describe its records
    try {
        layout = EdfFileLayout::read(path);
    } catch (const EdfFileError &e) {
        if (contents.edfHeader.isEmpty())
            throw;
        fileProblem = e.message();
    }
    if (!contents.edfHeader.isEmpty()) {
        // The journal's copy of the header replaces a damaged one, the data records kept;
        // a file killed before EDFlib wrote its header (it does so with the first record)
        // is rebuilt from the copy alone.
        if (restoreHeaderFromJournal(path, contents.edfHeader, fileProblem, fromJournal, layout, report)) {
            source = fromJournal.path();
            layout.path = path;
        }
    }
    if (!report.headerFromJournal) {
        report.headerRecordsBefore = layout.headerRecordCount;
        report.headerRecordCountText = layout.headerRecordCountText;
    }
    const qint64 records = layout.completeRecordsOnDisk();
    report.recordsInFile = records;
    if (records < 1 && (!hasJournal || layout.discontinuous))
        throw EdfFileError(
            QStringLiteral("%1: no complete data record to keep (%2 bytes after the header, a record "
                           "is %3 bytes)")
                .arg(path)
                .arg(std::max<qint64>(0, layout.fileSizeBytes - layout.headerBytes))
                .arg(layout.recordBytes()));
    report.recordsKept = records;
    report.durationKeptS = double(records) * layout.recordDurationS;
    if (!layout.discontinuous)
        dropEntriesOutside(contents, layout, report);

    QString candidate = target; // the file whose content the repair ends with
    try {
        candidate = buildRepaired(source, layout, journal, hasJournal ? &contents : nullptr, countFixed,
                                  merged, report);
    } catch (const EdfFileError &e) {
        throw EdfFileError(QStringLiteral("%1: not repaired (left as it was): %2").arg(path, e.message()));
    }

    if (candidate != target) {
        if (options.keepBackup && QFileInfo::exists(target)) {
            report.backupPath = freeBackupPath(path);
            keepBackup(target, report.backupPath);
        }
        replaceWith(candidate, target);
        (candidate == merged.path()       ? merged
         : candidate == countFixed.path() ? countFixed
                                          : fromJournal)
            .release();
        report.repaired = true;
    }
    if (hasJournal) {
        if (!retireJournal(journal, report.backupPath))
            throw EdfFileError(
                QStringLiteral("%1: repaired, but cannot remove the journal %2").arg(path, journal));
        report.journalRemoved = true;
        report.repaired = true;
    }
    return report;
}

} // namespace sare::storage
