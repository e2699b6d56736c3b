#pragma once
// results.json (DESIGN §10): per subject `efficiency.peak_loaded`,
// `peak_unloaded`, `iemg_loaded`, `iemg_unloaded` as fractions, and for the
// group each with `mean` and `sd` (plus n, CI and the paired t-test), the
// scenario runs and lifts with their amplitudes, and the exclusions. Written
// from a TrialResult, as the CSV, so the two cannot disagree.

#include "core/report/TrialResult.h"

#include <QJsonObject>

namespace sare::report {

inline constexpr int kTrialResultJsonVersion = 1;

QJsonObject toJson(const TrialResult &result);
// results.json's "group": n, subjects, per E measure mean, SD, CI, t-test and sample size.
QJsonObject groupJson(const GroupResult &group);

// The model back from what toJson wrote (e.g. stored in a database), so a
// report can be printed again from the same numbers: toJson(fromJson(j)) == j.
// Throws std::invalid_argument naming the first missing or mistyped field
// ("subjects[0].scenarios[2].peak.mean").
TrialResult trialResultFromJson(const QJsonObject &json);

} // namespace sare::report
