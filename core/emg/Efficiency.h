#pragma once
// Assist efficiency, paper eq. 9:  E = 1 - EMG_assist / EMG_no-assist,
// for peak EMG and iEMG, per subject in the loaded and unloaded conditions,
// as fractions (0.32 = 32 % less activity with the suit).

#include "core/emg/AmplitudeNormalisation.h"

#include <string>

namespace sare::emg {

// Eq. 9. Throws std::invalid_argument naming `what` when unassisted <= 0,
// assisted < 0 or either is not finite.
double efficiency(double assisted, double unassisted, const std::string &what = "EMG");

struct EfficiencyPair {
    double peak = 0.0;
    double iemg = 0.0;
};

// Eq. 9 on both measures of one comparison; `condition` names it in errors ("loaded").
EfficiencyPair efficiencyOf(const AssistComparison &comparison, const std::string &condition = {});

struct SubjectEfficiency {
    EfficiencyPair loaded;
    EfficiencyPair unloaded;
};

// Both conditions of one subject. Throws std::invalid_argument when the two
// comparisons were made with different normalisations (they must share the
// subject's one reference).
SubjectEfficiency subjectEfficiency(const AssistComparison &unloaded, const AssistComparison &loaded);

} // namespace sare::emg
