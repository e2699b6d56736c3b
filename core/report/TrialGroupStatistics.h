#pragma once
// The group step of a trial result (DESIGN §9): over the subjects counted in the group (both
// load conditions), eq. 9's E of each measure with mean ± SD, CI and the paired t-test
// (core/emg/GroupEfficiency), E by lift phase and strain bin, and the MDF/MNF slopes assisted
// against unassisted (FatigueComparison.h). TrialResultBuilder ends with
// it and a pooled study report (PooledTrialResult.h) runs it again over every site's subjects,
// so one trial's group and a pooled group are the same computation.

#include "core/report/TrialResult.h"

#include <optional>
#include <span>

namespace sare::report {

// Each in-group subject's assisted and unassisted amplitudes are taken back from its scenario
// results (the runs' means, on the subject's normalisation reference), in the order given;
// nullopt when no subject is in the group. Throws std::invalid_argument naming a subject whose
// runs cannot give an efficiency.
std::optional<GroupResult> groupResultOf(std::span<const SubjectResult> subjects,
                                         emg::NormalisationMethod normalisation, double confidenceLevel);

} // namespace sare::report
