#include "app/cli/EmgSummaryOptions.h"

#include <stdexcept>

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

// Welch's window, overlap and band for MDF and MNF (docs/architecture.md,
// "Spectral fatigue indices"); the band follows the band-pass unless given.
std::optional<emg::SpectralFatigueSettings> spectralSettings(const CommandLine &cl,
                                                             const emg::EmgPipelineSettings &pipeline)
{
    static const QStringList kSpectralOptions{"spectral-window", "spectral-overlap", "spectral-low",
                                              "spectral-high"};
    if (cl.flag("no-spectral")) {
        for (const QString &name : kSpectralOptions)
            if (cl.has(name))
                throw UsageError(QStringLiteral("--%1 and --no-spectral contradict each other").arg(name));
        return std::nullopt;
    }
    emg::SpectralFatigueSettings s;
    s.windowS = cl.number("spectral-window", s.windowS, 1e-6, 3600.0);
    s.overlapFraction = cl.number("spectral-overlap", s.overlapFraction, 0.0, 1.0);
    if (s.overlapFraction >= 1.0)
        throw UsageError(
            QStringLiteral("--spectral-overlap (%1) must be below 1: the windows would not advance")
                .arg(s.overlapFraction));
    s.bandLowHz = cl.number("spectral-low", pipeline.bandPassLowHz, 0.0, 1e9);
    s.bandHighHz = cl.number("spectral-high", pipeline.bandPassHighHz, 1e-6, 1e9);
    if (s.bandLowHz >= s.bandHighHz)
        throw UsageError(
            QStringLiteral("the MDF/MNF band is upside down: --spectral-low (%1 Hz) must be below "
                           "--spectral-high (%2 Hz)%3")
                .arg(s.bandLowHz)
                .arg(s.bandHighHz)
                .arg(cl.has("spectral-low") && cl.has("spectral-high")
                         ? QString()
                         : QStringLiteral(" (the one not given follows the band-pass)")));
    try {
        s.validate();
    } catch (const std::invalid_argument &e) {
        throw UsageError(QStringLiteral("spectral fatigue: %1").arg(QString::fromUtf8(e.what())));
    }
    return s;
}

} // namespace

QStringList emgSummaryFlags()
{
    return {"no-spectral"};
}

QStringList emgSummaryValueOptions()
{
    return {"format",           "channel",          "fs",
            "strain-channel",   "strain-polarity",  "strain-upper",
            "strain-lower",     "min-lift-s",       "onset-rule",
            "onset-k",          "onset-fraction",   "baseline-window",
            "baseline-s",       "min-active-s",     "merge-gap-s",
            "bandpass-low",     "bandpass-high",    "bandpass-order",
            "envelope-lowpass", "envelope-order",   "notch",
            "notch-q",          "rms-window-ms",    "rectification",
            "spectral-window",  "spectral-overlap", "spectral-low",
            "spectral-high"};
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
    o.spectral = spectralSettings(cl, o.pipeline);
    return o;
}

} // namespace sare::cli
