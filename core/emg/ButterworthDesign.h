#pragma once
// Digital Butterworth and notch filter design in second-order sections, with
// the coefficients of scipy.signal.butter(N, Wn, btype, fs=fs, output='sos')
// and scipy.signal.iirnotch(f0, Q, fs). Invalid requests throw
// std::invalid_argument with a message naming the offending value.

#include "core/emg/SecondOrderSections.h"

#include <QString>

namespace sare::emg {

enum class FilterBand { LowPass, HighPass, BandPass, BandStop };

QString filterBandName(FilterBand band);            // "lowpass", "highpass", "bandpass", "bandstop"
FilterBand filterBandFromName(const QString &name); // also accepts "low", "high", "band", "stop"

struct ButterworthSpec {
    int order = 4; // 1..10
    FilterBand band = FilterBand::BandPass;
    double lowHz = 50.0;   // the cut-off for low-/high-pass; lower edge otherwise
    double highHz = 400.0; // upper edge (band-pass/-stop only)
    double sampleRateHz = 10000.0;
};

class ButterworthDesign {
public:
    static constexpr int kMinOrder = 1;
    static constexpr int kMaxOrder = 10;

    // Throws std::invalid_argument for an order outside 1..10, a cut-off <= 0 or
    // >= Nyquist, low >= high, or a non-positive sample rate.
    static void validate(const ButterworthSpec &spec);
    static SosCascade design(const ButterworthSpec &spec);
};

// Second-order IIR notch at f0 with quality factor Q = f0 / (-3 dB bandwidth).
struct NotchSpec {
    double frequencyHz = 50.0;
    double qualityFactor = 30.0;
    double sampleRateHz = 10000.0;
};

class NotchDesign {
public:
    static void validate(const NotchSpec &spec);
    static Biquad design(const NotchSpec &spec);
};

} // namespace sare::emg
