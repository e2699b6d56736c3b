#include "core/emg/EmgTestSignal.h"

#include <cmath>
#include <numbers>

namespace sare::emg {

EmgTestSignalSpec EmgTestSignal::liftingEmg(double sampleRateHz, std::uint64_t seed)
{
    EmgTestSignalSpec spec;
    spec.sampleRateHz = sampleRateHz;
    spec.seed = seed;
    spec.offset = 0.05;
    spec.noiseAmplitude = 0.8;
    spec.burstPeriodS = 4.0;
    spec.burstFloor = 0.05;
    spec.sines = {{0.05, 50.0, 0.3}, {0.2, 0.3, 1.1}};
    return spec;
}

std::vector<double> EmgTestSignal::generate(const EmgTestSignalSpec &spec, std::size_t sampleCount)
{
    std::vector<double> x(sampleCount);
    std::uint64_t state = spec.seed;
    const double pi = std::numbers::pi;
    for (std::size_t i = 0; i < sampleCount; ++i) {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        const double uniform = double(state >> 11) * 0x1.0p-53;
        const double t = double(i) / spec.sampleRateHz;
        double value = spec.offset;
        for (const Sine &s : spec.sines)
            value += s.amplitude * std::sin(2.0 * pi * s.frequencyHz * t + s.phaseRad);
        double envelope = 1.0;
        if (spec.burstPeriodS > 0.0) {
            const double b = std::sin(pi * t / spec.burstPeriodS);
            envelope = spec.burstFloor + (1.0 - spec.burstFloor) * (b * b);
        }
        value += spec.noiseAmplitude * envelope * (2.0 * uniform - 1.0);
        x[i] = value;
    }
    return x;
}

} // namespace sare::emg
