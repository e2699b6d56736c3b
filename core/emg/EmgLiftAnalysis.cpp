#include "core/emg/EmgLiftAnalysis.h"

#include "core/emg/EmgPipeline.h"

#include <cmath>

namespace sare::emg {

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
    out.processed = EmgPipeline(m_pipeline, sampleRateHz).process(raw);
    const std::vector<double> &envelope = out.processed.envelope;
    const std::vector<LiftWindow> windows =
        lifts ? *lifts : m_segmenter.fromEnvelope(envelope, sampleRateHz, startOffsetS);

    for (std::size_t k = 0; k < windows.size(); ++k) {
        const SampleRange samples = windows[k].samplesIn(sampleRateHz, startOffsetS, envelope.size());
        if (samples.empty())
            continue;
        out.lifts.push_back({k + 1, LiftWindow::fromSamples(samples, sampleRateHz, startOffsetS), samples,
                             measureLift(out.processed.rectified, envelope, sampleRateHz, samples)});
    }
    if (out.lifts.empty())
        return out;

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
    return out;
}

} // namespace sare::emg
