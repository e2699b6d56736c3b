#pragma once
// Per-channel, per-lift analysis of one recording (DESIGN §8): run the EMG
// pipeline on a channel, cut it into lifts (given lifts, e.g. from the suit's
// strain, mapped onto the channel by time; else the channel's own envelope
// bursts), and measure every lift, with statistics across lifts and the
// envelope's mean +- SD over the normalised lift cycle.
// The pipeline is FastEmgPipeline, the one engine every command runs (channels
// of one rate and length go through it in pairs); EmgPipeline, the plain
// reading of DESIGN §8, is its test oracle.

#include "core/emg/EmgChannelResult.h"
#include "core/emg/EmgPipelineSettings.h"
#include "core/emg/FatigueTrend.h"
#include "core/emg/LiftDetail.h"
#include "core/emg/LiftMetrics.h"
#include "core/emg/LiftSegmenter.h"
#include "core/emg/LiftWindow.h"
#include "core/emg/SampleStatistics.h"
#include "core/emg/SpectralFatigue.h"

#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

namespace sare::emg {

struct MeasuredLift {
    std::size_t index = 0; // 1-based position among the lifts of the segmentation
    LiftWindow window;     // recording time of the lift's samples on this channel
    SampleRange samples;   // on this channel
    LiftMetrics metrics;
    std::optional<LiftDetail> detail;        // with setLiftDetail: phases, strain bins, MSAM force, flags
    std::optional<SpectralOutcome> spectral; // with setSpectralFatigue: MDF and MNF, or why not
};

struct ChannelLiftAnalysis {
    EmgChannelResult processed; // whole-channel pipeline output (peak, iEMG, envelope...)
    std::vector<MeasuredLift> lifts;
    // Across this channel's lifts; absent when there are no lifts.
    std::optional<SampleSummary> peakAcrossLifts;
    std::optional<SampleSummary> iemgAcrossLifts;
    std::optional<SampleSummary> durationAcrossLifts;
    std::vector<double> cycleMean; // kCyclePoints values; empty without lifts
    std::vector<double> cycleSd;   // n - 1 per point; empty with fewer than 2 lifts
    std::optional<double> iemgCv;  // with setLiftDetail: SD / mean of the lifts' iEMG
    // With setSpectralFatigue: the whole channel's MDF and MNF (or why not),
    // and their trend over the lifts that have them (absent without lifts).
    std::optional<SpectralOutcome> spectral;
    std::optional<FatigueTrend> fatigue;
};

struct EmgChannelInput {
    std::span<const double> samples;
    double sampleRateHz = 0.0;
    double startOffsetS = 0.0; // time of the first sample in the recording
};

// A channel whose samples the analysis may overwrite (analyseInPlace).
struct EmgChannelBuffer {
    std::span<double> samples;
    double sampleRateHz = 0.0;
    double startOffsetS = 0.0;
};

// A channel the analysis failed on; `channel` is its index in the input list.
class EmgChannelError : public std::invalid_argument {
public:
    EmgChannelError(std::size_t channel, const std::string &message)
        : std::invalid_argument(message), m_channel(channel)
    {
    }
    std::size_t channel() const { return m_channel; }

private:
    std::size_t m_channel;
};

class EmgLiftAnalysis {
public:
    // Throws std::invalid_argument for invalid segmentation settings.
    EmgLiftAnalysis(const EmgPipelineSettings &pipeline, const LiftSegmenter &segmenter,
                    double confidenceLevel = 0.95);

    const EmgPipelineSettings &pipelineSettings() const { return m_pipeline; }
    const LiftSegmenter &segmenter() const { return m_segmenter; }
    // Whole-channel stages `processed` keeps besides rectified and envelope
    // (default all; EmgStages::liftsOnly() for a summary of peaks and iEMGs).
    void setStages(const EmgStages &stages) { m_stages = stages; }
    // Also MDF and MNF of the band-passed signal (SpectralFatigue), for the
    // whole channel and each lift, and their trend (nullopt: off, the
    // default). Throws std::invalid_argument for invalid settings.
    void setSpectralFatigue(const std::optional<SpectralFatigueSettings> &settings);
    const std::optional<SpectralFatigueSettings> &spectralFatigue() const { return m_spectral; }
    // Measure each lift's LiftDetail from the suit's channels too; both must
    // outlive the analyse calls (nullptr: no detail).
    void setLiftDetail(const LiftDetailAnalysis *detail, const SuitTraces *traces)
    {
        m_detail = detail;
        m_traces = traces;
    }

    // `lifts`: windows in recording time shared by all channels (from strain);
    // nullopt: segment this channel's own envelope. Lifts that do not overlap
    // the channel are skipped. Throws std::invalid_argument (pipeline or
    // segmentation errors) for a channel too short or with bad samples, and
    // when a result is not finite (samples near the largest double overflow
    // in the filters: an error, never a NaN iEMG reported as a number).
    ChannelLiftAnalysis analyse(std::span<const double> raw, double sampleRateHz, double startOffsetS,
                                const std::optional<std::vector<LiftWindow>> &lifts = std::nullopt) const;
    // Several channels at once, results in input order: what `sare emg
    // summary` runs. Throws EmgChannelError naming the first channel that fails.
    std::vector<ChannelLiftAnalysis> analyse(const std::vector<EmgChannelInput> &channels,
                                             const std::optional<std::vector<LiftWindow>> &lifts) const;
    // The same results without the whole-signal vectors (processed keeps the
    // peak and iEMG only), computed in the channels' own memory: their samples
    // are overwritten with the rectified signal. Peak memory is the samples
    // plus one channel's envelope, against three times the samples for
    // analyse(); what `sare emg summary` runs on recordings of any length.
    // With spectral fatigue on, the channels' spectra run last, on up to
    // `spectralThreads` threads (the caller's included), one channel each.
    std::vector<ChannelLiftAnalysis> analyseInPlace(const std::vector<EmgChannelBuffer> &channels,
                                                    const std::optional<std::vector<LiftWindow>> &lifts,
                                                    std::size_t spectralThreads = 1) const;

private:
    // Lifts and statistics of a channel from its pipeline output.
    void measure(ChannelLiftAnalysis &out, std::span<const double> rectified,
                 std::span<const double> envelope, double startOffsetS,
                 const std::optional<std::vector<LiftWindow>> &lifts) const;
    // MDF/MNF of the channel and its measured lifts, and their trend.
    void measureSpectra(ChannelLiftAnalysis &out, const BandpassedSignal &bandpassed) const;
    void measureSpectraInPlace(std::vector<ChannelLiftAnalysis> &out,
                               const std::vector<EmgChannelBuffer> &channels,
                               const std::vector<SignBits> &signs, std::size_t threads) const;
    void measureDetail(ChannelLiftAnalysis &out, std::span<const double> rectified,
                       std::span<const double> envelope, double startOffsetS) const;

    EmgPipelineSettings m_pipeline;
    LiftSegmenter m_segmenter;
    double m_confidenceLevel;
    EmgStages m_stages;
    const LiftDetailAnalysis *m_detail = nullptr;
    const SuitTraces *m_traces = nullptr;
    std::optional<SpectralFatigueSettings> m_spectral;
};

} // namespace sare::emg
