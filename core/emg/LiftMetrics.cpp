#include "core/emg/LiftMetrics.h"

#include "core/emg/EmgMeasures.h"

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

void requireFinite(std::span<const double> x, const char *what)
{
    require(!x.empty(), std::string(what) + ": the input is empty");
    // The message is built only for the failing sample: building it for every
    // sample (an allocation each) made this check cost more than the filters.
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!std::isfinite(x[i]))
            require(false, std::string(what) + ": sample " + std::to_string(i) + " is not a finite number");
    }
}

} // namespace

double peakOf(std::span<const double> envelope)
{
    requireFinite(envelope, "peak");
    return *std::max_element(envelope.begin(), envelope.end());
}

std::vector<double> resampleToCycle(std::span<const double> x, std::size_t points)
{
    requireFinite(x, "cycle resampling");
    require(points >= 2, "cycle resampling: needs at least 2 points, got " + std::to_string(points));
    std::vector<double> out(points);
    const double last = double(x.size() - 1);
    for (std::size_t k = 0; k < points; ++k) {
        const double position = last * double(k) / double(points - 1);
        const auto i = std::min(static_cast<std::size_t>(position), x.size() - 1);
        const double frac = position - double(i);
        out[k] = (i + 1 < x.size() && frac > 0) ? x[i] + frac * (x[i + 1] - x[i]) : x[i];
    }
    return out;
}

LiftMetrics measureLift(std::span<const double> rectified, std::span<const double> envelope,
                        double sampleRateHz, const SampleRange &range)
{
    require(rectified.size() == envelope.size(),
            "lift metrics: rectified signal (" + std::to_string(rectified.size()) +
                " samples) and envelope (" + std::to_string(envelope.size()) + " samples) differ in length");
    require(std::isfinite(sampleRateHz) && sampleRateHz > 0,
            "lift metrics: sample rate must be > 0 Hz, got " + std::to_string(sampleRateHz));
    require(!range.empty(), "lift metrics: the lift has no samples");
    require(range.end <= envelope.size(), "lift metrics: lift ends at sample " + std::to_string(range.end) +
                                              " past the channel's " + std::to_string(envelope.size()) +
                                              " samples");
    const auto rect = rectified.subspan(range.begin, range.size());
    const auto env = envelope.subspan(range.begin, range.size());
    LiftMetrics m;
    m.peak = peakOf(env);
    requireFinite(rect, "lift metrics (rectified)");
    m.iemg = trapezoidIntegral(rect, sampleRateHz);
    m.durationS = double(range.size()) / sampleRateHz;
    m.cycleEnvelope = resampleToCycle(env);
    return m;
}

} // namespace sare::emg
