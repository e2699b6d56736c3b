#pragma once
// Zeros, poles and gain of a filter, and the analog-to-digital steps of
// Butterworth design in the order scipy.signal.iirfilter applies them:
// analog prototype -> lp2lp/lp2hp/lp2bp/lp2bs -> bilinear transform.
// Complex arithmetic follows NumPy's (Smith's division) so that pole
// positions agree with SciPy's to the last bits wherever possible.

#include <complex>
#include <vector>

namespace sare::emg {

using Complex = std::complex<double>;

struct Zpk {
    std::vector<Complex> zeros;
    std::vector<Complex> poles;
    double gain = 1.0;
};

// NumPy's complex division (Smith's algorithm), used wherever SciPy divides.
Complex divideLikeNumpy(Complex numerator, Complex denominator);

// Analog Butterworth prototype of the given order, cut-off 1 rad/s:
// poles -exp(j*pi*m/(2N)) for m = -N+1, -N+3, ..., N-1; no zeros; gain 1.
Zpk butterworthPrototype(int order);

// Analog frequency transformations of a unit-cut-off low-pass (rad/s).
Zpk lowpassToLowpass(const Zpk &prototype, double cutoffRadS);
Zpk lowpassToHighpass(const Zpk &prototype, double cutoffRadS);
Zpk lowpassToBandpass(const Zpk &prototype, double centreRadS, double bandwidthRadS);
Zpk lowpassToBandstop(const Zpk &prototype, double centreRadS, double bandwidthRadS);

// Bilinear (Tustin) transform s = 2*fs*(z-1)/(z+1); zeros at infinity go to z = -1.
Zpk bilinearTransform(const Zpk &analog, double sampleRateHz);

} // namespace sare::emg
