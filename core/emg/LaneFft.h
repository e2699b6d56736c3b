#pragma once
// Several forward DFTs X_k = sum_n z_n exp(-2 pi i k n / N) of one length at
// once, one per SIMD lane, for the Welch PSD (docs/architecture.md, "Spectral
// fatigue indices"): a mixed-radix Stockham FFT (radix 4, 2, 3 and 5; the
// output in natural order, no bit reversal) with its twiddle factors computed
// once, on 2 lanes (SSE2) or, where the processor has AVX, 4. The lanes'
// arithmetic is the same operations in the same order, so the width does not
// change a bit of the result. For N = 2500 (0.25 s at 10 kHz) two transforms
// on 2 lanes take about 0.44 of the time of Eigen's kissfft, whose
// butterflies work on one scalar complex value at a time. Lengths with
// another prime factor are not supported (ComplexDft handles them).
// One object per thread: it keeps its buffers.

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <vector>

namespace sare::emg {

class LaneFft {
public:
    // width: lanes (transforms per call), 2 or 4; 0 picks bestWidth().
    // Throws std::invalid_argument when !supports(length) or for another width.
    explicit LaneFft(std::size_t length, std::size_t width = 0);

    // Whether length >= 2 has no prime factor but 2, 3 and 5.
    static bool supports(std::size_t length);
    // 4 where the processor has AVX, else 2.
    static std::size_t bestWidth();

    std::size_t length() const { return m_length; }
    std::size_t width() const { return m_width; }
    // The transforms' input, then output: value n of lane L at [n width + L].
    double *re() { return m_re; }
    double *im() { return m_im; }
    void forward();

    struct Stage {
        std::size_t radix = 0;
        std::size_t m = 0;        // the remaining length over the radix
        std::size_t stride = 0;   // product of the radices before
        std::size_t twiddles = 0; // first of its m (radix - 1) twiddle factors
    };
    struct Plan {
        const Stage *stages;
        std::size_t stageCount;
        const double *twiddleRe;
        const double *twiddleIm;
        std::size_t length;
    };

private:
    static void runSse2(const Plan &plan, double *re, double *im, double *scratchRe, double *scratchIm);
    static void runAvx(const Plan &plan, double *re, double *im, double *scratchRe, double *scratchIm);

    struct Free {
        void operator()(double *p) const { std::free(p); }
    };
    std::size_t m_length;
    std::size_t m_width;
    std::vector<Stage> m_stages;
    std::vector<double> m_twiddleRe, m_twiddleIm;
    std::unique_ptr<double[], Free> m_buffer; // 64-byte aligned: re, im and the scratch of each stage
    double *m_re = nullptr;
    double *m_im = nullptr;
    double *m_scratchRe = nullptr;
    double *m_scratchIm = nullptr;
};

} // namespace sare::emg
