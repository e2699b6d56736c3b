#include "core/emg/LiftWindow.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sare::emg {

namespace {

// First sample index whose time is >= t. The small tolerance keeps exact
// multiples (t = i / fs computed in floating point) on sample i.
std::size_t firstSampleAtOrAfter(double t, double sampleRateHz, double startOffsetS, std::size_t sampleCount)
{
    const double position = (t - startOffsetS) * sampleRateHz;
    if (position <= 0)
        return 0;
    const double index = std::ceil(position - 1e-6);
    return std::min(sampleCount, static_cast<std::size_t>(index));
}

} // namespace

SampleRange LiftWindow::samplesIn(double sampleRateHz, double startOffsetS, std::size_t sampleCount) const
{
    if (!std::isfinite(sampleRateHz) || sampleRateHz <= 0)
        throw std::invalid_argument("lift window: sample rate must be > 0 Hz, got " +
                                    std::to_string(sampleRateHz));
    const std::size_t begin = firstSampleAtOrAfter(startS, sampleRateHz, startOffsetS, sampleCount);
    const std::size_t end = firstSampleAtOrAfter(endS, sampleRateHz, startOffsetS, sampleCount);
    return {begin, std::max(begin, end)};
}

LiftWindow LiftWindow::fromSamples(const SampleRange &range, double sampleRateHz, double startOffsetS)
{
    if (!std::isfinite(sampleRateHz) || sampleRateHz <= 0)
        throw std::invalid_argument("lift window: sample rate must be > 0 Hz, got " +
                                    std::to_string(sampleRateHz));
    return {startOffsetS + double(range.begin) / sampleRateHz,
            startOffsetS + double(range.end) / sampleRateHz};
}

} // namespace sare::emg
