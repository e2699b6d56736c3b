#pragma once
// Onset/offset detection on an EMG envelope: a sample is active when it
// exceeds a threshold set from a quiet baseline window, either
//   mean + k * SD of the baseline          (ThresholdRule::BaselineSd), or
//   mean + f * (peak - mean)               (ThresholdRule::PeakFraction).
// Active runs separated by gaps shorter than mergeGapS are joined first, then
// runs shorter than minActiveDurationS are dropped (blips).

#include "core/emg/SampleRange.h"

#include <span>
#include <vector>

namespace sare::emg {

struct OnsetSettings {
    enum class ThresholdRule { BaselineSd, PeakFraction };
    enum class BaselineWindow { Quietest, First };

    ThresholdRule rule = ThresholdRule::BaselineSd;
    BaselineWindow baselineWindow = BaselineWindow::Quietest;
    double baselineWindowS = 0.5;    // length of the baseline window
    double sdMultiplier = 3.0;       // k, for BaselineSd
    double peakFraction = 0.1;       // f in (0, 1), for PeakFraction
    double minActiveDurationS = 0.1; // shorter active runs are rejected
    double mergeGapS = 0.05;         // quiet gaps shorter than this are bridged

    // Throws std::invalid_argument naming the first bad field.
    void validate() const;
};

struct OnsetDetection {
    double baselineMean = 0.0;
    double baselineSd = 0.0; // n - 1
    SampleRange baselineRange;
    double threshold = 0.0;
    std::vector<SampleRange> bursts; // sorted, non-overlapping [begin, end)
};

class OnsetDetector {
public:
    explicit OnsetDetector(const OnsetSettings &settings = {}); // validates
    const OnsetSettings &settings() const { return m_settings; }

    // Throws std::invalid_argument for an empty or non-finite envelope, a
    // non-positive rate, or a baseline window longer than the signal.
    OnsetDetection analyse(std::span<const double> envelope, double sampleRateHz) const;
    std::vector<SampleRange> detect(std::span<const double> envelope, double sampleRateHz) const
    {
        return analyse(envelope, sampleRateHz).bursts;
    }

private:
    OnsetSettings m_settings;
};

} // namespace sare::emg
