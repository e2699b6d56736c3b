#pragma once
// The report's fatigue section (docs/reports.md, "Fatigue"; issue 24), as text and figure data
// from a TrialResult: per subject and scenario the MDF slope over the included lifts (Hz per lift)
// with its CI and n, the group's comparison of assisted against unassisted slopes per load
// condition with the paired t-test, and the MDF per lift number for the figure. The PDF and the
// Reports screen's "Fatigue" tab print these strings and plot mdfCurves().

#include "ui/report/ReportTables.h"

#include <vector>

namespace sare::report {

// One scenario's MDF by lift number: the mean across the subjects' included lifts of that number,
// ± SD across them (absent, NaN, with one subject), and how many subjects each point has.
struct FatigueCurve {
    trial::TrialScenario scenario = trial::TrialScenario::UnloadedUnassisted;
    int subjects = 0; // with at least one point
    std::vector<int> lift;
    std::vector<double> mean;
    std::vector<double> sd;
    std::vector<int> n;
};

class FatigueText {
    Q_DECLARE_TR_FUNCTIONS(FatigueText)
public:
    static bool hasFatigue(const TrialResult &result); // the result was made with the spectral stage
    static QString slope(double hzPerLift);            // "-0.35"
    // The four assisted / unassisted scenarios that have a point, in kAllScenarios order.
    static std::vector<FatigueCurve> mdfCurves(const TrialResult &result);
    static ReportTable slopeTable(const TrialResult &result);
    static ReportTable comparisonTable(const TrialResult &result);
};

} // namespace sare::report
