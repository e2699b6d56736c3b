#include "core/emg/ZpkToSos.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace sare::emg {

namespace {

bool isReal(Complex v)
{
    return v.imag() == 0.0;
}

// One member of each conjugate pair (positive imaginary part, real parts
// averaged) sorted by real part then |imag|, followed by the real values sorted;
// values within 100 eps of the real axis count as real (SciPy's _cplxreal).
std::vector<Complex> conjugatePairsThenReals(std::vector<Complex> values)
{
    const double tol = 100.0 * std::numeric_limits<double>::epsilon();
    std::stable_sort(values.begin(), values.end(), [](Complex a, Complex b) {
        if (a.real() != b.real())
            return a.real() < b.real();
        return std::fabs(a.imag()) < std::fabs(b.imag());
    });
    std::vector<Complex> reals, positive, negative;
    for (const Complex &v : values) {
        if (std::fabs(v.imag()) <= tol * std::abs(v))
            reals.emplace_back(v.real(), 0.0);
        else if (v.imag() > 0)
            positive.push_back(v);
        else
            negative.push_back(v);
    }
    if (positive.size() != negative.size())
        throw std::invalid_argument("zpk2sos: a complex value has no matching conjugate");
    // Runs of (nearly) equal real parts are ordered by |imag|.
    auto byImag = [](Complex a, Complex b) { return std::fabs(a.imag()) < std::fabs(b.imag()); };
    std::size_t start = 0;
    while (start < positive.size()) {
        std::size_t stop = start + 1;
        while (stop < positive.size() &&
               positive[stop].real() - positive[stop - 1].real() <= tol * std::abs(positive[stop - 1]))
            ++stop;
        std::stable_sort(positive.begin() + long(start), positive.begin() + long(stop), byImag);
        std::stable_sort(negative.begin() + long(start), negative.begin() + long(stop), byImag);
        start = stop;
    }
    std::vector<Complex> out;
    for (std::size_t i = 0; i < positive.size(); ++i) {
        if (std::abs(positive[i] - std::conj(negative[i])) > tol * std::abs(negative[i]))
            throw std::invalid_argument("zpk2sos: a complex value has no matching conjugate");
        out.push_back((positive[i] + std::conj(negative[i])) / 2.0);
    }
    out.insert(out.end(), reals.begin(), reals.end());
    return out;
}

enum class Kind { Real, Complex, Any };

// Index of the value nearest to `target` among those of the given kind
// (first of equal distances, as NumPy's argsort on short arrays).
std::size_t nearestIndex(const std::vector<Complex> &values, Complex target, Kind kind)
{
    std::vector<std::size_t> order(values.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return std::abs(values[a] - target) < std::abs(values[b] - target);
    });
    for (std::size_t i : order) {
        if (kind == Kind::Any || (kind == Kind::Real) == isReal(values[i]))
            return i;
    }
    throw std::logic_error("zpk2sos: no zero of the required kind left to pair");
}

// Pole closest to the unit circle (first of equals).
std::size_t worstPoleIndex(const std::vector<Complex> &poles, const std::vector<std::size_t> &candidates)
{
    std::size_t best = candidates.front();
    for (std::size_t i : candidates) {
        if (std::fabs(1.0 - std::abs(poles[i])) < std::fabs(1.0 - std::abs(poles[best])))
            best = i;
    }
    return best;
}

Complex take(std::vector<Complex> &values, std::size_t index)
{
    const Complex v = values[index];
    values.erase(values.begin() + long(index));
    return v;
}

// Monic polynomial coefficients of up to two roots, highest power first,
// computed as numpy.poly does (convolution of [1, -r] factors).
std::vector<double> monicFromRoots(const std::vector<Complex> &roots)
{
    std::vector<Complex> c{Complex(1.0, 0.0)};
    for (const Complex &r : roots) {
        std::vector<Complex> next(c.size() + 1, Complex(0.0, 0.0));
        for (std::size_t i = 0; i < c.size(); ++i) {
            next[i] += c[i];
            next[i + 1] += c[i] * -r;
        }
        c = next;
    }
    std::vector<double> out;
    for (const Complex &v : c)
        out.push_back(v.real());
    return out;
}

Biquad sectionFrom(const std::vector<Complex> &zeros, const std::vector<Complex> &poles)
{
    // Shorter polynomials are right-aligned in the 3-coefficient rows, as in SciPy.
    double row[6] = {0, 0, 0, 0, 0, 0};
    const std::vector<double> b = monicFromRoots(zeros);
    const std::vector<double> a = monicFromRoots(poles);
    for (std::size_t i = 0; i < b.size(); ++i)
        row[3 - b.size() + i] = b[i];
    for (std::size_t i = 0; i < a.size(); ++i)
        row[6 - a.size() + i] = a[i];
    return Biquad{row[0], row[1], row[2], row[3], row[4], row[5]};
}

std::vector<std::size_t> allIndices(const std::vector<Complex> &v)
{
    std::vector<std::size_t> out(v.size());
    std::iota(out.begin(), out.end(), std::size_t(0));
    return out;
}

std::vector<std::size_t> realIndices(const std::vector<Complex> &v)
{
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (isReal(v[i]))
            out.push_back(i);
    }
    return out;
}

} // namespace

SosCascade zpkToSos(const Zpk &digital)
{
    std::vector<Complex> z = digital.zeros;
    std::vector<Complex> p = digital.poles;
    if (z.empty() && p.empty())
        return {Biquad{digital.gain, 0.0, 0.0, 1.0, 0.0, 0.0}};

    // Equal numbers of poles and zeros (extra ones at the origin), even in total.
    if (z.size() < p.size())
        z.insert(z.end(), p.size() - z.size(), Complex(0.0, 0.0));
    if (p.size() < z.size())
        p.insert(p.end(), z.size() - p.size(), Complex(0.0, 0.0));
    const std::size_t sectionCount = (p.size() + 1) / 2;
    if (p.size() % 2 == 1) {
        p.emplace_back(0.0, 0.0);
        z.emplace_back(0.0, 0.0);
    }
    z = conjugatePairsThenReals(z);
    p = conjugatePairsThenReals(p);

    SosCascade sos(sectionCount);
    for (std::size_t si = sectionCount; si-- > 0;) {
        const Complex p1 = take(p, worstPoleIndex(p, allIndices(p)));
        const std::size_t realPolesLeft = realIndices(p).size();
        if (isReal(p1) && realPolesLeft == 0) {
            // The last real pole: pair with the nearest real zero (and the origin).
            const Complex z1 = take(z, nearestIndex(z, p1, Kind::Real));
            sos[si] = sectionFrom({z1, 0.0}, {p1, 0.0});
        } else if (p.size() + 1 == z.size() && !isReal(p1) && realPolesLeft == 1 &&
                   realIndices(z).size() == 1) {
            // One real pole and one real zero remain: this complex pole must take a complex zero.
            const Complex z1 = take(z, nearestIndex(z, p1, Kind::Complex));
            sos[si] = sectionFrom({z1, std::conj(z1)}, {p1, std::conj(p1)});
        } else {
            Complex p2 = std::conj(p1);
            if (isReal(p1))
                p2 = take(p, worstPoleIndex(p, realIndices(p)));
            if (z.empty()) {
                sos[si] = sectionFrom({}, {p1, p2});
                continue;
            }
            const Complex z1 = take(z, nearestIndex(z, p1, Kind::Any));
            if (!isReal(z1)) {
                sos[si] = sectionFrom({z1, std::conj(z1)}, {p1, p2});
            } else if (!z.empty()) {
                const Complex z2 = take(z, nearestIndex(z, p1, Kind::Real));
                sos[si] = sectionFrom({z1, z2}, {p1, p2});
            } else {
                sos[si] = sectionFrom({z1}, {p1, p2});
            }
        }
    }
    sos[0].b0 *= digital.gain;
    sos[0].b1 *= digital.gain;
    sos[0].b2 *= digital.gain;
    return sos;
}

} // namespace sare::emg
