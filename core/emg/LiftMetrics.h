#pragma once
// Amplitude measures of one lift (or of any stretch of a channel):
//   peak     = max of the linear envelope over the lift
//   iEMG     = trapezoidal integral of the rectified signal over the lift's
//              samples (trapezoidIntegral of EmgMeasures.h, as the channel's
//              iEMG), in signal unit x seconds (V*s for a signal in volts)
//   duration = sample count / rate
//   cycle    = the envelope resampled to 0..100 % of the lift (101 points,
//              linear interpolation), for mean +- SD curves across lifts.

#include "core/emg/SampleRange.h"

#include <span>
#include <vector>

namespace sare::emg {

inline constexpr std::size_t kCyclePoints = 101; // 0, 1, ..., 100 % of the lift

struct LiftMetrics {
    double peak = 0.0;
    double iemg = 0.0; // signal unit x s
    double durationS = 0.0;
    std::vector<double> cycleEnvelope; // kCyclePoints values
};

// Throws std::invalid_argument for an empty or non-finite input.
double peakOf(std::span<const double> envelope);
// Linear resampling of x onto `points` equally spaced positions from its first
// to its last sample (points >= 2). A single sample gives a constant curve.
std::vector<double> resampleToCycle(std::span<const double> x, std::size_t points = kCyclePoints);

// Metrics of samples [range.begin, range.end) of a channel's rectified signal
// and envelope (same length, same rate). Throws std::invalid_argument for an
// empty range, a range past the end, mismatched lengths, non-finite samples
// or a bad rate.
LiftMetrics measureLift(std::span<const double> rectified, std::span<const double> envelope,
                        double sampleRateHz, const SampleRange &range);

} // namespace sare::emg
