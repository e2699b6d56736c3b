#pragma once
// Splits a trial into lifts. With a strain channel (the suit's SKS), one lift
// is one flexion-extension cycle: the strain rises above the upper threshold
// and later falls below the lower one (hysteresis); the lift starts where the
// strain last left the lower threshold and ends where it returns under it.
// Thresholds are fractions of the channel's strain range (max - min). Without
// strain, lifts are the EMG envelope's bursts from the OnsetDetector.
// Cycles cut by the start or end of the recording are not lifts.

#include "core/emg/LiftWindow.h"
#include "core/emg/OnsetDetector.h"

#include <span>
#include <vector>

namespace sare::emg {

struct StrainSegmentationSettings {
    // Rising: strain grows with flexion. Falling: the signal drops with
    // flexion (e.g. raw SKS pressure, which falls as the spine bends).
    enum class Polarity { Rising, Falling };

    Polarity polarity = Polarity::Rising;
    double upperFraction = 0.5; // of the range above the minimum: crossing it makes a lift
    double lowerFraction = 0.2; // of the range above the minimum: falling under it ends the lift
    double minDurationS = 0.5;  // shorter cycles are rejected

    // Throws std::invalid_argument naming the first bad field.
    void validate() const;
};

class LiftSegmenter {
public:
    explicit LiftSegmenter(const StrainSegmentationSettings &strain = {}, const OnsetSettings &onset = {});

    const StrainSegmentationSettings &strainSettings() const { return m_strain; }
    const OnsetSettings &onsetSettings() const { return m_onset.settings(); }

    // Lifts in recording time from a strain channel. Throws std::invalid_argument
    // for an empty or non-finite trace, a bad rate or a flat trace (no range).
    std::vector<LiftWindow> fromStrain(std::span<const double> strain, double sampleRateHz,
                                       double startOffsetS = 0.0) const;
    // Lifts in recording time from an EMG envelope's bursts.
    std::vector<LiftWindow> fromEnvelope(std::span<const double> envelope, double sampleRateHz,
                                         double startOffsetS = 0.0) const;

private:
    StrainSegmentationSettings m_strain;
    OnsetDetector m_onset;
};

} // namespace sare::emg
