#include "core/storage/EdfRecorderSetup.h"

#include <algorithm>
#include <cmath>
#include <edflib.h>

namespace sare::storage {

namespace {

constexpr int kEdfMaxSignals = 640; // EDFLIB_MAXSIGNALS, annotation signals included

bool isPrintableAscii(const QString &text)
{
    return std::all_of(text.begin(), text.end(),
                       [](QChar c) { return c.unicode() >= 0x20 && c.unicode() < 0x7f; });
}

} // namespace

QString checkRecordingSetup(const QString &path, const std::vector<EdfChannelSpec> &channels,
                            const EdfRecordingInfo &info, const EdfRecorderOptions &options)
{
    const double d = options.recordDurationS;
    if (!(d >= 0.001 && d <= 1.0))
        return (QStringLiteral("%1: data record duration %2 s outside 0.001..1 s").arg(path).arg(d));
    if (options.annotationSignals < 1 || options.annotationSignals > 64)
        return (QStringLiteral("%1: annotation signals %2 outside 1..64")
                    .arg(path)
                    .arg(options.annotationSignals));
    if (!(options.silentChannelLagS > 0.0))
        return (QStringLiteral("%1: silent-channel lag %2 s must be positive")
                    .arg(path)
                    .arg(options.silentChannelLagS));
    if (channels.empty() || int(channels.size()) + options.annotationSignals > kEdfMaxSignals)
        return (QStringLiteral("%1: %2 channels; need 1..%3")
                    .arg(path)
                    .arg(channels.size())
                    .arg(kEdfMaxSignals - options.annotationSignals));
    for (std::size_t i = 0; i < channels.size(); ++i) {
        const EdfChannelSpec &c = channels[i];
        const QString where = QStringLiteral("%1: channel %2 '%3'").arg(path).arg(i).arg(c.label);
        if (c.label.trimmed().isEmpty() || c.label.size() > 16 || !isPrintableAscii(c.label))
            return (where + QStringLiteral(": label must be 1..16 printable ASCII characters"));
        if (c.physicalUnit.size() > 8 || !isPrintableAscii(c.physicalUnit))
            return (where + QStringLiteral(": physical unit must be at most 8 printable ASCII characters"));
        if (c.transducer.size() > 80 || !isPrintableAscii(c.transducer) || c.prefilter.size() > 80 ||
            !isPrintableAscii(c.prefilter))
            return (where + QStringLiteral(": transducer and prefilter must be at most 80 ASCII characters"));
        const double perRecord = c.sampleRateHz * d;
        if (!std::isfinite(perRecord) || std::lround(perRecord) < 1 ||
            std::abs(perRecord - double(std::lround(perRecord))) > 1e-6)
            return (where +
                    QStringLiteral(": sample rate %1 Hz is not a whole number of samples per %2 s record")
                        .arg(c.sampleRateHz)
                        .arg(d));
        if (!std::isfinite(c.physicalMin) || !std::isfinite(c.physicalMax) || c.physicalMin == c.physicalMax)
            return (where + QStringLiteral(": physical minimum and maximum must be finite and differ"));
        if (c.digitalMin < -32768 || c.digitalMax > 32767 || c.digitalMin >= c.digitalMax)
            return (where +
                    QStringLiteral(": digital range %1..%2 must lie in -32768..32767, minimum below maximum")
                        .arg(c.digitalMin)
                        .arg(c.digitalMax));
    }
    for (const QString &field :
         {info.subjectCode, info.equipment, info.technician, info.adminCode, info.recordingNote}) {
        if (!isPrintableAscii(field) || field.size() > 40)
            return (QStringLiteral("%1: header field '%2' must be at most 40 printable ASCII characters")
                        .arg(path, field));
    }
    const int year = info.start.isValid() ? info.start.date().year() : QDate::currentDate().year();
    if (year < 1985 || year > 2084)
        return (QStringLiteral("%1: start year %2 outside EDF's 1985..2084").arg(path).arg(year));
    return {};
}

bool applyEdfHeader(int handle, const std::vector<EdfChannelSpec> &channels,
                    const std::vector<int> &samplesPerRecord, const EdfRecordingInfo &info,
                    const EdfRecorderOptions &options)
{
    const int h = handle;
    bool ok = true;
    for (int i = 0; i < int(channels.size()); ++i) {
        const EdfChannelSpec &c = channels[std::size_t(i)];
        ok = ok && edf_set_samplefrequency(h, i, samplesPerRecord[std::size_t(i)]) == 0;
        ok = ok && edf_set_physical_maximum(h, i, c.physicalMax) == 0;
        ok = ok && edf_set_physical_minimum(h, i, c.physicalMin) == 0;
        ok = ok && edf_set_digital_maximum(h, i, c.digitalMax) == 0;
        ok = ok && edf_set_digital_minimum(h, i, c.digitalMin) == 0;
        ok = ok && edf_set_label(h, i, c.label.toLatin1().constData()) == 0;
        ok = ok && edf_set_physical_dimension(h, i, c.physicalUnit.toLatin1().constData()) == 0;
        ok = ok && edf_set_transducer(h, i, c.transducer.toLatin1().constData()) == 0;
        ok = ok && edf_set_prefilter(h, i, c.prefilter.toLatin1().constData()) == 0;
    }
    // EDFlib's unit for the record duration is 10 us.
    ok = ok && edf_set_datarecord_duration(h, int(std::lround(options.recordDurationS * 1e5))) == 0;
    ok = ok && edf_set_number_of_annotation_signals(h, options.annotationSignals) == 0;
    const QDateTime start = info.start.isValid() ? info.start : QDateTime::currentDateTime();
    const QDate date = start.date();
    const QTime time = start.time();
    ok = ok && edf_set_startdatetime(h, date.year(), date.month(), date.day(), time.hour(), time.minute(),
                                     time.second()) == 0;
    ok = ok && edf_set_subsecond_starttime(h, time.msec() * 10000) == 0; // 100 ns units
    if (!info.subjectCode.isEmpty())
        ok = ok && edf_set_patientcode(h, info.subjectCode.toLatin1().constData()) == 0;
    ok = ok && edf_set_equipment(h, info.equipment.toLatin1().constData()) == 0;
    if (!info.technician.isEmpty())
        ok = ok && edf_set_technician(h, info.technician.toLatin1().constData()) == 0;
    if (!info.adminCode.isEmpty())
        ok = ok && edf_set_admincode(h, info.adminCode.toLatin1().constData()) == 0;
    if (!info.recordingNote.isEmpty())
        ok = ok && edf_set_recording_additional(h, info.recordingNote.toLatin1().constData()) == 0;
    return ok;
}

} // namespace sare::storage
