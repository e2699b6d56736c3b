#pragma once
// How lifts were found, as a report's methods state it: `sare emg summary`'s
// JSON settings.lifts today, the trial reports' methods next. One place, so
// every output names the same keys.

#include "core/emg/LiftSegmenter.h"

#include <QJsonObject>
#include <QString>

namespace sare::emg {

// `strainChannel` empty: lifts from each channel's envelope (onset rule and
// its parameters); otherwise from that strain channel (polarity, thresholds).
QJsonObject liftSettingsJson(const OnsetSettings &onset, const StrainSegmentationSettings &strain,
                             const QString &strainChannel);

} // namespace sare::emg
