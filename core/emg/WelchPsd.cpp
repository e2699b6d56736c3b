#include "core/emg/WelchPsd.h"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sare::emg {

struct WelchPsd::Fft {
    Eigen::FFT<double> fft;
};

WelchPsd::WelchPsd(std::size_t segmentLength, std::size_t overlap, double sampleRateHz)
    : m_length(segmentLength), m_overlap(overlap), m_sampleRateHz(sampleRateHz),
      m_fft(std::make_unique<Fft>())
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
    m_fft->fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
    m_segment.resize(m_length);
    m_spectrum.resize(m_length);
    // kissfft's real-input path packs the samples as N/2 complex values,
    // which needs N divisible by 4 (and N/2 without a large prime factor to
    // be fast); other lengths go through ComplexDft, two segments at a time.
    if (m_length % 4 != 0 ||
        ComplexDft::largestPrimeFactor(m_length / 2) > ComplexDft::kLargestDirectFactor) {
        m_dft = std::make_unique<ComplexDft>(m_length);
        m_complexIn.resize(m_length);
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

PowerSpectrum WelchPsd::compute(const BandpassedSignal &x)
{
    const std::size_t segments = segmentsIn(x.size());
    if (segments == 0)
        throw std::invalid_argument("Welch PSD: " + std::to_string(x.size()) + " samples, shorter than one " +
                                    std::to_string(m_length) + "-sample segment");
    const std::size_t bins = m_length / 2 + 1;
    PowerSpectrum out;
    out.sampleRateHz = m_sampleRateHz;
    out.segmentLength = m_length;
    out.segments = segments;
    out.density.assign(bins, 0.0);
    const auto n = static_cast<Eigen::Index>(m_length);
    // Writes segment s, mean removed and windowed, to `to`; adds its mean square.
    const auto prepare = [&](std::size_t s, auto &&to) {
        x.copyTo(s * step(), m_segment);
        const double *seg = m_segment.data();
        double sum = 0.0;
        double squares = 0.0;
        for (std::size_t i = 0; i < m_length; ++i) {
            sum += seg[i];
            squares += seg[i] * seg[i];
        }
        out.meanSquare += squares / double(m_length * segments);
        const double mean = sum / double(m_length); // detrend='constant'
        for (std::size_t i = 0; i < m_length; ++i)
            to(i, (seg[i] - mean) * m_window[i]); // may write seg[i] itself
    };
    if (!m_dft) {
        for (std::size_t s = 0; s < segments; ++s) {
            prepare(s, [this](std::size_t i, double v) { m_segment[i] = v; });
            m_fft->fft.fwd(m_spectrum.data(), m_segment.data(), n);
            for (std::size_t k = 0; k < bins; ++k)
                out.density[k] += std::norm(m_spectrum[k]);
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
            for (std::size_t k = 0; k < bins; ++k)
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
