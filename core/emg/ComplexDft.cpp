#include "core/emg/ComplexDft.h"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sare::emg {

struct ComplexDft::Fft {
    Eigen::FFT<double> fft;
};

std::size_t ComplexDft::largestPrimeFactor(std::size_t n)
{
    std::size_t largest = 1;
    for (std::size_t p = 2; p * p <= n; ++p) {
        while (n % p == 0) {
            largest = p;
            n /= p;
        }
    }
    return n > 1 ? n : largest;
}

ComplexDft::ComplexDft(std::size_t length) : m_length(length), m_fft(std::make_unique<Fft>())
{
    if (length == 0)
        throw std::invalid_argument("DFT of length 0");
    if (largestPrimeFactor(length) <= kLargestDirectFactor)
        return;
    std::size_t m = 1;
    while (m < 2 * length - 1)
        m *= 2;
    m_chirp.resize(length);
    const unsigned long long twoN = 2ULL * length;
    for (std::size_t n = 0; n < length; ++n) {
        // n^2 mod 2N in integers keeps the angle in [0, 2 pi): exact to a rounding.
        const unsigned long long k = (static_cast<unsigned long long>(n) * n) % twoN;
        const double angle = std::numbers::pi * double(k) / double(length);
        m_chirp[n] = {std::cos(angle), -std::sin(angle)};
    }
    std::vector<std::complex<double>> kernel(m, {0.0, 0.0});
    kernel[0] = std::conj(m_chirp[0]);
    for (std::size_t n = 1; n < length; ++n)
        kernel[n] = kernel[m - n] = std::conj(m_chirp[n]);
    m_kernelSpectrum.resize(m);
    m_fft->fft.fwd(m_kernelSpectrum.data(), kernel.data(), static_cast<Eigen::Index>(m));
    m_a.resize(m);
    m_spectrum.resize(m);
}

ComplexDft::~ComplexDft() = default;
ComplexDft::ComplexDft(ComplexDft &&) noexcept = default;
ComplexDft &ComplexDft::operator=(ComplexDft &&) noexcept = default;

void ComplexDft::forward(const std::complex<double> *in, std::complex<double> *out)
{
    if (m_length == 1) { // kissfft has no plan for one point
        out[0] = in[0];
        return;
    }
    if (m_chirp.empty()) {
        m_fft->fft.fwd(out, in, static_cast<Eigen::Index>(m_length));
        return;
    }
    // X_k = w_k sum_n (z_n w_n) conj(w_{k-n}): a circular convolution of length M.
    const std::size_t m = m_a.size();
    for (std::size_t n = 0; n < m_length; ++n)
        m_a[n] = in[n] * m_chirp[n];
    std::fill(m_a.begin() + std::ptrdiff_t(m_length), m_a.end(), std::complex<double>(0.0, 0.0));
    m_fft->fft.fwd(m_spectrum.data(), m_a.data(), static_cast<Eigen::Index>(m));
    for (std::size_t k = 0; k < m; ++k)
        m_spectrum[k] *= m_kernelSpectrum[k];
    m_fft->fft.inv(m_a.data(), m_spectrum.data(), static_cast<Eigen::Index>(m)); // scaled by 1/M
    for (std::size_t k = 0; k < m_length; ++k)
        out[k] = m_a[k] * m_chirp[k];
}

} // namespace sare::emg
