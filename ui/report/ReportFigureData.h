#pragma once
// What the report's figures plot, taken from a TrialResult: the bars of E per
// measure and condition (this trial's mean +- SD with each subject's value,
// the paper's beside it for reference; cf. the paper's Fig. 7b) and the
// envelope over the normalised lift cycle per scenario (Fig. 7a). The PDF
// painter and the Reports screen's Qwt chart (EfficiencyBarPlot) both plot these.

#include "ui/report/ReportTables.h"

#include <optional>
#include <vector>

namespace sare::report {

struct EfficiencyBar {
    EfficiencyMeasure measure = EfficiencyMeasure::PeakLoaded;
    std::optional<emg::SampleSummary> trial; // absent without group statistics
    std::vector<double> subjects;            // E of each subject in the group
    PaperEfficiency paper{};
};

std::vector<EfficiencyBar> efficiencyBars(const TrialResult &result);

// One scenario's envelope over the lift cycle (0..100 %): the mean across the
// subjects of each subject's mean envelope over its included lifts, +- SD
// across subjects (absent with one subject).
struct CycleCurve {
    trial::TrialScenario scenario = trial::TrialScenario::UnloadedUnassisted;
    int subjects = 0;
    std::vector<double> mean;
    std::vector<double> sd;
};

// The scenarios that have cycle envelopes, in kAllScenarios order; empty when
// the result carries none.
std::vector<CycleCurve> cycleCurves(const TrialResult &result);

// Each included lift's peak or iEMG, for the per-lift scatter when there are no envelopes.
struct LiftPoint {
    trial::TrialScenario scenario;
    int subjectIndex;
    int lift;
    double value;
};
std::vector<LiftPoint> liftPoints(const TrialResult &result, bool peak);

} // namespace sare::report
