#pragma once
// One lift (a flexion-extension cycle) as a time interval [startS, endS) in
// recording time, so that channels at different sample rates (SKS strain at
// 500 Hz, EMG at 10 kHz) can each be cut at the same moments.

#include "core/emg/SampleRange.h"

#include <cstddef>

namespace sare::emg {

struct LiftWindow {
    double startS = 0.0; // recording time of the first sample of the lift
    double endS = 0.0;   // recording time just after the last sample

    double durationS() const { return endS - startS; }

    // The samples of a channel (rate sampleRateHz, first sample at
    // startOffsetS, sampleCount samples) whose times fall in [startS, endS),
    // clamped to the channel. Throws std::invalid_argument for a bad rate.
    SampleRange samplesIn(double sampleRateHz, double startOffsetS, std::size_t sampleCount) const;

    // The interval covered by samples [range.begin, range.end) of a channel.
    static LiftWindow fromSamples(const SampleRange &range, double sampleRateHz, double startOffsetS);
};

} // namespace sare::emg
