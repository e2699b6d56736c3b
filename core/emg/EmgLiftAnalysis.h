#pragma once
// Per-channel, per-lift analysis of one recording (DESIGN §8): run the EMG
// pipeline on a channel, cut it into lifts (given lifts, e.g. from the suit's
// strain, mapped onto the channel by time; else the channel's own envelope
// bursts), and measure every lift, with statistics across lifts and the
// envelope's mean +- SD over the normalised lift cycle.

#include "core/emg/EmgChannelResult.h"
#include "core/emg/EmgPipelineSettings.h"
#include "core/emg/LiftMetrics.h"
#include "core/emg/LiftSegmenter.h"
#include "core/emg/LiftWindow.h"
#include "core/emg/SampleStatistics.h"

#include <optional>
#include <span>
#include <vector>

namespace sare::emg {

struct MeasuredLift {
    std::size_t index = 0; // 1-based position among the lifts of the segmentation
    LiftWindow window;     // recording time of the lift's samples on this channel
    SampleRange samples;   // on this channel
    LiftMetrics metrics;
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
};

class EmgLiftAnalysis {
public:
    // Throws std::invalid_argument for invalid segmentation settings.
    EmgLiftAnalysis(const EmgPipelineSettings &pipeline, const LiftSegmenter &segmenter,
                    double confidenceLevel = 0.95);

    const EmgPipelineSettings &pipelineSettings() const { return m_pipeline; }
    const LiftSegmenter &segmenter() const { return m_segmenter; }

    // `lifts`: windows in recording time shared by all channels (from strain);
    // nullopt: segment this channel's own envelope. Lifts that do not overlap
    // the channel are skipped. Throws std::invalid_argument (pipeline or
    // segmentation errors) for a channel too short or with bad samples.
    ChannelLiftAnalysis analyse(std::span<const double> raw, double sampleRateHz, double startOffsetS,
                                const std::optional<std::vector<LiftWindow>> &lifts = std::nullopt) const;

private:
    EmgPipelineSettings m_pipeline;
    LiftSegmenter m_segmenter;
    double m_confidenceLevel;
};

} // namespace sare::emg
