#include "app/cli/EmgSummaryOutput.h"

#include "app/cli/EmgLiftDetailOutput.h"
#include "app/cli/EmgSpectralOutput.h"

#include "core/emg/LiftSettingsJson.h"

#include <QJsonArray>
#include <QJsonValue>

namespace sare::cli {

namespace {

QJsonValue optionalNumber(const std::optional<double> &v)
{
    return v ? QJsonValue(*v) : QJsonValue();
}

QJsonObject summaryJson(const std::optional<emg::SampleSummary> &s)
{
    QJsonObject o;
    o["n"] = s ? qint64(s->n) : 0;
    o["mean"] = s ? QJsonValue(s->mean) : QJsonValue();
    o["sd"] = s ? optionalNumber(s->sd) : QJsonValue();
    o["ci95_low"] = s ? optionalNumber(s->ciLow) : QJsonValue();
    o["ci95_high"] = s ? optionalNumber(s->ciHigh) : QJsonValue();
    return o;
}

QJsonObject settingsJson(const emg::EmgPipelineSettings &pipeline, const emg::OnsetSettings &onset,
                         const emg::StrainSegmentationSettings &strain, const QString &strainChannel)
{
    QJsonObject o;
    o["pipeline"] = pipeline.toJson();
    o["lifts"] = emg::liftSettingsJson(onset, strain, strainChannel);
    o["amplitude_normalisation"] = QStringLiteral("none");
    o["iemg_unit"] = QStringLiteral("signal unit x s");
    o["confidence_level"] = 0.95;
    return o;
}

QJsonArray skippedJson(const std::vector<emg::SkippedChannel> &skipped)
{
    QJsonArray out;
    for (const emg::SkippedChannel &s : skipped)
        out.append(QJsonObject{{QStringLiteral("name"), s.name}, {QStringLiteral("reason"), s.reason}});
    return out;
}

QString number(double v)
{
    return QString::number(v, 'g', 6);
}

QString statText(const std::optional<emg::SampleSummary> &s)
{
    if (!s)
        return QStringLiteral("-");
    return s->sd ? QStringLiteral("%1 ± %2").arg(number(s->mean), number(*s->sd)) : number(s->mean);
}

QString channelText(const storage::Channel &channel, const emg::ChannelLiftAnalysis &a, bool fatigue)
{
    QString out = QStringLiteral("%1 [%2]  fs %3 Hz  %4 samples  peak %5  iEMG %6 %7·s%8  lifts %9\n")
                      .arg(channel.name, channel.unit.isEmpty() ? QStringLiteral("-") : channel.unit,
                           number(channel.sampleRateHz), QString::number(channel.samples.size()),
                           number(a.processed.peak.value), number(a.processed.iemg),
                           channel.unit.isEmpty() ? QStringLiteral("unit") : channel.unit,
                           spectralChannelText(a.spectral), QString::number(a.lifts.size()));
    const bool spectral = a.spectral.has_value();
    out += QStringLiteral("  %1 %2 %3 %4 %5 %6")
               .arg(QStringLiteral("lift"), 5)
               .arg(QStringLiteral("start_s"), 10)
               .arg(QStringLiteral("end_s"), 10)
               .arg(QStringLiteral("duration_s"), 11)
               .arg(QStringLiteral("peak"), 12)
               .arg(QStringLiteral("iemg"), 12);
    out += spectral
               ? QStringLiteral(" %1 %2\n").arg(QStringLiteral("mdf_hz"), 9).arg(QStringLiteral("mnf_hz"), 9)
               : QStringLiteral("\n");
    for (const emg::MeasuredLift &lift : a.lifts) {
        out += QStringLiteral("  %1 %2 %3 %4 %5 %6")
                   .arg(QString::number(lift.index), 5)
                   .arg(QString::number(lift.window.startS, 'f', 4), 10)
                   .arg(QString::number(lift.window.endS, 'f', 4), 10)
                   .arg(QString::number(lift.metrics.durationS, 'f', 4), 11)
                   .arg(number(lift.metrics.peak), 12)
                   .arg(number(lift.metrics.iemg), 12);
        out += spectral ? QStringLiteral(" %1 %2\n")
                              .arg(spectralCell(lift.spectral, true), 9)
                              .arg(spectralCell(lift.spectral, false), 9)
                        : QStringLiteral("\n");
    }
    out +=
        QStringLiteral("  mean ± SD over lifts: peak %1, iEMG %2, duration %3 s\n")
            .arg(statText(a.peakAcrossLifts), statText(a.iemgAcrossLifts), statText(a.durationAcrossLifts));
    if (fatigue)
        out += fatigueText(a);
    out += liftDetailText(a);
    return out;
}

} // namespace

QJsonObject channelJson(const storage::Channel &channel, const emg::ChannelLiftAnalysis &a, bool fatigue)
{
    QJsonArray lifts;
    for (const emg::MeasuredLift &lift : a.lifts) {
        QJsonObject l;
        l["index"] = qint64(lift.index);
        l["start_s"] = lift.window.startS;
        l["end_s"] = lift.window.endS;
        l["duration_s"] = lift.metrics.durationS;
        l["peak"] = lift.metrics.peak;
        l["iemg"] = lift.metrics.iemg;
        insertSpectralJson(l, lift.spectral, spectralLiftSubject(lift.index, channel.name));
        if (lift.detail)
            insertLiftDetailJson(l, *lift.detail);
        lifts.append(l);
    }
    QJsonObject stats;
    stats["peak"] = summaryJson(a.peakAcrossLifts);
    stats["iemg"] = summaryJson(a.iemgAcrossLifts);
    stats["duration_s"] = summaryJson(a.durationAcrossLifts);
    QJsonObject o;
    o["name"] = channel.name;
    o["unit"] = channel.unit;
    o["fs_hz"] = channel.sampleRateHz;
    o["samples"] = qint64(channel.samples.size());
    o["start_offset_s"] = channel.startOffsetS;
    o["peak"] = a.processed.peak.value;
    o["peak_time_s"] = channel.startOffsetS + a.processed.peak.timeS;
    o["iemg"] = a.processed.iemg;
    insertSpectralJson(o, a.spectral, spectralChannelSubject(channel.name));
    if (fatigue && a.spectral)
        o["fatigue"] = fatigueJson(a.fatigue);
    o["lift_count"] = qint64(a.lifts.size());
    o["lifts"] = lifts;
    o["lift_statistics"] = stats;
    o["iemg_cv"] = optionalNumber(a.iemgCv);
    o["lift_summary"] = a.lifts.empty() ? QJsonValue() : QJsonValue(channelLiftSummaryJson(a));
    return o;
}

QJsonObject fileSummaryJson(const QString &input, const EmgFileSummary &summary,
                            const EmgFileSummariser &summariser, bool fatigue)
{
    const EmgSummaryOptions &o = summariser.options();
    QJsonArray channelArray;
    for (std::size_t k = 0; k < summary.results.size(); ++k)
        channelArray.append(channelJson(summary.channel(k), summary.results[k], fatigue));
    QJsonObject out;
    out["file"] = input;
    out["format"] = summary.recording.format;
    QJsonObject settings = settingsJson(o.pipeline, o.onset, o.strain, summary.strainChannel);
    settings["lift_detail"] =
        liftDetailSettingsJson(summariser.liftDetail(), summary.traces, summary.phaseStrain);
    if (o.spectral)
        settings["spectral"] = o.spectral->toJson();
    out["settings"] = settings;
    out["channels"] = channelArray;
    out["skipped"] = skippedJson(summary.selection.skipped);
    return out;
}

QString fileSummaryText(const QString &input, const EmgFileSummary &summary,
                        const EmgFileSummariser &summariser, bool fatigue)
{
    QString text = QStringLiteral("%1 (%2)\n").arg(input, summary.recording.format);
    for (std::size_t k = 0; k < summary.results.size(); ++k)
        text += channelText(summary.channel(k), summary.results[k], fatigue);
    for (const emg::SkippedChannel &s : summary.selection.skipped)
        text += QStringLiteral("skipped %1: %2\n").arg(s.name, s.reason);
    text += QStringLiteral("methods: %1\n").arg(summariser.options().pipeline.describe());
    if (summariser.options().spectral)
        text += QStringLiteral("spectral: %1\n").arg(summariser.options().spectral->describe());
    return text;
}

QStringList fileSpectralProblems(const EmgFileSummary &summary)
{
    QStringList out;
    for (std::size_t k = 0; k < summary.results.size(); ++k)
        out << spectralProblems(summary.channel(k).name, summary.results[k]);
    return out;
}

} // namespace sare::cli
