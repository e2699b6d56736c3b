#include "core/emg/EmgLiftAnalysis.h"

#include "core/emg/FastEmgPipeline.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <thread>

namespace sare::emg {

namespace {

std::string number(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

// Throws std::invalid_argument when the whole-channel results are not finite.
// Finite samples can still overflow: a band-pass gain above 1 or an iEMG sum
// of values near 1e308 gives inf, and inf - inf gives NaN.
// `raw` is empty when the samples were overwritten (analyseInPlace).
void requireFinite(const EmgChannelResult &r, std::span<const double> raw)
{
    if (std::isfinite(r.iemg) && std::isfinite(r.peak.value))
        return;
    std::string samples = "the samples";
    if (!raw.empty()) {
        double largest = 0.0;
        for (double v : raw)
            largest = std::max(largest, std::fabs(v));
        samples = "samples of magnitude up to " + number(largest);
    }
    throw std::invalid_argument("the results are not finite (iEMG " + number(r.iemg) + ", peak " +
                                number(r.peak.value) + "): " + samples +
                                " overflow double-precision arithmetic in the filters; rescale the signal");
}

// One pipeline per sample rate, so channels of a rate share SIMD lanes;
// indices of the channels of each rate.
template <class Channel>
std::map<double, std::vector<std::size_t>> byRate(const std::vector<Channel> &channels)
{
    std::map<double, std::vector<std::size_t>> rates;
    for (std::size_t i = 0; i < channels.size(); ++i)
        rates[channels[i].sampleRateHz].push_back(i);
    return rates;
}

// The pipeline for `rate`, with every channel of `indices` long enough for it;
// EmgChannelError names the first that is not.
template <class Channel>
FastEmgPipeline pipelineFor(const EmgPipelineSettings &settings, const EmgStages &stages, double rate,
                            const std::vector<Channel> &channels, const std::vector<std::size_t> &indices)
{
    std::optional<FastEmgPipeline> pipeline;
    try {
        pipeline.emplace(settings, rate);
        pipeline->setStages(stages);
    } catch (const std::invalid_argument &e) {
        throw EmgChannelError(indices.front(), e.what());
    }
    for (std::size_t i : indices) {
        if (channels[i].samples.size() < pipeline->minimumSamples())
            throw EmgChannelError(i, std::to_string(channels[i].samples.size()) +
                                         " samples; the filters need at least " +
                                         std::to_string(pipeline->minimumSamples()));
    }
    return std::move(*pipeline);
}

// The spectral stage reads the band-passed signal, so analyse() keeps it.
EmgStages stagesFor(EmgStages stages, bool spectral)
{
    stages.bandpassed = stages.bandpassed || spectral;
    return stages;
}

} // namespace

EmgLiftAnalysis::EmgLiftAnalysis(const EmgPipelineSettings &pipeline, const LiftSegmenter &segmenter,
                                 double confidenceLevel)
    : m_pipeline(pipeline), m_segmenter(segmenter), m_confidenceLevel(confidenceLevel)
{
    studentTCritical(confidenceLevel, 1.0); // validates the level
}

ChannelLiftAnalysis EmgLiftAnalysis::analyse(std::span<const double> raw, double sampleRateHz,
                                             double startOffsetS,
                                             const std::optional<std::vector<LiftWindow>> &lifts) const
{
    ChannelLiftAnalysis out;
    FastEmgPipeline pipeline(m_pipeline, sampleRateHz);
    pipeline.setStages(stagesFor(m_stages, m_spectral.has_value()));
    out.processed = pipeline.process(raw);
    requireFinite(out.processed, raw);
    measure(out, out.processed.rectified, out.processed.envelope, startOffsetS, lifts);
    if (m_spectral)
        measureSpectra(out, BandpassedSignal(out.processed.bandpassed));
    return out;
}

std::vector<ChannelLiftAnalysis>
EmgLiftAnalysis::analyse(const std::vector<EmgChannelInput> &channels,
                         const std::optional<std::vector<LiftWindow>> &lifts) const
{
    std::vector<ChannelLiftAnalysis> out(channels.size());
    for (const auto &[rate, indices] : byRate(channels)) {
        FastEmgPipeline pipeline =
            pipelineFor(m_pipeline, stagesFor(m_stages, m_spectral.has_value()), rate, channels, indices);
        std::vector<std::span<const double>> spans;
        for (std::size_t i : indices)
            spans.push_back(channels[i].samples);
        std::vector<EmgChannelResult> results;
        pipeline.process(spans, results);
        for (std::size_t k = 0; k < indices.size(); ++k)
            out[indices[k]].processed = std::move(results[k]);
    }
    for (std::size_t i = 0; i < channels.size(); ++i) {
        try {
            requireFinite(out[i].processed, channels[i].samples);
            measure(out[i], out[i].processed.rectified, out[i].processed.envelope, channels[i].startOffsetS,
                    lifts);
            if (m_spectral)
                measureSpectra(out[i], BandpassedSignal(out[i].processed.bandpassed));
        } catch (const std::invalid_argument &e) {
            throw EmgChannelError(i, e.what());
        }
    }
    return out;
}

std::vector<ChannelLiftAnalysis>
EmgLiftAnalysis::analyseInPlace(const std::vector<EmgChannelBuffer> &channels,
                                const std::optional<std::vector<LiftWindow>> &lifts,
                                std::size_t spectralThreads) const
{
    std::vector<ChannelLiftAnalysis> out(channels.size());
    std::vector<SignBits> signsOf(m_spectral ? channels.size() : 0);
    for (const auto &[rate, ofRate] : byRate(channels)) {
        const std::vector<std::size_t> &indices =
            ofRate; // a lambda may not capture a structured binding (clang 14)
        FastEmgPipeline pipeline = pipelineFor(m_pipeline, EmgStages::liftsOnly(), rate, channels, indices);
        pipeline.setKeepSigns(m_spectral.has_value());
        std::vector<std::span<double>> spans;
        for (std::size_t i : indices)
            spans.push_back(channels[i].samples);
        pipeline.processInPlace(spans, [&](std::size_t k, const EmgChannelResult &summary,
                                           std::span<const double> rectified,
                                           std::span<const double> envelope, SignBits *signs) {
            const std::size_t i = indices[k];
            out[i].processed = summary;
            if (signs)
                signsOf[i] = std::move(*signs);
            try {
                requireFinite(summary, {});
                measure(out[i], rectified, envelope, channels[i].startOffsetS, lifts);
            } catch (const std::invalid_argument &e) {
                throw EmgChannelError(i, e.what());
            }
        });
    }
    if (m_spectral)
        measureSpectraInPlace(out, channels, signsOf, spectralThreads);
    return out;
}

void EmgLiftAnalysis::measureSpectraInPlace(std::vector<ChannelLiftAnalysis> &out,
                                            const std::vector<EmgChannelBuffer> &channels,
                                            const std::vector<SignBits> &signs, std::size_t threads) const
{
    // After every channel's pipeline: the samples hold the rectified signals,
    // which the spectra only read, so channels can share the threads (their
    // spectra cost about what the rest of the analysis does).
    std::atomic<std::size_t> next = 0;
    std::vector<std::optional<std::string>> errors(channels.size());
    const auto work = [&] {
        for (std::size_t i = next++; i < channels.size(); i = next++) {
            try {
                measureSpectra(out[i], BandpassedSignal(channels[i].samples, signs[i]));
            } catch (const std::invalid_argument &e) { // e.g. a window under 2 samples at this rate
                errors[i] = e.what();
            }
        }
    };
    {
        std::vector<std::jthread> helpers;
        for (std::size_t t = 1; t < std::min(threads, channels.size()); ++t)
            helpers.emplace_back(work);
        work();
    }
    for (std::size_t i = 0; i < channels.size(); ++i)
        if (errors[i])
            throw EmgChannelError(i, *errors[i]);
}

void EmgLiftAnalysis::setSpectralFatigue(const std::optional<SpectralFatigueSettings> &settings)
{
    if (settings)
        settings->validate();
    m_spectral = settings;
}

void EmgLiftAnalysis::measure(ChannelLiftAnalysis &out, std::span<const double> rectified,
                              std::span<const double> envelope, double startOffsetS,
                              const std::optional<std::vector<LiftWindow>> &lifts) const
{
    const double sampleRateHz = out.processed.sampleRateHz;
    const std::vector<LiftWindow> windows =
        lifts ? *lifts : m_segmenter.fromEnvelope(envelope, sampleRateHz, startOffsetS);

    for (std::size_t k = 0; k < windows.size(); ++k) {
        const SampleRange samples = windows[k].samplesIn(sampleRateHz, startOffsetS, envelope.size());
        if (samples.empty())
            continue;
        out.lifts.push_back({k + 1, LiftWindow::fromSamples(samples, sampleRateHz, startOffsetS), samples,
                             measureLift(rectified, envelope, sampleRateHz, samples), std::nullopt,
                             std::nullopt});
    }
    if (out.lifts.empty())
        return;
    if (m_detail && m_traces)
        measureDetail(out, rectified, envelope, startOffsetS);

    std::vector<double> peaks, iemgs, durations;
    for (const MeasuredLift &lift : out.lifts) {
        peaks.push_back(lift.metrics.peak);
        iemgs.push_back(lift.metrics.iemg);
        durations.push_back(lift.metrics.durationS);
    }
    out.peakAcrossLifts = summarise(peaks, m_confidenceLevel);
    out.iemgAcrossLifts = summarise(iemgs, m_confidenceLevel);
    out.durationAcrossLifts = summarise(durations, m_confidenceLevel);

    out.cycleMean.assign(kCyclePoints, 0.0);
    if (out.lifts.size() >= 2)
        out.cycleSd.assign(kCyclePoints, 0.0);
    std::vector<double> column(out.lifts.size());
    for (std::size_t p = 0; p < kCyclePoints; ++p) {
        for (std::size_t k = 0; k < out.lifts.size(); ++k)
            column[k] = out.lifts[k].metrics.cycleEnvelope[p];
        const SampleSummary s = summarise(column, m_confidenceLevel);
        out.cycleMean[p] = s.mean;
        if (s.sd)
            out.cycleSd[p] = *s.sd;
    }
}

void EmgLiftAnalysis::measureDetail(ChannelLiftAnalysis &out, std::span<const double> rectified,
                                    std::span<const double> envelope, double startOffsetS) const
{
    std::vector<LiftQuality *> qualities;
    std::vector<double> iemgs;
    for (MeasuredLift &lift : out.lifts) {
        lift.detail = m_detail->measure(rectified, envelope, out.processed.sampleRateHz, startOffsetS,
                                        lift.samples, *m_traces);
        qualities.push_back(&lift.detail->quality);
        iemgs.push_back(lift.metrics.iemg);
    }
    out.iemgCv = flagIemgOutliers(qualities, iemgs, m_detail->qualitySettings());
}

void EmgLiftAnalysis::measureSpectra(ChannelLiftAnalysis &out, const BandpassedSignal &bandpassed) const
{
    // One plan per channel: SpectralFatigue keeps FFT scratch, and channels
    // may be analysed on several threads (analyseInPlaceOnThreads).
    SpectralFatigue spectra(*m_spectral, out.processed.sampleRateHz);
    // Finite: requireFinite passed, and the iEMG sums every |sample|.
    out.spectral = spectra.analyseFinite(bandpassed);
    std::vector<FatiguePoint> points;
    for (MeasuredLift &lift : out.lifts) {
        lift.spectral = spectra.analyseFinite(bandpassed.part(lift.samples.begin, lift.samples.size()));
        if (lift.spectral->ok())
            points.push_back({double(lift.index), 0.5 * (lift.window.startS + lift.window.endS),
                              lift.spectral->indices->mdfHz, lift.spectral->indices->mnfHz});
    }
    if (!out.lifts.empty())
        out.fatigue = fatigueTrendOf(std::move(points), m_confidenceLevel);
}

} // namespace sare::emg
