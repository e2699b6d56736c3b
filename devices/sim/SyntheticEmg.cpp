#include "devices/sim/SyntheticEmg.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sare::sim {

namespace {
constexpr double kButterworthQ = 0.70710678118654752; // 1/sqrt(2)
}

SyntheticEmg::Biquad SyntheticEmg::lowPass(double cutoffHz, double fs)
{
    // Second-order Butterworth by the bilinear transform with pre-warping.
    const double w0 = 2.0 * std::numbers::pi * cutoffHz / fs;
    const double alpha = std::sin(w0) / (2.0 * kButterworthQ);
    const double c = std::cos(w0);
    const double a0 = 1.0 + alpha;
    Biquad q;
    q.b0 = (1.0 - c) / 2.0 / a0;
    q.b1 = (1.0 - c) / a0;
    q.b2 = q.b0;
    q.a1 = -2.0 * c / a0;
    q.a2 = (1.0 - alpha) / a0;
    return q;
}

SyntheticEmg::Biquad SyntheticEmg::highPass(double cutoffHz, double fs)
{
    const double w0 = 2.0 * std::numbers::pi * cutoffHz / fs;
    const double alpha = std::sin(w0) / (2.0 * kButterworthQ);
    const double c = std::cos(w0);
    const double a0 = 1.0 + alpha;
    Biquad q;
    q.b0 = (1.0 + c) / 2.0 / a0;
    q.b1 = -(1.0 + c) / a0;
    q.b2 = q.b0;
    q.a1 = -2.0 * c / a0;
    q.a2 = (1.0 - alpha) / a0;
    return q;
}

SyntheticEmg::SyntheticEmg(const SyntheticEmgConfig &config)
    : m_config(config), m_random(config.seed), m_floorRandom(config.seed ^ 0xF100Full),
      m_beatRandom(config.seed ^ 0xECC0ull)
{
    const double fs = config.sampleRateHz;
    if (!(fs > 0) || !(config.bandLowHz > 0) || !(config.bandHighHz > config.bandLowHz) ||
        !(config.bandHighHz < fs / 2))
        throw std::invalid_argument("SyntheticEmg: band must satisfy 0 < low < high < fs/2");
    // High-pass once (2nd order), low-pass twice (4th order): a surface-EMG-like spectrum.
    m_stages[0] = highPass(config.bandLowHz, fs);
    m_stages[1] = lowPass(config.bandHighHz, fs);
    m_stages[2] = lowPass(config.bandHighHz, fs);

    // White noise of unit variance comes out with variance sum(h^2): measure the
    // impulse response once so the shaped noise has unit RMS.
    Biquad probe[3] = {m_stages[0], m_stages[1], m_stages[2]};
    double energy = 0.0;
    for (int n = 0; n < int(fs * 2); ++n) {
        double y = n == 0 ? 1.0 : 0.0;
        for (auto &stage : probe)
            y = stage.process(y);
        energy += y * y;
    }
    m_unitGain = 1.0 / std::sqrt(energy);
    m_nextBeatS = 0.2 + 0.5 * m_beatRandom.uniform();
}

double SyntheticEmg::shapedNoise()
{
    double y = m_random.gaussian();
    for (auto &stage : m_stages)
        y = stage.process(y);
    return y * m_unitGain;
}

double SyntheticEmg::expectedRmsV(double activation) const
{
    return std::clamp(activation, 0.0, 1.0) * m_config.fullActivationRmsV;
}

double SyntheticEmg::qrsShape(double dtS) const
{
    // Q, R and S waves as three Gaussians around the R peak (QRS about 90 ms wide).
    const auto g = [](double t, double centre, double width) {
        const double u = (t - centre) / width;
        return std::exp(-0.5 * u * u);
    };
    return -0.15 * g(dtS, -0.025, 0.008) + g(dtS, 0.0, 0.010) - 0.25 * g(dtS, 0.028, 0.009);
}

double SyntheticEmg::ecgAt(double timeS)
{
    // Beats with a little rate variability; each contributes near its own R peak.
    while (timeS > m_nextBeatS + 0.1) {
        m_previousBeatS = m_nextBeatS;
        const double interval = (1.0 / m_config.heartRateHz) * (1.0 + 0.04 * m_beatRandom.gaussian());
        m_nextBeatS += std::max(0.3, interval);
    }
    double v = qrsShape(timeS - m_nextBeatS);
    if (m_previousBeatS >= 0)
        v += qrsShape(timeS - m_previousBeatS);
    return v;
}

void SyntheticEmg::generate(double activationFrom, double activationTo, std::span<double> out)
{
    const double a0 = std::clamp(activationFrom, 0.0, 1.0);
    const double a1 = std::clamp(activationTo, 0.0, 1.0);
    const std::size_t n = out.size();
    const double fs = m_config.sampleRateHz;
    for (std::size_t i = 0; i < n; ++i) {
        const double activation = n > 1 ? a0 + (a1 - a0) * double(i) / double(n - 1) : a1;
        const double timeS = double(m_sampleIndex) / fs;
        double v = activation * m_config.fullActivationRmsV * shapedNoise();
        v += m_config.noiseFloorRmsV * m_floorRandom.gaussian();
        if (m_config.mainsAmplitudeV != 0.0)
            v += m_config.mainsAmplitudeV *
                 std::sin(2.0 * std::numbers::pi * m_config.mainsFrequencyHz * timeS);
        if (m_config.ecgAmplitudeV != 0.0)
            v += m_config.ecgAmplitudeV * ecgAt(timeS);
        out[i] = v;
        ++m_sampleIndex;
    }
}

} // namespace sare::sim
