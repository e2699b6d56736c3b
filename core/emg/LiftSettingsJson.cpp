#include "core/emg/LiftSettingsJson.h"

namespace sare::emg {

QJsonObject liftSettingsJson(const OnsetSettings &onset, const StrainSegmentationSettings &strain,
                             const QString &strainChannel)
{
    QJsonObject lifts;
    if (strainChannel.isEmpty()) {
        lifts["source"] = QStringLiteral("envelope");
        lifts["onset_rule"] = onset.rule == OnsetSettings::ThresholdRule::BaselineSd
                                  ? QStringLiteral("baseline_mean_plus_k_sd")
                                  : QStringLiteral("baseline_plus_fraction_of_peak");
        lifts["onset_k"] = onset.sdMultiplier;
        lifts["onset_fraction"] = onset.peakFraction;
        lifts["baseline_window"] = onset.baselineWindow == OnsetSettings::BaselineWindow::Quietest
                                       ? QStringLiteral("quietest")
                                       : QStringLiteral("first");
        lifts["baseline_s"] = onset.baselineWindowS;
        lifts["min_active_s"] = onset.minActiveDurationS;
        lifts["merge_gap_s"] = onset.mergeGapS;
    } else {
        lifts["source"] = QStringLiteral("strain");
        lifts["strain_channel"] = strainChannel;
        lifts["strain_polarity"] = strain.polarity == StrainSegmentationSettings::Polarity::Rising
                                       ? QStringLiteral("rising")
                                       : QStringLiteral("falling");
        lifts["strain_upper_fraction"] = strain.upperFraction;
        lifts["strain_lower_fraction"] = strain.lowerFraction;
        lifts["min_lift_s"] = strain.minDurationS;
    }
    return lifts;
}

} // namespace sare::emg
