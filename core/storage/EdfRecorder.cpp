#include "core/storage/EdfRecorder.h"

#include "core/storage/EdfHeaderBytes.h"
#include "core/storage/EdfRecorderSetup.h"
#include "core/storage/EdfRecovery.h"

#include <QFile>
#include <QFileInfo>

#include "core/storage/EdfLibTable.h"
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <edflib.h>
#include <fcntl.h>
#include <unistd.h>

namespace sare::storage {

namespace {

QString systemError()
{
    return QString::fromLocal8Bit(std::strerror(errno));
}

QString edflibWriteError(int code)
{
    switch (code) {
    case EDFLIB_NO_SIGNALS: return QStringLiteral("no signals");
    case EDFLIB_TOO_MANY_SIGNALS: return QStringLiteral("too many signals");
    case EDFLIB_NO_SAMPLES_IN_RECORD: return QStringLiteral("a signal has no samples in a data record");
    case EDFLIB_DIGMIN_IS_DIGMAX: return QStringLiteral("digital minimum equals digital maximum");
    case EDFLIB_DIGMAX_LOWER_THAN_DIGMIN: return QStringLiteral("digital maximum below digital minimum");
    case EDFLIB_PHYSMIN_IS_PHYSMAX: return QStringLiteral("physical minimum equals physical maximum");
    case EDFLIB_DATARECORD_SIZE_TOO_BIG: return QStringLiteral("data record larger than 10 MB");
    default: return QStringLiteral("write error: %1").arg(systemError());
    }
}

// EDF+ TALs are delimited by bytes 0x14, 0x15 and 0x00: no control characters in a text.
QByteArray annotationBytes(const QString &text, bool *truncated)
{
    QString clean = text.trimmed();
    for (QChar &c : clean) {
        if (c.unicode() < 0x20 || c.unicode() == 0x7f)
            c = QLatin1Char(' ');
    }
    QByteArray out;
    *truncated = false;
    for (qsizetype i = 0; i < clean.size(); ++i) {
        const qsizetype width = clean.at(i).isHighSurrogate() && i + 1 < clean.size() ? 2 : 1;
        const QByteArray piece = clean.mid(i, width).toUtf8();
        if (out.size() + piece.size() > EdfRecorder::kMaxAnnotationBytes) {
            *truncated = true;
            break;
        }
        out += piece;
        i += width - 1;
    }
    return out;
}

qint64 toUnits100us(double seconds)
{
    return std::llround(seconds * 1e4);
}

} // namespace

EdfRecorder::~EdfRecorder()
{
    if (isOpen())
        close();
}

bool EdfRecorder::fail(const QString &message)
{
    m_error = message;
    return false;
}

bool EdfRecorder::open(const QString &path, const std::vector<EdfChannelSpec> &channels,
                       const EdfRecordingInfo &info, const EdfRecorderOptions &options)
{
    if (isOpen())
        return fail(QStringLiteral("%1: recorder already writes %2").arg(path, m_path));
    m_path = path;
    m_options = options;
    m_channels.clear();
    m_recordsWritten = 0;
    m_annotationCount = m_annotationsTruncated = m_annotationsOverCapacity = 0;
    if (const QString problem = checkRecordingSetup(path, channels, info, options); !problem.isEmpty())
        return fail(problem);
    if (QFileInfo::exists(path))
        return fail(QStringLiteral("%1: already exists; the recorder never overwrites a file").arg(path));
    // Held: a live recorder's. Not held: left by a kill, or a recorder between creating it
    // and locking it (or closing and removing it), so both are said.
    if (EdfAnnotationJournal::isHeldByRecorder(journalPath()))
        return fail(QStringLiteral("%1: already exists: another recorder is writing %2 right now")
                        .arg(journalPath(), path));
    if (QFileInfo::exists(journalPath()))
        return fail(QStringLiteral("%1: already exists: another run is starting or ending a recording to %2, "
                                   "or an earlier one left this journal (then `sare recover %2` repairs it)")
                        .arg(journalPath(), path));

    for (const EdfChannelSpec &spec : channels) {
        ChannelState state;
        state.spec = spec;
        state.samplesPerRecord = int(std::lround(spec.sampleRateHz * options.recordDurationS));
        state.low = std::min(spec.physicalMin, spec.physicalMax);
        state.high = std::max(spec.physicalMin, spec.physicalMax);
        state.digitalPerPhysical =
            double(spec.digitalMax - spec.digitalMin) / (spec.physicalMax - spec.physicalMin);
        state.lastValue = std::clamp(0.0, state.low, state.high);
        state.digital.resize(std::size_t(state.samplesPerRecord));
        m_channels.push_back(std::move(state));
    }

    std::vector<int> samplesPerRecord;
    for (const ChannelState &c : m_channels)
        samplesPerRecord.push_back(c.samplesPerRecord);
    // Journal first, with the header: if the EDF cannot be created there is only our
    // journal to remove, and a kill before EDFlib's first record leaves recovery the layout.
    if (!m_journal.create(journalPath(), edfPlusHeaderBytes(channels, samplesPerRecord, info, options)))
        return fail(m_journal.errorString());
    // The name is claimed with O_EXCL before EDFlib opens it (it would truncate a file
    // another run created since the check above); cleanup removes only what we claimed.
    QString claimError;
    m_edfIdentity = claimNewFile(path, &claimError);
    if (!m_edfIdentity.valid()) {
        m_journal.close();
        removeIfStillOurs(journalPath(), m_journal.identity());
        return fail(claimError);
    }
    const QByteArray encoded = QFile::encodeName(path);
    {
        const std::lock_guard table(edflibTable());
        m_handle = edfopen_file_writeonly(encoded.constData(), EDFLIB_FILETYPE_EDFPLUS, channelCount());
    }
    if (m_handle < 0) {
        m_handle = -1;
        const QString why = systemError();
        removeOwnFiles();
        return fail(QStringLiteral("%1: cannot create the EDF+ file: %2").arg(path, why));
    }
    m_syncFd = ::open(encoded.constData(), O_RDONLY | O_CLOEXEC);
    if (m_options.syncToDisk) {
        // The new directory entries must survive a power loss too.
        const int dirFd =
            ::open(QFile::encodeName(QFileInfo(path).absolutePath()).constData(), O_RDONLY | O_CLOEXEC);
        if (dirFd >= 0) {
            ::fsync(dirFd);
            ::close(dirFd);
        }
    }
    if (!applyEdfHeader(m_handle, channels, samplesPerRecord, info, options) || m_syncFd < 0) {
        m_error = m_syncFd < 0 ? QStringLiteral("%1: cannot open for syncing: %2").arg(path, systemError())
                               : QStringLiteral("%1: EDFlib rejected the header settings").arg(path);
        releaseFile();
        removeOwnFiles();
        return false;
    }
    return true;
}

int EdfRecorder::samplesPerRecord(int channelIndex) const
{
    return m_channels.at(std::size_t(channelIndex)).samplesPerRecord;
}
qint64 EdfRecorder::clippedSamples(int channelIndex) const
{
    return m_channels.at(std::size_t(channelIndex)).clipped;
}
qint64 EdfRecorder::nonFiniteSamples(int channelIndex) const
{
    return m_channels.at(std::size_t(channelIndex)).nonFinite;
}
qint64 EdfRecorder::paddedSamples(int channelIndex) const
{
    return m_channels.at(std::size_t(channelIndex)).padded;
}
qint64 EdfRecorder::clippedSamplesTotal() const
{
    qint64 total = 0;
    for (const ChannelState &c : m_channels)
        total += c.clipped;
    return total;
}

bool EdfRecorder::append(int channelIndex, const double *samples, std::size_t count)
{
    if (!isOpen())
        return fail(QStringLiteral("recorder is not open"));
    if (channelIndex < 0 || channelIndex >= channelCount())
        return fail(QStringLiteral("%1: channel index %2 outside 0..%3")
                        .arg(m_path)
                        .arg(channelIndex)
                        .arg(channelCount() - 1));
    if (count == 0)
        return true;
    if (samples == nullptr)
        return fail(QStringLiteral("%1: channel %2: no sample buffer").arg(m_path).arg(channelIndex));
    ChannelState &c = m_channels[std::size_t(channelIndex)];
    // No exact reserve here: it would defeat the vector's geometric growth and copy the whole
    // pending buffer on every call (quadratic when one channel runs ahead of the others).
    for (std::size_t i = 0; i < count; ++i) {
        double v = samples[i];
        if (std::isnan(v)) {
            ++c.nonFinite;
            v = std::clamp(0.0, c.low, c.high);
        } else if (v < c.low || v > c.high) {
            ++c.clipped;
            v = std::clamp(v, c.low, c.high);
        }
        c.pending.push_back(v);
    }
    c.lastValue = c.pending.back();
    c.inGap = false;
    return writeCompleteRecords();
}

double EdfRecorder::channelTimeS(const ChannelState &c) const
{
    return (double(m_recordsWritten) * c.samplesPerRecord + double(c.pending.size())) / c.spec.sampleRateHz;
}

bool EdfRecorder::writeCompleteRecords()
{
    for (;;) {
        bool leadHasRecord = false;
        bool allFull = true;
        double leadTimeS = 0.0;
        for (const ChannelState &c : m_channels) {
            const bool full = c.pending.size() >= std::size_t(c.samplesPerRecord);
            leadHasRecord = leadHasRecord || full;
            allFull = allFull && full;
            leadTimeS = std::max(leadTimeS, channelTimeS(c));
        }
        if (!allFull) {
            if (!leadHasRecord || !padSilentChannels(leadTimeS - m_options.silentChannelLagS, false))
                return true;
            continue; // padded: maybe every channel is full now
        }
        if (!writeRecord())
            return false;
    }
}

bool EdfRecorder::padSilentChannels(double behindS, bool atClose)
{
    bool paddedAny = false;
    for (ChannelState &c : m_channels) {
        const std::size_t have = c.pending.size();
        const std::size_t need = std::size_t(c.samplesPerRecord);
        if (have >= need || (!atClose && channelTimeS(c) >= behindS))
            continue;
        if (!atClose && !c.inGap) {
            c.inGap = true;
            annotateInternal(toUnits100us(channelTimeS(c)), -1, QStringLiteral("gap ") + c.spec.label);
        }
        c.pending.resize(need, c.lastValue);
        c.padded += qint64(need - have);
        paddedAny = true;
    }
    return paddedAny;
}

bool EdfRecorder::writeRecord()
{
    for (ChannelState &c : m_channels) {
        const std::size_t n = std::size_t(c.samplesPerRecord);
        for (std::size_t i = 0; i < n; ++i) {
            // Round to the nearest step: EDFlib's own physical->digital conversion truncates.
            const double digital =
                double(c.spec.digitalMin) + (c.pending[i] - c.spec.physicalMin) * c.digitalPerPhysical;
            c.digital[i] =
                short(std::clamp<long>(std::lround(digital), c.spec.digitalMin, c.spec.digitalMax));
        }
        const int rc = edfwrite_digital_short_samples(m_handle, c.digital.data());
        if (rc != 0)
            return fail(QStringLiteral("%1: cannot write data record %2: %3")
                            .arg(m_path)
                            .arg(m_recordsWritten)
                            .arg(edflibWriteError(rc)));
        c.pending.erase(c.pending.begin(), c.pending.begin() + std::ptrdiff_t(n));
    }
    ++m_recordsWritten;
    return flushRecord();
}

bool EdfRecorder::flushRecord()
{
    // EDFlib writes through a stdio FILE it does not expose. 1.23 flushes it at the end
    // of each record (measured), but that is not documented: fflush(nullptr) pushes every
    // output stream of the process to the kernel, so a kill -9 loses nothing written.
    // Only a power loss needs the fdatasync.
    if (std::fflush(nullptr) != 0)
        return fail(QStringLiteral("%1: cannot write: %2").arg(m_path, systemError()));
    if (!m_options.syncToDisk)
        return true;
    if (::fdatasync(m_syncFd) != 0)
        return fail(QStringLiteral("%1: cannot sync to disk: %2").arg(m_path, systemError()));
    return m_journal.syncToDisk() || fail(m_journal.errorString());
}

bool EdfRecorder::annotate(double onsetS, double durationS, const QString &text)
{
    if (!isOpen())
        return fail(QStringLiteral("recorder is not open"));
    if (!std::isfinite(onsetS) || onsetS < 0.0 || !std::isfinite(durationS))
        return fail(QStringLiteral("%1: annotation '%2': onset %3 s / duration %4 s invalid")
                        .arg(m_path, text)
                        .arg(onsetS)
                        .arg(durationS));
    if (text.trimmed().isEmpty())
        return fail(QStringLiteral("%1: annotation at %2 s has no text").arg(m_path).arg(onsetS));
    return annotateInternal(toUnits100us(onsetS), durationS > 0.0 ? toUnits100us(durationS) : -1, text);
}

bool EdfRecorder::annotateInternal(qint64 onset100us, qint64 duration100us, const QString &text)
{
    bool truncated = false;
    const QByteArray bytes = annotationBytes(text, &truncated);
    if (truncated)
        ++m_annotationsTruncated;
    // The journal line first: it is what survives a crash.
    if (!m_journal.append({onset100us, duration100us, QString::fromUtf8(bytes)}))
        return fail(m_journal.errorString());
    if (edfwrite_annotation_utf8(m_handle, onset100us, duration100us, bytes.constData()) != 0)
        return fail(QStringLiteral("%1: EDFlib rejected annotation '%2'").arg(m_path, text));
    ++m_annotationCount;
    return true;
}

bool EdfRecorder::close()
{
    if (!isOpen())
        return true;
    bool ok = true;
    double dataEndS = 0.0;
    qint64 paddedBefore = 0;
    for (const ChannelState &c : m_channels) {
        dataEndS = std::max(dataEndS, channelTimeS(c));
        paddedBefore += c.padded;
    }
    while (ok && std::any_of(m_channels.begin(), m_channels.end(),
                             [](const ChannelState &c) { return !c.pending.empty(); })) {
        padSilentChannels(0.0, true);
        ok = writeRecord();
    }
    qint64 paddedAfter = 0;
    for (const ChannelState &c : m_channels)
        paddedAfter += c.padded;
    const bool padded = paddedAfter > paddedBefore;
    if (ok && padded)
        ok = annotateInternal(toUnits100us(dataEndS), -1, QStringLiteral("data end"));

    if (ok && m_recordsWritten == 0) {
        // EDFlib would leave a header that nothing can open: remove what we created.
        releaseFile();
        removeOwnFiles();
        return fail(QStringLiteral("%1: no samples were recorded; file not kept").arg(m_path));
    }
    const qint64 capacity = m_recordsWritten * m_options.annotationSignals;
    m_annotationsOverCapacity = int(std::max<qint64>(0, m_annotationCount - capacity));
    bool closed = false;
    {
        const std::lock_guard table(edflibTable());
        closed = edfclose_file(m_handle) == 0;
    }
    m_handle = -1;
    if (ok && !closed)
        ok = fail(QStringLiteral("%1: EDFlib could not finalise the file: %2").arg(m_path, systemError()));
    if (ok && m_options.syncToDisk && ::fdatasync(m_syncFd) != 0)
        ok = fail(QStringLiteral("%1: cannot sync to disk: %2").arg(m_path, systemError()));
    releaseFile();
    if (!ok)
        return false; // the journal stays for `sare recover`
    if (m_annotationsOverCapacity > 0) {
        // EDFlib dropped these at close: merge the journal into a rebuilt file whose
        // annotation signal holds them all (no backup: the file is this recorder's own).
        try {
            EdfRecovery::repair(m_path, EdfRepairOptions{false});
        } catch (const EdfFileError &e) {
            return fail(e.message());
        }
        return true;
    }
    if (!removeIfStillOurs(journalPath(), m_journal.identity()))
        return fail(QStringLiteral("%1: cannot remove the annotation journal").arg(journalPath()));
    return true;
}

void EdfRecorder::removeOwnFiles()
{
    m_journal.close();
    removeIfStillOurs(m_path, m_edfIdentity);
    removeIfStillOurs(journalPath(), m_journal.identity());
}

void EdfRecorder::releaseFile()
{
    if (m_handle >= 0) {
        const std::lock_guard table(edflibTable());
        edfclose_file(m_handle);
    }
    m_handle = -1;
    if (m_syncFd >= 0)
        ::close(m_syncFd);
    m_syncFd = -1;
    m_journal.close();
}

} // namespace sare::storage
