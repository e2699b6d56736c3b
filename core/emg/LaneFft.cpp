#include "core/emg/LaneFft.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <new>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

// The 4-lane vectors never cross a function boundary that is not inlined
// into the AVX runner (everything here is always_inline), so the compilers'
// note that passing them without AVX would change the ABI does not apply.
#if defined(__clang__)
#pragma clang diagnostic ignored "-Wpsabi"
#elif defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace sare::emg {

namespace {

// The vector types: 2 lanes (SSE2, the x86-64 baseline) and 4 (AVX, chosen
// at run time where the processor has it). Each lane's operations are the
// same in the same order either way and neither contracts to FMA, so the
// spectra are bit for bit the same on either path.
typedef double Lanes2 __attribute__((vector_size(16)));
typedef double Lanes4 __attribute__((vector_size(32)));

// 4s first (fewest stages), then 2, 3, 5; empty when another prime divides n.
std::vector<std::size_t> factorsOf(std::size_t n)
{
    std::vector<std::size_t> f;
    while (n % 4 == 0) {
        f.push_back(4);
        n /= 4;
    }
    while (n % 2 == 0) {
        f.push_back(2);
        n /= 2;
    }
    while (n % 3 == 0) {
        f.push_back(3);
        n /= 3;
    }
    while (n % 5 == 0) {
        f.push_back(5);
        n /= 5;
    }
    if (n != 1)
        f.clear();
    return f;
}

// One stage of the Stockham FFT (decimation in frequency) of radix P on a
// sub-length n = P m at stride s, from x into y: for each p < m and q < s,
// a_j = x[q + s (p + m j)], b = DFT_P(a), y[q + s (P p + k)] = b_k w^(p k)
// with w = exp(-2 pi i / n). The next stage works on n / P at stride s P.
template <class V, std::size_t P>
inline __attribute__((always_inline)) void stage(std::size_t m, std::size_t s, const double *twRe,
                                                 const double *twIm, const V *xr, const V *xi, V *yr, V *yi)
{
    for (std::size_t p = 0; p < m; ++p) {
        V wr[P], wi[P];
        for (std::size_t k = 1; k < P; ++k) {
            wr[k] = V{} + twRe[p * (P - 1) + k - 1];
            wi[k] = V{} + twIm[p * (P - 1) + k - 1];
        }
        for (std::size_t q = 0; q < s; ++q) {
            V ar[P], ai[P], br[P], bi[P];
            for (std::size_t j = 0; j < P; ++j) {
                ar[j] = xr[q + s * (p + m * j)];
                ai[j] = xi[q + s * (p + m * j)];
            }
            if constexpr (P == 2) {
                br[0] = ar[0] + ar[1];
                bi[0] = ai[0] + ai[1];
                br[1] = ar[0] - ar[1];
                bi[1] = ai[0] - ai[1];
            } else if constexpr (P == 3) {
                const V h = (V{} + 0.86602540378443864676);
                const V t1r = ar[1] + ar[2], t1i = ai[1] + ai[2];
                const V t2r = ar[1] - ar[2], t2i = ai[1] - ai[2];
                br[0] = ar[0] + t1r;
                bi[0] = ai[0] + t1i;
                const V cr = ar[0] - (V{} + 0.5) * t1r, ci = ai[0] - (V{} + 0.5) * t1i;
                const V dr = h * t2r, di = h * t2i;
                br[1] = cr + di;
                bi[1] = ci - dr;
                br[2] = cr - di;
                bi[2] = ci + dr;
            } else if constexpr (P == 4) {
                const V t0r = ar[0] + ar[2], t0i = ai[0] + ai[2];
                const V t1r = ar[0] - ar[2], t1i = ai[0] - ai[2];
                const V t2r = ar[1] + ar[3], t2i = ai[1] + ai[3];
                const V t3r = ar[1] - ar[3], t3i = ai[1] - ai[3];
                br[0] = t0r + t2r;
                bi[0] = t0i + t2i;
                br[2] = t0r - t2r;
                bi[2] = t0i - t2i;
                br[1] = t1r + t3i;
                bi[1] = t1i - t3r; // t1 - i t3
                br[3] = t1r - t3i;
                bi[3] = t1i + t3r; // t1 + i t3
            } else {
                static_assert(P == 5);
                const V c1 = (V{} + 0.30901699437494742410), c2 = (V{} + -0.80901699437494742410);
                const V s1 = (V{} + 0.95105651629515357212), s2 = (V{} + 0.58778525229247312917);
                const V t1r = ar[1] + ar[4], t1i = ai[1] + ai[4];
                const V t2r = ar[2] + ar[3], t2i = ai[2] + ai[3];
                const V t3r = ar[1] - ar[4], t3i = ai[1] - ai[4];
                const V t4r = ar[2] - ar[3], t4i = ai[2] - ai[3];
                br[0] = ar[0] + t1r + t2r;
                bi[0] = ai[0] + t1i + t2i;
                const V u1r = ar[0] + c1 * t1r + c2 * t2r, u1i = ai[0] + c1 * t1i + c2 * t2i;
                const V u2r = ar[0] + c2 * t1r + c1 * t2r, u2i = ai[0] + c2 * t1i + c1 * t2i;
                const V d1r = s1 * t3r + s2 * t4r, d1i = s1 * t3i + s2 * t4i;
                const V d2r = s2 * t3r - s1 * t4r, d2i = s2 * t3i - s1 * t4i;
                br[1] = u1r + d1i;
                bi[1] = u1i - d1r;
                br[4] = u1r - d1i;
                bi[4] = u1i + d1r;
                br[2] = u2r + d2i;
                bi[2] = u2i - d2r;
                br[3] = u2r - d2i;
                bi[3] = u2i + d2r;
            }
            yr[q + s * (P * p)] = br[0];
            yi[q + s * (P * p)] = bi[0];
            for (std::size_t k = 1; k < P; ++k) {
                yr[q + s * (P * p + k)] = br[k] * wr[k] - bi[k] * wi[k];
                yi[q + s * (P * p + k)] = br[k] * wi[k] + bi[k] * wr[k];
            }
        }
    }
}

template <class V>
inline __attribute__((always_inline)) void run(const LaneFft::Plan &plan, double *re, double *im,
                                               double *scratchRe, double *scratchIm)
{
    V *xr = reinterpret_cast<V *>(re), *xi = reinterpret_cast<V *>(im);
    V *yr = reinterpret_cast<V *>(scratchRe), *yi = reinterpret_cast<V *>(scratchIm);
    for (std::size_t k = 0; k < plan.stageCount; ++k) {
        const LaneFft::Stage &st = plan.stages[k];
        const double *tr = plan.twiddleRe + st.twiddles, *ti = plan.twiddleIm + st.twiddles;
        switch (st.radix) {
        case 2: stage<V, 2>(st.m, st.stride, tr, ti, xr, xi, yr, yi); break;
        case 3: stage<V, 3>(st.m, st.stride, tr, ti, xr, xi, yr, yi); break;
        case 4: stage<V, 4>(st.m, st.stride, tr, ti, xr, xi, yr, yi); break;
        default: stage<V, 5>(st.m, st.stride, tr, ti, xr, xi, yr, yi); break;
        }
        std::swap(xr, yr);
        std::swap(xi, yi);
    }
    if (xr != reinterpret_cast<V *>(re)) // an odd number of stages ends in the scratch
        for (std::size_t i = 0; i < plan.length; ++i) {
            reinterpret_cast<V *>(re)[i] = xr[i];
            reinterpret_cast<V *>(im)[i] = xi[i];
        }
}

} // namespace

void LaneFft::runSse2(const Plan &plan, double *re, double *im, double *scratchRe, double *scratchIm)
{
    run<Lanes2>(plan, re, im, scratchRe, scratchIm);
}

#if defined(__x86_64__)
__attribute__((target("avx"))) void LaneFft::runAvx(const Plan &plan, double *re, double *im,
                                                    double *scratchRe, double *scratchIm)
{
    run<Lanes4>(plan, re, im, scratchRe, scratchIm);
}
#else
void LaneFft::runAvx(const Plan &plan, double *re, double *im, double *scratchRe, double *scratchIm)
{
    run<Lanes4>(plan, re, im, scratchRe, scratchIm); // generic vector code off x86-64
}
#endif

std::size_t LaneFft::bestWidth()
{
#if defined(__x86_64__)
    return __builtin_cpu_supports("avx") ? 4 : 2;
#else
    return 2;
#endif
}

bool LaneFft::supports(std::size_t length)
{
    return length >= 2 && !factorsOf(length).empty();
}

LaneFft::LaneFft(std::size_t length, std::size_t width)
    : m_length(length), m_width(width ? width : bestWidth())
{
    if (m_width != 2 && m_width != 4)
        throw std::invalid_argument("LaneFft: " + std::to_string(width) + " lanes; 2 or 4");
    if (!supports(length))
        throw std::invalid_argument("LaneFft: length " + std::to_string(length) +
                                    " has a prime factor other than 2, 3 and 5");
    std::size_t n = length, s = 1;
    for (std::size_t p : factorsOf(length)) {
        const std::size_t m = n / p;
        Stage st{p, m, s, m_twiddleRe.size()};
        for (std::size_t q = 0; q < m; ++q)
            for (std::size_t k = 1; k < p; ++k) {
                const double a = -2.0 * std::numbers::pi * double(q * k) / double(n);
                m_twiddleRe.push_back(std::cos(a));
                m_twiddleIm.push_back(std::sin(a));
            }
        m_stages.push_back(st);
        n = m;
        s *= p;
    }
    const std::size_t values = length * m_width;
    m_buffer.reset(static_cast<double *>(std::aligned_alloc(64, 4 * values * sizeof(double))));
    if (!m_buffer)
        throw std::bad_alloc();
    std::fill(m_buffer.get(), m_buffer.get() + 4 * values, 0.0);
    m_re = m_buffer.get();
    m_im = m_re + values;
    m_scratchRe = m_im + values;
    m_scratchIm = m_scratchRe + values;
}

void LaneFft::forward()
{
    const Plan plan{m_stages.data(), m_stages.size(), m_twiddleRe.data(), m_twiddleIm.data(), m_length};
    if (m_width == 4)
        runAvx(plan, m_re, m_im, m_scratchRe, m_scratchIm);
    else
        runSse2(plan, m_re, m_im, m_scratchRe, m_scratchIm);
}

} // namespace sare::emg
