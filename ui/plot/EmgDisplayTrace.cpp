// The EMG alignment plot's display traces (docs/trials.md, "Attaching external EMG").
#include "ui/plot/EmgDisplayTrace.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sare::ui {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kWindowS = 0.1;    // moving mean of the rectified signal
constexpr double kDisplayHz = 200.; // points kept per second
} // namespace

DisplayTrace displayEnvelope(const storage::Channel &channel)
{
    DisplayTrace out;
    const std::vector<double> &x = channel.samples;
    if (x.empty() || channel.sampleRateHz <= 0)
        return out;
    double sum = 0.0;
    std::size_t finite = 0;
    for (double v : x)
        if (std::isfinite(v)) {
            sum += v;
            ++finite;
        }
    const double mean = finite ? sum / double(finite) : 0.0;
    // Prefix sums of |x - mean| and of the finite count: each window is then two subtractions.
    std::vector<double> rectified(x.size() + 1, 0.0);
    std::vector<std::size_t> counted(x.size() + 1, 0);
    for (std::size_t i = 0; i < x.size(); ++i) {
        const bool ok = std::isfinite(x[i]);
        rectified[i + 1] = rectified[i] + (ok ? std::abs(x[i] - mean) : 0.0);
        counted[i + 1] = counted[i] + (ok ? 1 : 0);
    }
    const double fs = channel.sampleRateHz;
    const auto half = std::size_t(std::max(0.0, std::round(kWindowS * fs / 2.0)));
    const auto step = std::size_t(std::max(1.0, std::floor(fs / kDisplayHz)));
    out.timesS.reserve(x.size() / step + 1);
    out.values.reserve(x.size() / step + 1);
    for (std::size_t i = 0; i < x.size(); i += step) {
        const std::size_t a = i > half ? i - half : 0;
        const std::size_t b = std::min(x.size(), i + half + 1);
        const std::size_t n = counted[b] - counted[a];
        out.timesS.push_back(channel.startOffsetS + double(i) / fs);
        out.values.push_back(n ? (rectified[b] - rectified[a]) / double(n) : kNaN);
    }
    return out;
}

DisplayTrace displayRaw(const storage::Channel &channel)
{
    DisplayTrace out;
    const std::vector<double> &x = channel.samples;
    if (x.empty() || channel.sampleRateHz <= 0)
        return out;
    const double fs = channel.sampleRateHz;
    const auto step = std::size_t(std::max(1.0, std::floor(fs / kDisplayHz)));
    for (std::size_t i = 0; i < x.size(); i += step) {
        const std::size_t end = std::min(x.size(), i + step);
        double low = kNaN, high = kNaN;
        std::size_t lowAt = i, highAt = i;
        for (std::size_t k = i; k < end; ++k)
            if (std::isfinite(x[k])) {
                if (!(x[k] >= low)) { // also the first finite sample (low is NaN)
                    low = x[k];
                    lowAt = k;
                }
                if (!(x[k] <= high)) {
                    high = x[k];
                    highAt = k;
                }
            }
        // In the order they occur, so the line keeps the signal's shape.
        const std::size_t first = std::min(lowAt, highAt), second = std::max(lowAt, highAt);
        out.timesS.push_back(channel.startOffsetS + double(first) / fs);
        out.values.push_back(first == lowAt ? low : high);
        if (second != first) {
            out.timesS.push_back(channel.startOffsetS + double(second) / fs);
            out.values.push_back(second == highAt ? high : low);
        }
    }
    return out;
}

} // namespace sare::ui
