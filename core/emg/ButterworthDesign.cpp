#include "core/emg/ButterworthDesign.h"

#include "core/emg/Zpk.h"
#include "core/emg/ZpkToSos.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sare::emg {

namespace {

[[noreturn]] void fail(const QString &message)
{
    throw std::invalid_argument(message.toStdString());
}

bool usesTwoEdges(FilterBand band)
{
    return band == FilterBand::BandPass || band == FilterBand::BandStop;
}

// Digital frequency (fraction of Nyquist) -> prewarped analog frequency for fs = 2,
// as scipy.signal.iirfilter: 2*fs*tan(pi*Wn/fs) with fs = 2.
double prewarp(double hz, double sampleRateHz)
{
    const double wn = 2.0 * hz / sampleRateHz;
    const double fs = 2.0;
    return 2.0 * fs * std::tan(std::numbers::pi * wn / fs);
}

} // namespace

QString filterBandName(FilterBand band)
{
    switch (band) {
    case FilterBand::LowPass: return QStringLiteral("lowpass");
    case FilterBand::HighPass: return QStringLiteral("highpass");
    case FilterBand::BandPass: return QStringLiteral("bandpass");
    case FilterBand::BandStop: return QStringLiteral("bandstop");
    }
    return {};
}

FilterBand filterBandFromName(const QString &name)
{
    const QString n = name.trimmed().toLower();
    if (n == QLatin1String("lowpass") || n == QLatin1String("low"))
        return FilterBand::LowPass;
    if (n == QLatin1String("highpass") || n == QLatin1String("high"))
        return FilterBand::HighPass;
    if (n == QLatin1String("bandpass") || n == QLatin1String("band"))
        return FilterBand::BandPass;
    if (n == QLatin1String("bandstop") || n == QLatin1String("stop"))
        return FilterBand::BandStop;
    fail(QStringLiteral("unknown filter band '%1' (lowpass, highpass, bandpass or bandstop)").arg(name));
}

void ButterworthDesign::validate(const ButterworthSpec &spec)
{
    if (spec.order < kMinOrder || spec.order > kMaxOrder)
        fail(QStringLiteral("Butterworth order %1 is outside %2..%3")
                 .arg(spec.order)
                 .arg(kMinOrder)
                 .arg(kMaxOrder));
    if (!(spec.sampleRateHz > 0.0) || !std::isfinite(spec.sampleRateHz))
        fail(QStringLiteral("sample rate %1 Hz must be a positive number").arg(spec.sampleRateHz));
    const double nyquist = spec.sampleRateHz / 2.0;
    auto checkEdge = [&](double hz, const char *what) {
        if (!std::isfinite(hz) || hz <= 0.0)
            fail(QStringLiteral("%1 cut-off %2 Hz must be greater than 0").arg(QLatin1String(what)).arg(hz));
        if (hz >= nyquist)
            fail(QStringLiteral("%1 cut-off %2 Hz must be below the Nyquist frequency %3 Hz (fs = %4 Hz)")
                     .arg(QLatin1String(what))
                     .arg(hz)
                     .arg(nyquist)
                     .arg(spec.sampleRateHz));
    };
    if (!usesTwoEdges(spec.band)) {
        checkEdge(spec.lowHz, spec.band == FilterBand::LowPass ? "low-pass" : "high-pass");
        return;
    }
    checkEdge(spec.lowHz, "lower");
    checkEdge(spec.highHz, "upper");
    if (!(spec.lowHz < spec.highHz))
        fail(QStringLiteral("lower cut-off %1 Hz must be below the upper cut-off %2 Hz")
                 .arg(spec.lowHz)
                 .arg(spec.highHz));
}

SosCascade ButterworthDesign::design(const ButterworthSpec &spec)
{
    validate(spec);
    const Zpk prototype = butterworthPrototype(spec.order);
    Zpk analog;
    switch (spec.band) {
    case FilterBand::LowPass:
        analog = lowpassToLowpass(prototype, prewarp(spec.lowHz, spec.sampleRateHz));
        break;
    case FilterBand::HighPass:
        analog = lowpassToHighpass(prototype, prewarp(spec.lowHz, spec.sampleRateHz));
        break;
    case FilterBand::BandPass:
    case FilterBand::BandStop: {
        const double low = prewarp(spec.lowHz, spec.sampleRateHz);
        const double high = prewarp(spec.highHz, spec.sampleRateHz);
        const double bandwidth = high - low;
        const double centre = std::sqrt(low * high);
        analog = spec.band == FilterBand::BandPass ? lowpassToBandpass(prototype, centre, bandwidth)
                                                   : lowpassToBandstop(prototype, centre, bandwidth);
        break;
    }
    }
    return zpkToSos(bilinearTransform(analog, 2.0));
}

void NotchDesign::validate(const NotchSpec &spec)
{
    if (!(spec.sampleRateHz > 0.0) || !std::isfinite(spec.sampleRateHz))
        fail(QStringLiteral("sample rate %1 Hz must be a positive number").arg(spec.sampleRateHz));
    const double nyquist = spec.sampleRateHz / 2.0;
    if (!std::isfinite(spec.frequencyHz) || spec.frequencyHz <= 0.0 || spec.frequencyHz >= nyquist)
        fail(QStringLiteral("notch frequency %1 Hz must lie between 0 and the Nyquist frequency %2 Hz")
                 .arg(spec.frequencyHz)
                 .arg(nyquist));
    if (!std::isfinite(spec.qualityFactor) || spec.qualityFactor <= 0.0)
        fail(QStringLiteral("notch quality factor %1 must be greater than 0").arg(spec.qualityFactor));
}

Biquad NotchDesign::design(const NotchSpec &spec)
{
    validate(spec);
    // scipy.signal.iirnotch (Orfanidis, eq. 11.3.4-11.3.7): -3 dB bandwidth w0/Q.
    double w0 = 2.0 * spec.frequencyHz / spec.sampleRateHz;
    double bandwidth = w0 / spec.qualityFactor;
    bandwidth = bandwidth * std::numbers::pi;
    w0 = w0 * std::numbers::pi;
    const double gb = 1.0 / std::sqrt(2.0);
    const double beta = (std::sqrt(1.0 - std::pow(gb, 2.0)) / gb) * std::tan(bandwidth / 2.0);
    const double gain = 1.0 / (1.0 + beta);
    const double cosW0 = std::cos(w0);
    return Biquad{gain * 1.0, gain * (-2.0 * cosW0), gain * 1.0, 1.0, -2.0 * gain * cosW0, 2.0 * gain - 1.0};
}

} // namespace sare::emg
