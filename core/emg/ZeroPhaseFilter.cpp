#include "core/emg/ZeroPhaseFilter.h"

#include "core/emg/SosFilter.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sare::emg {

std::size_t sosfiltfiltPadLength(const SosCascade &sos)
{
    std::size_t zeroB2 = 0, zeroA2 = 0;
    for (const Biquad &s : sos) {
        zeroB2 += s.b2 == 0.0 ? 1 : 0;
        zeroA2 += s.a2 == 0.0 ? 1 : 0;
    }
    const std::size_t taps = 2 * sos.size() + 1 - std::min(zeroB2, zeroA2);
    return 3 * taps;
}

void requireLongerThanPad(std::size_t inputLength, std::size_t padLength)
{
    if (inputLength <= padLength)
        throw std::invalid_argument("zero-phase filtering needs more than " + std::to_string(padLength) +
                                    " samples (the pad length); the input has " +
                                    std::to_string(inputLength));
}

std::vector<double> oddExtension(std::span<const double> x, std::size_t pad)
{
    if (pad >= x.size())
        throw std::invalid_argument("odd extension of " + std::to_string(pad) + " samples needs more than " +
                                    std::to_string(pad) + " samples; the input has " +
                                    std::to_string(x.size()));
    const std::size_t n = x.size();
    std::vector<double> ext;
    ext.reserve(n + 2 * pad);
    for (std::size_t i = pad; i >= 1; --i)
        ext.push_back(2 * x[0] - x[i]);
    ext.insert(ext.end(), x.begin(), x.end());
    for (std::size_t i = 1; i <= pad; ++i)
        ext.push_back(2 * x[n - 1] - x[n - 1 - i]);
    return ext;
}

std::vector<double> sosFiltFilt(const SosCascade &sos, std::span<const double> input)
{
    validateSos(sos);
    const std::size_t pad = sosfiltfiltPadLength(sos);
    requireLongerThanPad(input.size(), pad);
    const std::vector<double> ext = oddExtension(input, pad);
    const SosState unitState = sosStepState(sos);

    auto scaled = [&](double first) {
        SosState state = unitState;
        for (auto &z : state)
            z = {z[0] * first, z[1] * first};
        return state;
    };
    SosState state = scaled(ext.front());
    std::vector<double> forward = sosFilter(sos, ext, state);
    std::reverse(forward.begin(), forward.end());
    state = scaled(forward.front());
    std::vector<double> backward = sosFilter(sos, forward, state);
    std::reverse(backward.begin(), backward.end());
    return std::vector<double>(backward.begin() + long(pad), backward.end() - long(pad));
}

} // namespace sare::emg
