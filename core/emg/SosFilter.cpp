#include "core/emg/SosFilter.h"

#include <stdexcept>
#include <string>

namespace sare::emg {

void validateSos(const SosCascade &sos)
{
    if (sos.empty())
        throw std::invalid_argument("a second-order-section filter needs at least one section");
    for (std::size_t i = 0; i < sos.size(); ++i) {
        if (sos[i].a0 != 1.0)
            throw std::invalid_argument("section " + std::to_string(i) +
                                        " has a0 = " + std::to_string(sos[i].a0) +
                                        "; second-order sections must be normalised to a0 = 1");
    }
}

std::array<double, 2> sectionStepState(const Biquad &s)
{
    // Solves zi = A*zi + B for the companion form of [1, a1, a2] (scipy.signal.lfilter_zi):
    //   (1 + a1) zi0 - zi1 = b1 - a1 b0,  a2 zi0 + zi1 = b2 - a2 b0.
    const double b0 = s.b0 / s.a0, b1 = s.b1 / s.a0, b2 = s.b2 / s.a0;
    const double a1 = s.a1 / s.a0, a2 = s.a2 / s.a0;
    const double rhs0 = b1 - a1 * b0;
    const double rhs1 = b2 - a2 * b0;
    const double denominator = 1.0 + a1 + a2;
    if (denominator == 0.0)
        throw std::invalid_argument("section has a pole at z = 1: no steady state for a step input");
    const double zi0 = (rhs0 + rhs1) / denominator;
    return {zi0, rhs1 - a2 * zi0};
}

SosState sosStepState(const SosCascade &sos)
{
    validateSos(sos);
    SosState state(sos.size());
    double scale = 1.0;
    for (std::size_t i = 0; i < sos.size(); ++i) {
        const std::array<double, 2> zi = sectionStepState(sos[i]);
        state[i] = {scale * zi[0], scale * zi[1]};
        // b.sum()/a.sum() is this section's gain at DC: the steady state of its step response.
        scale *= (sos[i].b0 + sos[i].b1 + sos[i].b2) / (sos[i].a0 + sos[i].a1 + sos[i].a2);
    }
    return state;
}

std::vector<double> sosFilter(const SosCascade &sos, std::span<const double> input, SosState &state)
{
    validateSos(sos);
    if (state.size() != sos.size())
        throw std::invalid_argument("filter state has " + std::to_string(state.size()) +
                                    " sections, the filter " + std::to_string(sos.size()));
    std::vector<double> output(input.size());
    for (std::size_t n = 0; n < input.size(); ++n) {
        double x = input[n];
        for (std::size_t s = 0; s < sos.size(); ++s) {
            const Biquad &c = sos[s];
            std::array<double, 2> &z = state[s];
            const double y = c.b0 * x + z[0];
            z[0] = c.b1 * x - c.a1 * y + z[1];
            z[1] = c.b2 * x - c.a2 * y;
            x = y;
        }
        output[n] = x;
    }
    return output;
}

std::vector<double> sosFilter(const SosCascade &sos, std::span<const double> input)
{
    SosState state(sos.size(), {0.0, 0.0});
    return sosFilter(sos, input, state);
}

} // namespace sare::emg
