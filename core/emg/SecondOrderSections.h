#pragma once
// A digital IIR filter as a cascade of second-order sections (biquads), in the
// row layout of scipy.signal's `sos` arrays: [b0, b1, b2, a0, a1, a2] with a0 = 1.

#include <vector>

namespace sare::emg {

struct Biquad {
    double b0 = 1.0, b1 = 0.0, b2 = 0.0;
    double a0 = 1.0, a1 = 0.0, a2 = 0.0;
};

using SosCascade = std::vector<Biquad>;

} // namespace sare::emg
