#pragma once
// Welch's power spectral density, computed as
//   scipy.signal.welch(x, fs, window='hann', nperseg=N, noverlap=V,
//                      detrend='constant', scaling='density',
//                      return_onesided=True, average='mean')
// (docs/architecture.md, "Spectral fatigue indices"): segments of N samples
// stepping by N - V (no padding: samples after the last whole segment are
// not used), each segment's mean removed, multiplied by the periodic Hann
// window w[n] = 0.5 - 0.5 cos(2 pi n / N) (SciPy's get_window('hann', N),
// sym=False), |rfft|^2 / (fs sum w^2), every bin but DC and (N even) Nyquist
// doubled, the mean over segments. Bin k is at k fs / N Hz, k = 0 .. N/2.
//
// The FFT: LaneFft (a mixed-radix SIMD FFT, a transform per lane, each
// carrying two real segments as z = a + i b) when N has no prime factor but
// 2, 3 and 5; else ComplexDft (Eigen's kissfft, with Bluestein's algorithm
// for a large prime factor). O(N log N) per segment for any N. One object
// keeps its FFT plan and scratch, so compute() is not const and one object
// serves one thread.

#include "core/emg/BandpassedSignal.h"
#include "core/emg/ComplexDft.h"
#include "core/emg/LaneFft.h"

#include <complex>
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace sare::emg {

struct PowerSpectrum {
    double sampleRateHz = 0.0;
    std::size_t segmentLength = 0; // N
    std::vector<double> density;   // N/2 + 1 one-sided bins, unit^2 / Hz
    std::size_t segments = 0;      // segments averaged
    double meanSquare = 0.0;       // mean over the segments of their samples' mean square (mean not removed)

    double binWidthHz() const { return sampleRateHz / double(segmentLength); }
    // As numpy.fft.rfftfreq(N, 1/fs), so a bin on a band edge is in or out as in SciPy.
    double frequencyHz(std::size_t bin) const
    {
        return double(bin) / (double(segmentLength) * (1.0 / sampleRateHz));
    }
};

class WelchPsd {
public:
    // Throws std::invalid_argument for segmentLength < 2, overlap >=
    // segmentLength, or a sample rate that is not finite and positive.
    WelchPsd(std::size_t segmentLength, std::size_t overlap, double sampleRateHz);
    ~WelchPsd();
    WelchPsd(WelchPsd &&) noexcept;
    WelchPsd &operator=(WelchPsd &&) noexcept;

    // Throws std::invalid_argument when x is shorter than one segment. The
    // samples must be finite (checked by the caller: SpectralFatigue names
    // the first one that is not).
    PowerSpectrum compute(std::span<const double> x);
    // The same of a band-passed signal held as rectified samples and signs,
    // and only bins firstBin .. lastBin (clamped to N/2; the others stay 0):
    // the spectral indices read the band's bins alone.
    PowerSpectrum compute(const BandpassedSignal &x, std::size_t firstBin = 0,
                          std::size_t lastBin = std::size_t(-1));

    std::size_t segmentLength() const { return m_length; }
    std::size_t step() const { return m_length - m_overlap; }
    std::size_t segmentsIn(std::size_t samples) const; // 0 when shorter than one segment
    double sampleRateHz() const { return m_sampleRateHz; }
    const std::vector<double> &window() const { return m_window; }

private:
    std::size_t m_length;
    std::size_t m_overlap;
    double m_sampleRateHz;
    std::vector<double> m_window;
    double m_scale;                    // 1 / (fs sum w^2)
    std::unique_ptr<LaneFft> m_lanes;  // N of 2s, 3s and 5s: two segments per lane per call
    std::unique_ptr<ComplexDft> m_dft; // otherwise: two segments per complex DFT
    std::vector<double> m_segment;
    std::vector<std::complex<double>> m_complexIn;
    std::vector<std::complex<double>> m_spectrum;
};

} // namespace sare::emg
