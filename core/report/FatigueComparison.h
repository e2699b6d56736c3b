#pragma once
// The group's fatigue comparison (docs/reports.md, "Fatigue"; issue 24): per load condition,
// each in-group subject's MDF and MNF slope over its included lifts (Hz per lift, the primary
// unit: lifts are paced by the cue, so a lift is the unit of work whatever the pacing) in the
// assisted and the unassisted run, mean ± SD of each, and the paired t-test of assisted against
// unassisted across the subjects that have both slopes. A slower fall of MDF with assistance
// (a less negative slope) is what an assist that spares the muscle would show (De Luca 1984,
// CRC Crit. Rev. Biomed. Eng.; Cifrek et al. 2009, Clin. Biomech.).

#include "core/emg/SampleStatistics.h"
#include "core/trial/TrialScenario.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <span>
#include <vector>

namespace sare::report {

struct SubjectResult;

struct SlopeComparison {
    std::vector<QString> subjects;                       // with both slopes, in the group's order
    std::vector<double> assisted;                        // Hz per lift, one per subject above
    std::vector<double> unassisted;                      // Hz per lift
    std::optional<emg::SampleSummary> assistedSummary;   // n >= 1
    std::optional<emg::SampleSummary> unassistedSummary; // n >= 1
    std::optional<emg::PairedTTest> test;                // n >= 2
    QString testUnavailable;                             // why no test; empty with one
    QStringList missing; // "S03: loaded, assisted: 1 lift with spectral indices; a slope needs 2"
};

struct FatigueComparison {
    SlopeComparison mdf;
    SlopeComparison mnf;
};

// Over the subjects in the group (SubjectResult::inGroup), their runs' ScenarioResult::fatigue;
// nullopt when none of them has a fatigue trend in the condition's runs.
std::optional<FatigueComparison> fatigueComparisonOf(std::span<const SubjectResult> subjects,
                                                     trial::TrialScenario assisted,
                                                     trial::TrialScenario unassisted, double confidenceLevel);

} // namespace sare::report
