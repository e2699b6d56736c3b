#include "core/emg/EmgMeasures.h"

#include "core/emg/LargeBuffer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sare::emg {

double trapezoidIntegral(std::span<const double> values, double sampleRateHz)
{
    if (values.size() < 2)
        return 0.0;
    CompensatedSum sum;
    for (double v : values)
        sum.add(v);
    sum.add(-0.5 * (values.front() + values.back()));
    return sum.value() / sampleRateHz;
}

std::vector<double> movingRms(std::span<const double> x, std::size_t windowSamples)
{
    std::vector<double> out;
    movingRms(x, windowSamples, out);
    return out;
}

namespace {

template <typename Vector>
void movingRmsInto(std::span<const double> x, std::size_t windowSamples, Vector &out)
{
    if (x.empty() || windowSamples == 0) {
        out.clear();
        return;
    }
    const std::size_t n = x.size();
    const std::size_t half = windowSamples / 2;
    resizeForOutput(out, n);
    auto firstOf = [&](std::size_t i) { return i > half ? i - half : 0; };
    auto lastOf = [&](std::size_t i) { return std::min(n - 1, i + half); };
    // Pass 1: sum of squares over [firstOf(i), lastOf(i)], carried from sample to
    // sample and recomputed exactly at the start of every block of one window
    // length, so rounding cannot accumulate over long recordings.
    for (std::size_t block = 0; block < n; block += windowSamples) {
        const std::size_t blockEnd = std::min(n, block + windowSamples);
        double sum = 0.0;
        for (std::size_t k = firstOf(block); k <= lastOf(block); ++k)
            sum += x[k] * x[k];
        out[block] = sum;
        std::size_t i = block + 1;
        // Interior: one sample enters and one leaves the window.
        for (; i < blockEnd && i > half && i + half < n; ++i) {
            const double enter = x[i + half], leave = x[i - half - 1];
            sum += enter * enter - leave * leave;
            out[i] = sum;
        }
        for (; i < blockEnd; ++i) { // near either end the window is truncated
            if (i + half < n)
                sum += x[i + half] * x[i + half];
            if (i > half)
                sum -= x[i - half - 1] * x[i - half - 1];
            out[i] = sum;
        }
    }
    // Pass 2: mean and root; the interior has full windows (vectorises).
    for (std::size_t i = 0; i < n; ++i) {
        if (i == half && i + half < n) {
            const double inverseCount = 1.0 / double(windowSamples);
            const std::size_t interiorEnd = n - half;
            for (; i < interiorEnd; ++i)
                out[i] = std::sqrt(std::max(0.0, out[i]) * inverseCount);
            if (i == n)
                break;
        }
        out[i] = std::sqrt(std::max(0.0, out[i]) / double(lastOf(i) - firstOf(i) + 1));
    }
}

} // namespace

void movingRms(std::span<const double> x, std::size_t windowSamples, std::vector<double> &out)
{
    movingRmsInto(x, windowSamples, out);
}

void movingRms(std::span<const double> x, std::size_t windowSamples, SampleVector &out)
{
    movingRmsInto(x, windowSamples, out);
}

EmgPeak findPeak(std::span<const double> envelope, double sampleRateHz)
{
    if (envelope.empty())
        throw std::invalid_argument("cannot find the peak of an empty envelope");
    const auto it = std::max_element(envelope.begin(), envelope.end());
    EmgPeak peak;
    peak.index = std::size_t(it - envelope.begin());
    peak.value = *it;
    peak.timeS = double(peak.index) / sampleRateHz;
    return peak;
}

double rootMeanSquare(std::span<const double> x)
{
    if (x.empty())
        return 0.0;
    CompensatedSum sum;
    for (double v : x)
        sum.add(v * v);
    return std::sqrt(sum.value() / double(x.size()));
}

} // namespace sare::emg
