#include "core/emg/OnsetDetector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sare::emg {

namespace {

void require(bool ok, const std::string &message)
{
    if (!ok)
        throw std::invalid_argument(message);
}

std::size_t samplesFor(double seconds, double sampleRateHz)
{
    return static_cast<std::size_t>(std::llround(seconds * sampleRateHz));
}

// Start of the window of `length` samples with the lowest mean, O(n). The
// window sum is prefix[s + length] - prefix[s] with prefix[i + 1] = prefix[i]
// + x[i]; two cursors run that same recurrence, one `length` ahead, so the
// values are those of a prefix-sum array without allocating one (a long
// recording's array cost more to allocate and touch than to compute).
std::size_t quietestWindowStart(std::span<const double> x, std::size_t length)
{
    double lead = 0.0, lag = 0.0;
    for (std::size_t i = 0; i < length; ++i)
        lead += x[i];
    std::size_t best = 0;
    double bestSum = lead - lag;
    for (std::size_t s = 1; s + length <= x.size(); ++s) {
        lead += x[s + length - 1];
        lag += x[s - 1];
        const double sum = lead - lag;
        if (sum < bestSum) {
            bestSum = sum;
            best = s;
        }
    }
    return best;
}

} // namespace

void OnsetSettings::validate() const
{
    require(std::isfinite(baselineWindowS) && baselineWindowS > 0,
            "onset settings: baselineWindowS must be > 0, got " + std::to_string(baselineWindowS));
    require(std::isfinite(sdMultiplier) && sdMultiplier >= 0,
            "onset settings: sdMultiplier (k) must be >= 0, got " + std::to_string(sdMultiplier));
    require(std::isfinite(peakFraction) && peakFraction > 0 && peakFraction < 1,
            "onset settings: peakFraction must be in (0, 1), got " + std::to_string(peakFraction));
    require(std::isfinite(minActiveDurationS) && minActiveDurationS >= 0,
            "onset settings: minActiveDurationS must be >= 0, got " + std::to_string(minActiveDurationS));
    require(std::isfinite(mergeGapS) && mergeGapS >= 0,
            "onset settings: mergeGapS must be >= 0, got " + std::to_string(mergeGapS));
}

OnsetDetector::OnsetDetector(const OnsetSettings &settings) : m_settings(settings)
{
    m_settings.validate();
}

OnsetDetection OnsetDetector::analyse(std::span<const double> envelope, double sampleRateHz) const
{
    require(!envelope.empty(), "onset detection: the envelope is empty");
    require(std::isfinite(sampleRateHz) && sampleRateHz > 0,
            "onset detection: sample rate must be > 0 Hz, got " + std::to_string(sampleRateHz));
    for (std::size_t i = 0; i < envelope.size(); ++i) { // message only for the failing sample
        if (!std::isfinite(envelope[i]))
            require(false,
                    "onset detection: envelope sample " + std::to_string(i) + " is not a finite number");
    }

    const std::size_t windowLength =
        std::max<std::size_t>(1, samplesFor(m_settings.baselineWindowS, sampleRateHz));
    require(windowLength <= envelope.size(),
            "onset detection: baseline window of " + std::to_string(m_settings.baselineWindowS) +
                " s is longer than the signal (" + std::to_string(double(envelope.size()) / sampleRateHz) +
                " s)");

    OnsetDetection out;
    const std::size_t windowStart = m_settings.baselineWindow == OnsetSettings::BaselineWindow::Quietest
                                        ? quietestWindowStart(envelope, windowLength)
                                        : 0;
    out.baselineRange = {windowStart, windowStart + windowLength};
    const auto baseline = envelope.subspan(windowStart, windowLength);
    double sum = 0.0;
    for (double v : baseline)
        sum += v;
    out.baselineMean = sum / double(baseline.size());
    double squares = 0.0;
    for (double v : baseline)
        squares += (v - out.baselineMean) * (v - out.baselineMean);
    out.baselineSd = baseline.size() > 1 ? std::sqrt(squares / double(baseline.size() - 1)) : 0.0;

    if (m_settings.rule == OnsetSettings::ThresholdRule::BaselineSd) {
        out.threshold = out.baselineMean + m_settings.sdMultiplier * out.baselineSd;
    } else {
        const double peak = *std::max_element(envelope.begin(), envelope.end());
        out.threshold = out.baselineMean + m_settings.peakFraction * (peak - out.baselineMean);
    }

    // Raw active runs.
    std::vector<SampleRange> runs;
    for (std::size_t i = 0; i < envelope.size();) {
        if (envelope[i] > out.threshold) {
            const std::size_t begin = i;
            while (i < envelope.size() && envelope[i] > out.threshold)
                ++i;
            runs.push_back({begin, i});
        } else {
            ++i;
        }
    }

    // Bridge short quiet gaps, then reject short bursts.
    const std::size_t mergeGap = samplesFor(m_settings.mergeGapS, sampleRateHz);
    std::vector<SampleRange> merged;
    for (const SampleRange &r : runs) {
        if (!merged.empty() && r.begin - merged.back().end < mergeGap)
            merged.back().end = r.end;
        else
            merged.push_back(r);
    }
    const std::size_t minLength = samplesFor(m_settings.minActiveDurationS, sampleRateHz);
    for (const SampleRange &r : merged) {
        if (r.size() >= minLength)
            out.bursts.push_back(r);
    }
    return out;
}

} // namespace sare::emg
