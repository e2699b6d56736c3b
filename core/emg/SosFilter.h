#pragma once
// Straightforward cascade filtering in transposed direct form II, with the
// recurrence and operation order of scipy.signal.sosfilt, and SciPy's
// steady-state initial conditions (lfilter_zi per section, sosfilt_zi scaling).
// This is the reference implementation the fast EMG pipeline is checked against.

#include "core/emg/SecondOrderSections.h"

#include <array>
#include <span>
#include <vector>

namespace sare::emg {

// Two delay values per section, as scipy's zi[section] = [z0, z1].
using SosState = std::vector<std::array<double, 2>>;

// Steady-state state of one section for a unit step input (scipy.signal.lfilter_zi).
std::array<double, 2> sectionStepState(const Biquad &section);

// Steady-state state of the cascade for a unit step (scipy.signal.sosfilt_zi):
// each section's lfilter_zi scaled by the DC gain of the sections before it.
SosState sosStepState(const SosCascade &sos);

// Filters `input` through the cascade starting from `state` (updated to the
// final state). Throws std::invalid_argument if the state size does not match
// or a section has a0 != 1.
std::vector<double> sosFilter(const SosCascade &sos, std::span<const double> input, SosState &state);
std::vector<double> sosFilter(const SosCascade &sos, std::span<const double> input); // zero initial state

void validateSos(const SosCascade &sos);

} // namespace sare::emg
