#include "core/emg/SpectralFatigue.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sare::emg {

namespace {

constexpr double kNegligibleBandPower = 1e-24; // of the samples' mean square

std::string number(double v)
{
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

std::string windowsWord(std::size_t n)
{
    static const char *const words[] = {"zero", "one", "two", "three", "four", "five"};
    return n < 6 ? words[n] : std::to_string(n);
}

} // namespace

void SpectralFatigueSettings::validate() const
{
    if (!std::isfinite(windowS) || windowS <= 0.0)
        throw std::invalid_argument("spectral window " + number(windowS) + " s must be a positive time");
    if (!std::isfinite(overlapFraction) || overlapFraction < 0.0 || overlapFraction >= 1.0)
        throw std::invalid_argument("spectral window overlap " + number(overlapFraction) +
                                    " must be at least 0 and less than 1 (a fraction of the window)");
    if (!std::isfinite(bandLowHz) || !std::isfinite(bandHighHz) || bandLowHz < 0.0 || bandHighHz <= bandLowHz)
        throw std::invalid_argument("spectral band " + number(bandLowHz) + " to " + number(bandHighHz) +
                                    " Hz must have 0 <= low < high");
    if (minimumWindows < 1)
        throw std::invalid_argument("spectral minimum length must be at least one window");
}

std::size_t SpectralFatigueSettings::segmentLength(double sampleRateHz) const
{
    return static_cast<std::size_t>(std::llround(windowS * sampleRateHz));
}

std::size_t SpectralFatigueSettings::overlapSamples(double sampleRateHz) const
{
    return static_cast<std::size_t>(std::floor(overlapFraction * double(segmentLength(sampleRateHz))));
}

QString SpectralFatigueSettings::describe() const
{
    return QStringLiteral(
               "MDF and MNF of the band-passed signal from Welch's power spectral density "
               "(as scipy.signal.welch: Hann window of %1 s, overlap %2 of it, each segment's mean "
               "removed, one-sided density) over the bins from %3 to %4 Hz; MDF interpolated "
               "linearly in the cumulative power; none for a signal shorter than %5 windows.")
        .arg(windowS)
        .arg(overlapFraction)
        .arg(bandLowHz)
        .arg(bandHighHz)
        .arg(minimumWindows);
}

QJsonObject SpectralFatigueSettings::toJson() const
{
    return QJsonObject{
        {QStringLiteral("window_s"), windowS},
        {QStringLiteral("overlap_fraction"), overlapFraction},
        {QStringLiteral("band_low_hz"), bandLowHz},
        {QStringLiteral("band_high_hz"), bandHighHz},
        {QStringLiteral("minimum_windows"), qint64(minimumWindows)},
        {QStringLiteral("window"), QStringLiteral("hann (periodic)")},
        {QStringLiteral("detrend"), QStringLiteral("constant")},
    };
}

std::string SpectralProblem::describe(std::string_view subject) const
{
    std::string s(subject);
    s += ": ";
    switch (kind) {
    case Kind::Empty: return s + "no samples";
    case Kind::TooShort:
        return s + number(durationS) + " s, shorter than " + windowsWord(minimumWindows) + " " +
               number(windowS) + " s window" + (minimumWindows == 1 ? "" : "s");
    case Kind::NonFinite:
        return s + "sample " + std::to_string(sampleIndex) + " is " +
               (std::isnan(value) ? "NaN" : (value > 0 ? "+infinity" : "-infinity")) +
               "; the spectrum needs finite samples";
    case Kind::SampleRateTooLow:
        return s + "sampled at " + number(sampleRateHz) + " Hz, too slowly for the " + number(bandLowHz) +
               "-" + number(bandHighHz) + " Hz band (its Nyquist frequency " + number(sampleRateHz / 2.0) +
               " Hz must be above " + number(bandHighHz) + " Hz)";
    case Kind::NoBinInBand:
        return s + "no spectrum bin between " + number(bandLowHz) + " and " + number(bandHighHz) +
               " Hz (bins every " + number(1.0 / windowS) + " Hz: a longer window resolves the band)";
    case Kind::NoBandPower:
        return s + "no power between " + number(bandLowHz) + " and " + number(bandHighHz) +
               " Hz (a constant or zero signal)";
    }
    return s + "unknown problem";
}

SpectralOutcome spectralIndicesOf(const PowerSpectrum &psd, const SpectralFatigueSettings &settings,
                                  double sampleRateHz)
{
    SpectralProblem problem;
    problem.sampleRateHz = sampleRateHz;
    problem.bandLowHz = settings.bandLowHz;
    problem.bandHighHz = settings.bandHighHz;
    // The bins in the band, by index: f_k = k fs / N compared exactly as
    // SciPy's (freqs >= low) & (freqs <= high) would.
    std::size_t first = psd.density.size();
    std::size_t last = 0;
    for (std::size_t k = 0; k < psd.density.size(); ++k) {
        const double f = psd.frequencyHz(k);
        if (f >= settings.bandLowHz && f <= settings.bandHighHz) {
            first = std::min(first, k);
            last = k;
        }
    }
    if (first == psd.density.size()) {
        problem.kind = psd.sampleRateHz / 2.0 <= settings.bandHighHz ? SpectralProblem::Kind::SampleRateTooLow
                                                                     : SpectralProblem::Kind::NoBinInBand;
        problem.windowS = double(psd.segmentLength) / psd.sampleRateHz;
        return {std::nullopt, problem};
    }
    double total = 0.0;
    double weighted = 0.0;
    for (std::size_t k = first; k <= last; ++k) {
        total += psd.density[k];
        weighted += psd.frequencyHz(k) * psd.density[k];
    }
    // The mean removal of a constant signal leaves rounding residue, ~1e-32 of
    // its square; an MDF of that would be noise, so power that small counts as none.
    if (!(total * psd.binWidthHz() > kNegligibleBandPower * psd.meanSquare)) {
        problem.kind = SpectralProblem::Kind::NoBandPower;
        return {std::nullopt, problem};
    }
    SpectralIndices r;
    r.mnfHz = weighted / total;
    r.segments = psd.segments;
    r.bandBins = last - first + 1;
    r.bandPower = total * psd.binWidthHz();
    const double half = total / 2.0;
    double before = 0.0; // C_{k-1}
    for (std::size_t k = first; k <= last; ++k) {
        const double cumulative = before + psd.density[k];
        if (cumulative >= half) {
            r.mdfHz = k == first ? psd.frequencyHz(k)
                                 : psd.frequencyHz(k - 1) + (half - before) / (cumulative - before) *
                                                                (psd.frequencyHz(k) - psd.frequencyHz(k - 1));
            break;
        }
        before = cumulative;
    }
    return {r, std::nullopt};
}

namespace {

// Checked before WelchPsd is made, so the message names the setting, not the segment.
const SpectralFatigueSettings &checked(const SpectralFatigueSettings &settings, double sampleRateHz)
{
    settings.validate();
    if (!std::isfinite(sampleRateHz) || sampleRateHz <= 0.0)
        throw std::invalid_argument("spectral analysis: sample rate " + number(sampleRateHz) +
                                    " Hz must be finite and positive");
    if (settings.segmentLength(sampleRateHz) < 2)
        throw std::invalid_argument("spectral window " + number(settings.windowS) + " s is " +
                                    std::to_string(settings.segmentLength(sampleRateHz)) + " sample(s) at " +
                                    number(sampleRateHz) + " Hz; a window needs at least 2 samples");
    return settings;
}

} // namespace

SpectralFatigue::SpectralFatigue(const SpectralFatigueSettings &settings, double sampleRateHz)
    : m_settings(checked(settings, sampleRateHz)), m_sampleRateHz(sampleRateHz),
      m_psd(settings.segmentLength(sampleRateHz), settings.overlapSamples(sampleRateHz), sampleRateHz)
{
    // The bins the indices read, found as spectralIndicesOf finds them (the
    // same frequency expression), so the PSD need not fold the others.
    PowerSpectrum probe;
    probe.sampleRateHz = sampleRateHz;
    probe.segmentLength = m_psd.segmentLength();
    m_lastBin = probe.segmentLength / 2;
    std::size_t first = m_lastBin + 1, last = 0;
    for (std::size_t k = 0; k <= probe.segmentLength / 2; ++k) {
        const double f = probe.frequencyHz(k);
        if (f >= settings.bandLowHz && f <= settings.bandHighHz) {
            first = std::min(first, k);
            last = k;
        }
    }
    if (first <= last) {
        m_firstBin = first;
        m_lastBin = last;
    }
}

SpectralProblem SpectralFatigue::problem(SpectralProblem::Kind kind) const
{
    SpectralProblem p;
    p.kind = kind;
    p.windowS = double(m_psd.segmentLength()) / m_sampleRateHz;
    p.minimumWindows = m_settings.minimumWindows;
    p.sampleRateHz = m_sampleRateHz;
    p.bandLowHz = m_settings.bandLowHz;
    p.bandHighHz = m_settings.bandHighHz;
    return p;
}

SpectralOutcome SpectralFatigue::analyse(std::span<const double> bandpassed)
{
    return analyse(BandpassedSignal(bandpassed));
}

SpectralOutcome SpectralFatigue::analyse(const BandpassedSignal &bandpassed)
{
    return analyse(bandpassed, false);
}

SpectralOutcome SpectralFatigue::analyseFinite(const BandpassedSignal &bandpassed)
{
    return analyse(bandpassed, true);
}

SpectralOutcome SpectralFatigue::analyse(const BandpassedSignal &bandpassed, bool knownFinite)
{
    if (m_sampleRateHz / 2.0 <= m_settings.bandHighHz)
        return {std::nullopt, problem(SpectralProblem::Kind::SampleRateTooLow)};
    if (bandpassed.empty())
        return {std::nullopt, problem(SpectralProblem::Kind::Empty)};
    if (bandpassed.size() < minimumSamples()) {
        SpectralProblem p = problem(SpectralProblem::Kind::TooShort);
        p.durationS = double(bandpassed.size()) / m_sampleRateHz;
        return {std::nullopt, p};
    }
    if (const std::size_t i = knownFinite ? bandpassed.size() : bandpassed.firstNonFinite();
        i < bandpassed.size()) {
        SpectralProblem p = problem(SpectralProblem::Kind::NonFinite);
        p.sampleIndex = i;
        p.value = bandpassed[i];
        return {std::nullopt, p};
    }
    SpectralOutcome out =
        spectralIndicesOf(m_psd.compute(bandpassed, m_firstBin, m_lastBin), m_settings, m_sampleRateHz);
    if (out.problem) {
        const SpectralProblem::Kind kind = out.problem->kind;
        out.problem = problem(kind);
    }
    return out;
}

} // namespace sare::emg
