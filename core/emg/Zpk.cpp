#include "core/emg/Zpk.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sare::emg {

namespace {

// (a.re*b.re - a.im*b.im, a.re*b.im + a.im*b.re), as NumPy multiplies.
Complex multiply(Complex a, Complex b)
{
    return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

// Left-to-right product, as numpy.prod reduces; 1 for an empty list.
Complex product(const std::vector<Complex> &values)
{
    if (values.empty())
        return {1.0, 0.0};
    Complex result = values.front();
    for (std::size_t i = 1; i < values.size(); ++i)
        result = multiply(result, values[i]);
    return result;
}

std::vector<Complex> negated(const std::vector<Complex> &values)
{
    std::vector<Complex> out;
    out.reserve(values.size());
    for (const Complex &v : values)
        out.push_back(-v);
    return out;
}

std::size_t relativeDegree(const Zpk &zpk)
{
    if (zpk.poles.size() < zpk.zeros.size())
        throw std::invalid_argument("improper transfer function: more zeros than poles");
    return zpk.poles.size() - zpk.zeros.size();
}

// Both roots of s^2 - 2*c*s + w0^2 = 0 for each c: c + sqrt(c^2 - w0^2), then c - sqrt(...).
std::vector<Complex> shiftToCentre(const std::vector<Complex> &baseband, double centreRadS)
{
    std::vector<Complex> plus, minus;
    const double w0Squared = centreRadS * centreRadS;
    for (const Complex &c : baseband) {
        const Complex square = multiply(c, c);
        const Complex root = std::sqrt(Complex(square.real() - w0Squared, square.imag()));
        plus.push_back(c + root);
        minus.push_back(c - root);
    }
    plus.insert(plus.end(), minus.begin(), minus.end());
    return plus;
}

} // namespace

Complex divideLikeNumpy(Complex numerator, Complex denominator)
{
    const double ar = numerator.real(), ai = numerator.imag();
    const double br = denominator.real(), bi = denominator.imag();
    if (std::fabs(br) >= std::fabs(bi)) {
        if (br == 0.0 && bi == 0.0)
            return {ar / std::fabs(br), ai / std::fabs(br)};
        const double ratio = bi / br;
        const double scale = 1.0 / (br + bi * ratio);
        return {(ar + ai * ratio) * scale, (ai - ar * ratio) * scale};
    }
    const double ratio = br / bi;
    const double scale = 1.0 / (bi + br * ratio);
    return {(ar * ratio + ai) * scale, (ai * ratio - ar) * scale};
}

Zpk butterworthPrototype(int order)
{
    if (order < 1)
        throw std::invalid_argument("Butterworth order must be at least 1, got " + std::to_string(order));
    Zpk zpk;
    const Complex twoN(2.0 * order, 0.0);
    for (int m = -order + 1; m < order; m += 2) {
        const Complex angle = divideLikeNumpy(Complex(0.0 * m, std::numbers::pi * m), twoN);
        zpk.poles.push_back(-std::exp(angle));
    }
    return zpk;
}

Zpk lowpassToLowpass(const Zpk &prototype, double cutoffRadS)
{
    const std::size_t degree = relativeDegree(prototype);
    Zpk out;
    for (const Complex &z : prototype.zeros)
        out.zeros.push_back(z * cutoffRadS);
    for (const Complex &p : prototype.poles)
        out.poles.push_back(p * cutoffRadS);
    out.gain = prototype.gain * std::pow(cutoffRadS, double(degree));
    return out;
}

Zpk lowpassToHighpass(const Zpk &prototype, double cutoffRadS)
{
    const std::size_t degree = relativeDegree(prototype);
    Zpk out;
    for (const Complex &z : prototype.zeros)
        out.zeros.push_back(divideLikeNumpy(cutoffRadS, z));
    for (const Complex &p : prototype.poles)
        out.poles.push_back(divideLikeNumpy(cutoffRadS, p));
    out.zeros.insert(out.zeros.end(), degree, Complex(0.0, 0.0)); // zeros at infinity move to s = 0
    out.gain = prototype.gain *
               divideLikeNumpy(product(negated(prototype.zeros)), product(negated(prototype.poles))).real();
    return out;
}

Zpk lowpassToBandpass(const Zpk &prototype, double centreRadS, double bandwidthRadS)
{
    const std::size_t degree = relativeDegree(prototype);
    std::vector<Complex> zeros, poles;
    for (const Complex &z : prototype.zeros)
        zeros.push_back(z * bandwidthRadS / 2.0);
    for (const Complex &p : prototype.poles)
        poles.push_back(p * bandwidthRadS / 2.0);
    Zpk out;
    out.zeros = shiftToCentre(zeros, centreRadS);
    out.poles = shiftToCentre(poles, centreRadS);
    out.zeros.insert(out.zeros.end(), degree, Complex(0.0, 0.0));
    out.gain = prototype.gain * std::pow(bandwidthRadS, double(degree));
    return out;
}

Zpk lowpassToBandstop(const Zpk &prototype, double centreRadS, double bandwidthRadS)
{
    const std::size_t degree = relativeDegree(prototype);
    const Complex halfBandwidth(bandwidthRadS / 2.0, 0.0);
    std::vector<Complex> zeros, poles;
    for (const Complex &z : prototype.zeros)
        zeros.push_back(divideLikeNumpy(halfBandwidth, z));
    for (const Complex &p : prototype.poles)
        poles.push_back(divideLikeNumpy(halfBandwidth, p));
    Zpk out;
    out.zeros = shiftToCentre(zeros, centreRadS);
    out.poles = shiftToCentre(poles, centreRadS);
    // Zeros at infinity move to the centre of the stop band, +j*w0 then -j*w0.
    out.zeros.insert(out.zeros.end(), degree, Complex(0.0, centreRadS));
    out.zeros.insert(out.zeros.end(), degree, Complex(0.0, -centreRadS));
    out.gain = prototype.gain *
               divideLikeNumpy(product(negated(prototype.zeros)), product(negated(prototype.poles))).real();
    return out;
}

Zpk bilinearTransform(const Zpk &analog, double sampleRateHz)
{
    const std::size_t degree = relativeDegree(analog);
    const double fs2 = 2.0 * sampleRateHz;
    Zpk out;
    std::vector<Complex> zeroFactors, poleFactors;
    for (const Complex &z : analog.zeros) {
        out.zeros.push_back(divideLikeNumpy(fs2 + z, fs2 - z));
        zeroFactors.push_back(fs2 - z);
    }
    for (const Complex &p : analog.poles) {
        out.poles.push_back(divideLikeNumpy(fs2 + p, fs2 - p));
        poleFactors.push_back(fs2 - p);
    }
    out.zeros.insert(out.zeros.end(), degree, Complex(-1.0, 0.0)); // zeros at infinity -> Nyquist
    out.gain = analog.gain * divideLikeNumpy(product(zeroFactors), product(poleFactors)).real();
    return out;
}

} // namespace sare::emg
