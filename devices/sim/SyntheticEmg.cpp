#include "devices/sim/SyntheticEmg.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sare::sim {

namespace {
constexpr double kButterworthQ = 0.70710678118654752; // 1/sqrt(2)
// The spectral scale is applied in steps of 1e-4 (0.01 Hz of a 100 Hz MDF): the filters are
// redesigned only when S crosses a step, and each step's unit gain is measured once.
constexpr double kScaleSteps = 10000.0;
constexpr std::size_t kGainTableSteps = 64; // unit gains measured from minimumRatio() to 1
} // namespace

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
    design(1.0);
    if (config.muscleFatigue) {
        m_fatigue.emplace(config.fatigue);
        // The unit gain of every scale the model can reach, measured here once: measuring
        // it on the way (2 s of impulse response per new step) stalled the real-time
        // simulation for milliseconds whenever the scale moved.
        const double lowest = m_fatigue->minimumRatio();
        for (std::size_t i = 0; i <= kGainTableSteps; ++i)
            m_gainTable.push_back(
                measuredUnitGain(lowest + (1.0 - lowest) * double(i) / double(kGainTableSteps)));
    }
    m_nextBeatS = 0.2 + 0.5 * m_beatRandom.uniform();
}

void SyntheticEmg::design(double scale)
{
    // High-pass once (2nd order), low-pass twice (4th order): a surface-EMG-like spectrum, its
    // corners at `scale` times the fresh band (the scaling model: frequencies in proportion to CV).
    const double fs = m_config.sampleRateHz;
    const Biquad fresh[3] = {highPass(m_config.bandLowHz * scale, fs),
                             lowPass(m_config.bandHighHz * scale, fs),
                             lowPass(m_config.bandHighHz * scale, fs)};
    // The filters keep their state: the scale moves one small step at a time.
    for (int i = 0; i < 3; ++i) {
        const double z1 = m_stages[i].z1, z2 = m_stages[i].z2;
        m_stages[i] = fresh[i];
        m_stages[i].z1 = z1;
        m_stages[i].z2 = z2;
    }
    m_unitGain = m_gainTable.empty() ? measuredUnitGain(scale) : tabulatedUnitGain(scale);
    m_appliedScale = scale;
    // Lindstrom & Magnusson's P_S(f) = S^-2 P(f / S) holds S^-1 times the fresh power.
    m_fatigueGain = m_config.fatigueScalesAmplitude ? 1.0 / std::sqrt(scale) : 1.0;
}

double SyntheticEmg::measuredUnitGain(double scale) const
{
    // White noise of unit variance comes out with variance sum(h^2): measure the
    // impulse response so the shaped noise has unit RMS.
    const double fs = m_config.sampleRateHz;
    Biquad probe[3] = {highPass(m_config.bandLowHz * scale, fs), lowPass(m_config.bandHighHz * scale, fs),
                       lowPass(m_config.bandHighHz * scale, fs)};
    double energy = 0.0;
    for (int n = 0; n < int(fs * 2); ++n) {
        double y = n == 0 ? 1.0 : 0.0;
        for (auto &stage : probe)
            y = stage.process(y);
        energy += y * y;
    }
    return 1.0 / std::sqrt(energy);
}

double SyntheticEmg::tabulatedUnitGain(double scale) const
{
    // Linear between the measured scales: the gain varies smoothly, about as S^-1/2.
    const double lowest = m_fatigue->minimumRatio();
    const double at = std::clamp((scale - lowest) / (1.0 - lowest), 0.0, 1.0) * double(kGainTableSteps);
    const std::size_t i = std::min(std::size_t(at), kGainTableSteps - 1);
    const double f = at - double(i);
    return m_gainTable[i] + f * (m_gainTable[i + 1] - m_gainTable[i]);
}

void SyntheticEmg::followFatigue(double activation)
{
    m_fatigue->advance(activation, 1.0 / m_config.sampleRateHz);
    const double scale =
        double(std::lround(m_fatigue->conductionVelocityRatio() * kScaleSteps)) / kScaleSteps;
    if (scale != m_appliedScale)
        design(scale);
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
        double v;
        if (m_fatigue) {
            followFatigue(activation);
            v = activation * m_config.fullActivationRmsV * m_fatigueGain * shapedNoise();
        } else {
            v = activation * m_config.fullActivationRmsV * shapedNoise();
        }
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
