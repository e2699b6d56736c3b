#include "app/cli/EmgSummaryOptions.h"

namespace sare::cli {

namespace {

QString choice(const CommandLine &cl, const QString &name, const QStringList &allowed)
{
    const QString v = cl.text(name, allowed.first());
    if (!allowed.contains(v))
        throw UsageError(
            QStringLiteral("--%1: '%2' is not one of %3").arg(name, v, allowed.join(QLatin1Char('|'))));
    return v;
}

// Same option names and ranges as `sare emg filter`.
emg::EmgPipelineSettings pipelineSettings(const CommandLine &cl)
{
    emg::EmgPipelineSettings s;
    s.bandPassLowHz = cl.number("bandpass-low", s.bandPassLowHz, 1e-6, 1e9);
    s.bandPassHighHz = cl.number("bandpass-high", s.bandPassHighHz, 1e-6, 1e9);
    s.bandPassOrder = cl.integer("bandpass-order", s.bandPassOrder, 1, 10);
    s.envelopeLowPassHz = cl.number("envelope-lowpass", s.envelopeLowPassHz, 1e-6, 1e9);
    s.envelopeOrder = cl.integer("envelope-order", s.envelopeOrder, 1, 10);
    s.notchEnabled = cl.has("notch");
    s.notchHz = cl.number("notch", s.notchHz, 1e-6, 1e9);
    s.notchQ = cl.number("notch-q", s.notchQ, 1e-6, 1e6);
    s.movingRmsWindowMs = cl.number("rms-window-ms", s.movingRmsWindowMs, 0.0, 1e7);
    const QString rect = cl.text("rectification", QStringLiteral("full-wave"));
    if (rect != QLatin1String("full-wave"))
        throw UsageError(QStringLiteral("--rectification: '%1' is not supported (full-wave)").arg(rect));
    return s;
}

emg::OnsetSettings onsetSettings(const CommandLine &cl)
{
    emg::OnsetSettings s;
    s.rule = choice(cl, "onset-rule", {"sd", "peak"}) == QLatin1String("sd")
                 ? emg::OnsetSettings::ThresholdRule::BaselineSd
                 : emg::OnsetSettings::ThresholdRule::PeakFraction;
    s.baselineWindow = choice(cl, "baseline-window", {"quietest", "first"}) == QLatin1String("quietest")
                           ? emg::OnsetSettings::BaselineWindow::Quietest
                           : emg::OnsetSettings::BaselineWindow::First;
    s.sdMultiplier = cl.number("onset-k", s.sdMultiplier, 0.0, 100.0);
    s.peakFraction = cl.number("onset-fraction", s.peakFraction, 1e-6, 0.999999);
    s.baselineWindowS = cl.number("baseline-s", s.baselineWindowS, 1e-6, 3600.0);
    s.minActiveDurationS = cl.number("min-active-s", s.minActiveDurationS, 0.0, 3600.0);
    s.mergeGapS = cl.number("merge-gap-s", s.mergeGapS, 0.0, 3600.0);
    return s;
}

emg::StrainSegmentationSettings strainSettings(const CommandLine &cl)
{
    emg::StrainSegmentationSettings s;
    s.polarity = choice(cl, "strain-polarity", {"rising", "falling"}) == QLatin1String("rising")
                     ? emg::StrainSegmentationSettings::Polarity::Rising
                     : emg::StrainSegmentationSettings::Polarity::Falling;
    s.upperFraction = cl.number("strain-upper", s.upperFraction, 1e-6, 0.999999);
    s.lowerFraction = cl.number("strain-lower", s.lowerFraction, 0.0, 0.999999);
    s.minDurationS = cl.number("min-lift-s", s.minDurationS, 0.0, 3600.0);
    if (s.lowerFraction >= s.upperFraction)
        throw UsageError(QStringLiteral("--strain-lower (%1) must be below --strain-upper (%2)")
                             .arg(s.lowerFraction)
                             .arg(s.upperFraction));
    return s;
}

} // namespace

QStringList emgSummaryValueOptions()
{
    return {"format",           "channel",         "fs",
            "strain-channel",   "strain-polarity", "strain-upper",
            "strain-lower",     "min-lift-s",      "onset-rule",
            "onset-k",          "onset-fraction",  "baseline-window",
            "baseline-s",       "min-active-s",    "merge-gap-s",
            "bandpass-low",     "bandpass-high",   "bandpass-order",
            "envelope-lowpass", "envelope-order",  "notch",
            "notch-q",          "rms-window-ms",   "rectification"};
}

EmgSummaryOptions parseEmgSummaryOptions(const CommandLine &cl)
{
    EmgSummaryOptions o;
    const QString formatName = cl.text("format", QStringLiteral("auto"));
    const auto format = storage::importFormatFromName(formatName);
    if (!format)
        throw UsageError(
            QStringLiteral("--format: '%1' is not one of auto|csv|labchart|edf").arg(formatName));
    o.import.format = *format;
    o.import.fsHz = cl.number("fs", 0.0, 1e-6, 1e7);
    o.channelNames = cl.values("channel");
    o.strainChannelName = cl.text("strain-channel");
    if (cl.has("strain-channel") && o.strainChannelName.isEmpty())
        throw UsageError(QStringLiteral("--strain-channel needs a channel name or number"));
    o.pipeline = pipelineSettings(cl);
    o.onset = onsetSettings(cl);
    o.strain = strainSettings(cl);
    return o;
}

} // namespace sare::cli
