#pragma once
// Efficiency across subjects: per-subject E (eq. 9), mean / SD / 95 % CI of
// each measure over subjects (the paper's 32 % +- 15 %), and paired t-tests
// of assisted against unassisted amplitudes when there are >= 2 subjects.

#include "core/emg/AmplitudeNormalisation.h"
#include "core/emg/Efficiency.h"
#include "core/emg/SampleStatistics.h"

#include <QString>

#include <optional>
#include <span>
#include <vector>

namespace sare::emg {

struct SubjectTrials {
    QString subject; // pseudonymous code, names the subject in errors
    AssistComparison unloaded;
    AssistComparison loaded;
};

struct MeasureResult {
    SampleSummary efficiency;         // E across subjects (fractions)
    std::optional<PairedTTest> tTest; // assisted vs unassisted amplitudes, n >= 2
};

struct GroupEfficiency {
    std::vector<SubjectEfficiency> perSubject; // same order as the input
    MeasureResult peakLoaded;
    MeasureResult peakUnloaded;
    MeasureResult iemgLoaded;
    MeasureResult iemgUnloaded;
};

// Throws std::invalid_argument for no subjects, or naming the subject whose
// trials cannot give an efficiency.
GroupEfficiency groupEfficiency(std::span<const SubjectTrials> subjects, double confidenceLevel = 0.95);

} // namespace sare::emg
