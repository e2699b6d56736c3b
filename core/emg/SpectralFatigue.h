#pragma once
// Spectral fatigue indices of a band-passed EMG signal (docs/architecture.md,
// "Spectral fatigue indices"; issue 24): Welch's PSD (WelchPsd, as
// scipy.signal.welch with a Hann window, half overlap, constant detrend, one-
// sided density), then over the bins with bandLowHz <= f <= bandHighHz:
//   MNF = sum f P / sum P;
//   MDF: C_k the cumulative power of those bins, k the first with
//        C_k >= C_total / 2, MDF = f_{k-1} + (C_total/2 - C_{k-1}) /
//        (C_k - C_{k-1}) (f_k - f_{k-1}), or f_0 when k = 0.
// The input is the band-passed signal of the EMG pipeline (before
// rectification): a whole channel or one lift's samples. When the indices
// cannot be computed the outcome says why (never a silent 0); the caller
// names the signal ("channel LES-left", "lift 3 of channel LES-left") in
// SpectralProblem::describe().

#include "core/emg/WelchPsd.h"

#include <QJsonObject>
#include <QString>

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace sare::emg {

struct SpectralFatigueSettings {
    double windowS = 0.25;        // Welch segment: nperseg = round(windowS x fs), half-way cases away from 0
    double overlapFraction = 0.5; // noverlap = floor(overlapFraction x nperseg): nperseg / 2 by default
    double bandLowHz = 50.0;      // bins counted: bandLowHz <= f <= bandHighHz (the band-pass band)
    double bandHighHz = 400.0;
    std::size_t minimumWindows = 2; // shorter signals get no indices (issue 24: "shorter than two windows")

    // Throws std::invalid_argument naming the setting that cannot work (at any rate).
    void validate() const;
    std::size_t segmentLength(double sampleRateHz) const;
    std::size_t overlapSamples(double sampleRateHz) const;

    QString describe() const; // one sentence for a report's methods section
    QJsonObject toJson() const;
};

struct SpectralIndices {
    double mdfHz = 0.0;
    double mnfHz = 0.0;
    std::size_t segments = 0; // Welch segments averaged
    std::size_t bandBins = 0; // PSD bins inside the band
    double bandPower = 0.0;   // sum of the band's bins x bin width: unit^2 (the signal's power in the band)
};

struct SpectralProblem {
    enum class Kind {
        Empty,            // no samples
        TooShort,         // fewer than minimumWindows windows
        NonFinite,        // NaN or infinite sample at sampleIndex
        SampleRateTooLow, // fs / 2 <= bandHighHz: the band's top is not resolved
        NoBinInBand,      // the band is narrower than the bin spacing and holds no bin
        NoBandPower,      // every bin in the band is 0
    };
    Kind kind = Kind::Empty;
    std::size_t sampleIndex = 0; // NonFinite: first such sample (index within the span)
    double value = 0.0;          // NonFinite: the sample
    double durationS = 0.0;      // TooShort: the signal's length
    double windowS = 0.0;        // TooShort: one window's length
    std::size_t minimumWindows = 0;
    double sampleRateHz = 0.0;
    double bandLowHz = 0.0;
    double bandHighHz = 0.0;

    // "SUBJECT: 0.18 s, shorter than two 0.25 s windows (2 x 2500 samples at 10000 Hz)"
    std::string describe(std::string_view subject) const;
};

struct SpectralOutcome {
    std::optional<SpectralIndices> indices;
    std::optional<SpectralProblem> problem; // set exactly when indices are not

    bool ok() const { return indices.has_value(); }
};

// MDF and MNF of one spectrum over the settings' band; NoBandPower,
// NoBinInBand or SampleRateTooLow when they cannot be computed.
SpectralOutcome spectralIndicesOf(const PowerSpectrum &psd, const SpectralFatigueSettings &settings,
                                  double sampleRateHz);

// One object per sample rate and thread (it keeps the FFT plan): the
// indices of many spans (a channel's lifts) at the cost of one plan.
class SpectralFatigue {
public:
    // Throws std::invalid_argument for invalid settings or a rate that is
    // not finite and positive. A rate too low for the band is not an error
    // here: analyse() reports it for each signal, with the channel's name.
    SpectralFatigue(const SpectralFatigueSettings &settings, double sampleRateHz);

    SpectralOutcome analyse(std::span<const double> bandpassed);
    SpectralOutcome analyse(const BandpassedSignal &bandpassed);
    // The same for samples the caller knows are finite (EmgLiftAnalysis: the
    // channel's iEMG, a sum over every |sample|, is), without checking them.
    SpectralOutcome analyseFinite(const BandpassedSignal &bandpassed);
    // The PSD analyse() uses; the caller checks finiteness and length first.
    PowerSpectrum spectrum(std::span<const double> bandpassed) { return m_psd.compute(bandpassed); }

    std::size_t minimumSamples() const { return m_settings.minimumWindows * m_psd.segmentLength(); }
    const SpectralFatigueSettings &settings() const { return m_settings; }
    double sampleRateHz() const { return m_sampleRateHz; }

private:
    SpectralOutcome analyse(const BandpassedSignal &bandpassed, bool knownFinite);
    SpectralProblem problem(SpectralProblem::Kind kind) const;

    SpectralFatigueSettings m_settings;
    double m_sampleRateHz;
    WelchPsd m_psd;
    std::size_t m_firstBin = 0; // the band's bins (all when none is in it)
    std::size_t m_lastBin = 0;
};

} // namespace sare::emg
