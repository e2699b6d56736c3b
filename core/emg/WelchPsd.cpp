#include "core/emg/WelchPsd.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sare::emg {

WelchPsd::WelchPsd(std::size_t segmentLength, std::size_t overlap, double sampleRateHz)
    : m_length(segmentLength), m_overlap(overlap), m_sampleRateHz(sampleRateHz)
{
    if (segmentLength < 2)
        throw std::invalid_argument("Welch PSD: a segment needs at least 2 samples, not " +
                                    std::to_string(segmentLength));
    if (overlap >= segmentLength)
        throw std::invalid_argument("Welch PSD: overlap " + std::to_string(overlap) +
                                    " must be less than the segment length " + std::to_string(segmentLength));
    if (!std::isfinite(sampleRateHz) || sampleRateHz <= 0.0)
        throw std::invalid_argument("Welch PSD: sample rate " + std::to_string(sampleRateHz) +
                                    " Hz must be finite and positive");
    m_window.resize(m_length);
    double sumSquares = 0.0;
    for (std::size_t n = 0; n < m_length; ++n) {
        m_window[n] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * double(n) / double(m_length));
        sumSquares += m_window[n] * m_window[n];
    }
    m_scale = 1.0 / (sampleRateHz * sumSquares);
    m_segment.resize(m_length);
    // Lengths of 2s, 3s and 5s (every window of 0.25 s at a rate in whole
    // hertz of those factors: 2500 at 10 kHz, 500 at 2 kHz, 250 at 1 kHz) go
    // through LaneFft, four segments at a time; others through ComplexDft
    // (Bluestein's algorithm for a large prime factor), two at a time.
    if (LaneFft::supports(m_length)) {
        m_lanes = std::make_unique<LaneFft>(m_length);
    } else {
        m_dft = std::make_unique<ComplexDft>(m_length);
        m_complexIn.resize(m_length);
        m_spectrum.resize(m_length);
    }
}

WelchPsd::~WelchPsd() = default;
WelchPsd::WelchPsd(WelchPsd &&) noexcept = default;
WelchPsd &WelchPsd::operator=(WelchPsd &&) noexcept = default;

std::size_t WelchPsd::segmentsIn(std::size_t samples) const
{
    return samples < m_length ? 0 : (samples - m_length) / step() + 1;
}

PowerSpectrum WelchPsd::compute(std::span<const double> x)
{
    return compute(BandpassedSignal(x));
}

PowerSpectrum WelchPsd::compute(const BandpassedSignal &x, std::size_t firstBin, std::size_t lastBin)
{
    const std::size_t segments = segmentsIn(x.size());
    if (segments == 0)
        throw std::invalid_argument("Welch PSD: " + std::to_string(x.size()) + " samples, shorter than one " +
                                    std::to_string(m_length) + "-sample segment");
    const std::size_t bins = m_length / 2 + 1;
    lastBin = std::min(lastBin, bins - 1);
    PowerSpectrum out;
    out.sampleRateHz = m_sampleRateHz;
    out.segmentLength = m_length;
    out.segments = segments;
    out.density.assign(bins, 0.0);
    // Writes segment s, mean removed and windowed, to `to`; adds its mean square.
    const auto prepare = [&](std::size_t s, auto &&to) {
        x.copyTo(s * step(), m_segment);
        const double *seg = m_segment.data();
        // Four partial sums each: one running sum would chain every addition
        // to the one before (its latency, not the adder, would set the pace).
        double sums[4] = {0.0, 0.0, 0.0, 0.0}, squareSums[4] = {0.0, 0.0, 0.0, 0.0};
        std::size_t i = 0;
        for (; i + 4 <= m_length; i += 4)
            for (std::size_t j = 0; j < 4; ++j) {
                sums[j] += seg[i + j];
                squareSums[j] += seg[i + j] * seg[i + j];
            }
        for (std::size_t j = 0; i < m_length; ++i, ++j) {
            sums[j] += seg[i];
            squareSums[j] += seg[i] * seg[i];
        }
        const double sum = (sums[0] + sums[1]) + (sums[2] + sums[3]);
        const double squares = (squareSums[0] + squareSums[1]) + (squareSums[2] + squareSums[3]);
        out.meanSquare += squares / double(m_length * segments);
        const double mean = sum / double(m_length); // detrend='constant'
        for (std::size_t n = 0; n < m_length; ++n)
            to(n, (seg[n] - mean) * m_window[n]); // may write seg[n] itself
    };
    if (m_lanes) {
        // 2 W segments per LaneFft call of W lanes: lane L carries z = a + i b
        // of segments 2L and 2L + 1 (zeros past the last), summed as below.
        const std::size_t width = m_lanes->width();
        double *re = m_lanes->re(), *im = m_lanes->im();
        for (std::size_t s = 0; s < segments; s += 2 * width) {
            for (std::size_t j = 0; j < 2 * width; ++j) {
                double *to = (j % 2 ? im : re) + j / 2;
                if (s + j >= segments) {
                    for (std::size_t i = 0; i < m_length; ++i)
                        to[i * width] = 0.0;
                } else {
                    prepare(s + j, [to, width](std::size_t i, double v) { to[i * width] = v; });
                }
            }
            m_lanes->forward();
            for (std::size_t k = firstBin; k <= lastBin; ++k) {
                const std::size_t mirror = k == 0 ? 0 : m_length - k;
                // One pair of segments after another, whatever the width, so
                // the sum is the same bit for bit on 2 and on 4 lanes.
                for (std::size_t lane = 0; lane < width; ++lane) {
                    const std::size_t a = k * width + lane, b = mirror * width + lane;
                    out.density[k] +=
                        0.5 * ((re[a] * re[a] + im[a] * im[a]) + (re[b] * re[b] + im[b] * im[b]));
                }
            }
        }
    } else {
        // Two segments a, b in one complex FFT of z = a + i b: with
        // Z = FFT(z), |A_k|^2 + |B_k|^2 = (|Z_k|^2 + |Z_{N-k}|^2) / 2, which is
        // all the sum over segments needs (a lone last segment has b = 0).
        for (std::size_t s = 0; s < segments; s += 2) {
            prepare(s, [this](std::size_t i, double v) { m_complexIn[i] = {v, 0.0}; });
            if (s + 1 < segments)
                prepare(s + 1, [this](std::size_t i, double v) { m_complexIn[i].imag(v); });
            m_dft->forward(m_complexIn.data(), m_spectrum.data());
            for (std::size_t k = firstBin; k <= lastBin; ++k)
                out.density[k] +=
                    0.5 * (std::norm(m_spectrum[k]) + std::norm(m_spectrum[(m_length - k) % m_length]));
        }
    }
    // One-sided: the negative frequencies' power folded onto the positive
    // ones; DC and, for even N, the Nyquist bin have no mirror.
    const std::size_t lastDoubled = m_length % 2 == 0 ? bins - 2 : bins - 1;
    const double perSegment = m_scale / double(segments);
    for (std::size_t k = 0; k < bins; ++k) {
        const double fold = (k >= 1 && k <= lastDoubled) ? 2.0 : 1.0;
        out.density[k] *= perSegment * fold;
    }
    return out;
}

} // namespace sare::emg
