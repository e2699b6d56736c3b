#pragma once
// Zero-phase (forward-backward) filtering as scipy.signal.sosfiltfilt with its
// defaults: odd extension of padLength() samples at both ends, steady-state
// initial conditions scaled by the first sample of each pass.

#include "core/emg/SecondOrderSections.h"

#include <span>
#include <vector>

namespace sare::emg {

// 3 * (2 * sections + 1 - min(#sections with b2 == 0, #sections with a2 == 0)).
std::size_t sosfiltfiltPadLength(const SosCascade &sos);

// 2*x[0] - x[pad..1], x, 2*x[n-1] - x[n-2..n-1-pad]; needs pad < x.size().
std::vector<double> oddExtension(std::span<const double> x, std::size_t pad);

// Throws std::invalid_argument when the input is not longer than the pad length.
std::vector<double> sosFiltFilt(const SosCascade &sos, std::span<const double> input);

void requireLongerThanPad(std::size_t inputLength, std::size_t padLength);

} // namespace sare::emg
