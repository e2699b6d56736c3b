#include "core/emg/EmgPipelineSettings.h"

#include "core/emg/ButterworthDesign.h"

#include <cmath>
#include <stdexcept>

namespace sare::emg {

namespace {

ButterworthSpec bandPassSpec(const EmgPipelineSettings &s, double fs)
{
    return ButterworthSpec{s.bandPassOrder, FilterBand::BandPass, s.bandPassLowHz, s.bandPassHighHz, fs};
}

ButterworthSpec envelopeSpec(const EmgPipelineSettings &s, double fs)
{
    return ButterworthSpec{s.envelopeOrder, FilterBand::LowPass, s.envelopeLowPassHz, 0.0, fs};
}

void rethrowNamed(const char *setting, const std::invalid_argument &e)
{
    throw std::invalid_argument(std::string(setting) + ": " + e.what());
}

} // namespace

void EmgPipelineSettings::validate(double sampleRateHz) const
{
    try {
        ButterworthDesign::validate(bandPassSpec(*this, sampleRateHz));
    } catch (const std::invalid_argument &e) {
        rethrowNamed("band-pass filter", e);
    }
    try {
        ButterworthDesign::validate(envelopeSpec(*this, sampleRateHz));
    } catch (const std::invalid_argument &e) {
        rethrowNamed("envelope low-pass filter", e);
    }
    if (notchEnabled) {
        try {
            NotchDesign::validate(NotchSpec{notchHz, notchQ, sampleRateHz});
        } catch (const std::invalid_argument &e) {
            rethrowNamed("notch filter", e);
        }
    }
    if (!std::isfinite(movingRmsWindowMs) || movingRmsWindowMs < 0.0)
        throw std::invalid_argument("moving RMS window " + std::to_string(movingRmsWindowMs) +
                                    " ms must be 0 (off) or positive");
}

SosCascade EmgPipelineSettings::bandPassCascade(double sampleRateHz) const
{
    validate(sampleRateHz);
    SosCascade sos = ButterworthDesign::design(bandPassSpec(*this, sampleRateHz));
    if (notchEnabled)
        sos.push_back(NotchDesign::design(NotchSpec{notchHz, notchQ, sampleRateHz}));
    return sos;
}

SosCascade EmgPipelineSettings::envelopeCascade(double sampleRateHz) const
{
    validate(sampleRateHz);
    return ButterworthDesign::design(envelopeSpec(*this, sampleRateHz));
}

std::size_t EmgPipelineSettings::movingRmsWindowSamples(double sampleRateHz) const
{
    if (movingRmsWindowMs <= 0.0)
        return 0;
    const auto samples = std::size_t(std::llround(movingRmsWindowMs * sampleRateHz / 1000.0));
    return samples < 1 ? 1 : samples | 1; // odd, so the window is centred on its sample
}

QString EmgPipelineSettings::describe() const
{
    QString text = QStringLiteral("Band-pass Butterworth %1-%2 Hz, order %3, zero-phase (forward-backward, "
                                  "odd padding as scipy.signal.sosfiltfilt)")
                       .arg(bandPassLowHz)
                       .arg(bandPassHighHz)
                       .arg(bandPassOrder);
    if (notchEnabled)
        text += QStringLiteral("; notch %1 Hz, Q %2, zero-phase").arg(notchHz).arg(notchQ);
    text += QStringLiteral("; full-wave rectification; low-pass Butterworth %1 Hz, order %2, zero-phase "
                           "(linear envelope); ")
                .arg(envelopeLowPassHz)
                .arg(envelopeOrder);
    if (movingRmsWindowMs > 0.0)
        text += QStringLiteral("moving RMS of the band-passed signal over a centred %1 ms window; ")
                    .arg(movingRmsWindowMs);
    text += QStringLiteral(
        "iEMG = trapezoidal integral of the rectified signal; peak = maximum of the envelope.");
    return text;
}

QJsonObject EmgPipelineSettings::toJson() const
{
    return QJsonObject{
        {QStringLiteral("bandpass_low_hz"), bandPassLowHz},
        {QStringLiteral("bandpass_high_hz"), bandPassHighHz},
        {QStringLiteral("bandpass_order"), bandPassOrder},
        {QStringLiteral("envelope_lowpass_hz"), envelopeLowPassHz},
        {QStringLiteral("envelope_order"), envelopeOrder},
        {QStringLiteral("notch_enabled"), notchEnabled},
        {QStringLiteral("notch_hz"), notchHz},
        {QStringLiteral("notch_q"), notchQ},
        {QStringLiteral("moving_rms_window_ms"), movingRmsWindowMs},
        {QStringLiteral("rectification"), QStringLiteral("full-wave")},
        {QStringLiteral("zero_phase"), QStringLiteral("sosfiltfilt, odd padding")},
    };
}

} // namespace sare::emg
