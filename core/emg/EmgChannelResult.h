#pragma once
// What the EMG pipeline produces for one channel.

#include <cstddef>
#include <vector>

namespace sare::emg {

struct EmgPeak {
    double value = 0.0;    // maximum of the envelope, unit of the input
    std::size_t index = 0; // sample index of the first maximum
    double timeS = 0.0;    // index / fs, relative to the channel's first sample
};

struct EmgChannelResult {
    double sampleRateHz = 0.0;
    std::vector<double> bandpassed; // zero-phase band-passed (and notched) signal
    std::vector<double> rectified;  // |bandpassed|
    std::vector<double> envelope;   // zero-phase low-passed rectified signal
    std::vector<double> movingRms;  // centred moving RMS of the band-passed signal (empty when off)
    double iemg = 0.0;              // trapezoidal integral of `rectified`, unit of the input x s
    EmgPeak peak;
};

} // namespace sare::emg
