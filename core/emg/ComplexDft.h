#pragma once
// The forward DFT X_k = sum_n z_n exp(-2 pi i k n / N) of a fixed length N,
// O(N log N) for every N: Eigen's FFT (kissfft) directly when N's prime
// factors are small, else Bluestein's chirp-z algorithm on a power-of-two
// Eigen FFT, because kissfft's butterfly for a large prime p costs p
// operations per sample (N = 501 = 3 x 167 was about 28 times slower per
// sample than N = 500; docs/architecture.md, "Spectral fatigue indices").
// One object per thread: it keeps the plans and scratch.

#include <complex>
#include <cstddef>
#include <memory>
#include <vector>

namespace sare::emg {

class ComplexDft {
public:
    explicit ComplexDft(std::size_t length); // throws std::invalid_argument for 0
    ~ComplexDft();
    ComplexDft(ComplexDft &&) noexcept;
    ComplexDft &operator=(ComplexDft &&) noexcept;

    // in and out hold length() values and may not overlap.
    void forward(const std::complex<double> *in, std::complex<double> *out);

    std::size_t length() const { return m_length; }
    bool usesBluestein() const { return !m_chirp.empty(); }

    // Largest prime factor of n (1 for n <= 1).
    static std::size_t largestPrimeFactor(std::size_t n);
    // Factors up to this run through kissfft's own butterflies at about their FFT cost.
    static constexpr std::size_t kLargestDirectFactor = 13;

private:
    struct Fft;
    std::size_t m_length;
    std::unique_ptr<Fft> m_fft;
    std::vector<std::complex<double>> m_chirp;          // Bluestein: w_n = exp(-i pi n^2 / N)
    std::vector<std::complex<double>> m_kernelSpectrum; // Bluestein: FFT of the conjugate chirp, length M
    std::vector<std::complex<double>> m_a;
    std::vector<std::complex<double>> m_spectrum;
};

} // namespace sare::emg
