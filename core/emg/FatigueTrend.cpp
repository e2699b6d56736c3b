#include "core/emg/FatigueTrend.h"

#include "core/emg/SampleStatistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sare::emg {

std::optional<LinearFit> fitLine(std::span<const double> x, std::span<const double> y, double confidenceLevel)
{
    if (x.size() != y.size())
        throw std::invalid_argument("fitLine: x and y differ in length");
    const std::size_t n = x.size();
    if (n < 2)
        return std::nullopt;
    double mx = 0.0, my = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        mx += x[i];
        my += y[i];
    }
    mx /= double(n);
    my /= double(n);
    double sxx = 0.0, sxy = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        sxx += (x[i] - mx) * (x[i] - mx);
        sxy += (x[i] - mx) * (y[i] - my);
    }
    if (!(sxx > 0.0))
        return std::nullopt;
    LinearFit fit;
    fit.n = n;
    fit.slope = sxy / sxx;
    fit.intercept = my - fit.slope * mx;
    if (n >= 3) {
        double sse = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const double r = y[i] - (fit.intercept + fit.slope * x[i]);
            sse += r * r;
        }
        const double se = std::sqrt(sse / double(n - 2) / sxx);
        const double half = studentTCritical(confidenceLevel, double(n - 2)) * se;
        fit.ciLow = fit.slope - half;
        fit.ciHigh = fit.slope + half;
    }
    return fit;
}

namespace {

IndexTrend trendOf(const std::vector<double> &number, const std::vector<double> &time,
                   const std::vector<double> &value, double level)
{
    IndexTrend t;
    t.perLift = fitLine(number, value, level);
    t.perSecond = fitLine(time, value, level);
    const std::size_t q = value.size() / 4;
    if (q >= 1) {
        double first = 0.0, last = 0.0;
        for (std::size_t i = 0; i < q; ++i) {
            first += value[i];
            last += value[value.size() - q + i];
        }
        if (first > 0.0)
            t.quarterChangePct = (last - first) / first * 100.0;
    }
    return t;
}

} // namespace

FatigueTrend fatigueTrendOf(std::vector<FatiguePoint> points, double confidenceLevel)
{
    if (!(confidenceLevel > 0.0 && confidenceLevel < 1.0))
        throw std::invalid_argument("fatigue trend: confidence level must be in (0, 1)");
    for (const FatiguePoint &p : points)
        if (!std::isfinite(p.liftNumber) || !std::isfinite(p.timeS) || !std::isfinite(p.mdfHz) ||
            !std::isfinite(p.mnfHz))
            throw std::invalid_argument("fatigue trend: lift " + std::to_string(p.liftNumber) +
                                        " has a value that is not finite");
    std::stable_sort(points.begin(), points.end(), [](const FatiguePoint &a, const FatiguePoint &b) {
        return a.liftNumber < b.liftNumber;
    });
    std::vector<double> number, time, mdf, mnf;
    for (const FatiguePoint &p : points) {
        number.push_back(p.liftNumber);
        time.push_back(p.timeS);
        mdf.push_back(p.mdfHz);
        mnf.push_back(p.mnfHz);
    }
    FatigueTrend t;
    t.lifts = points.size();
    t.confidenceLevel = confidenceLevel;
    t.mdf = trendOf(number, time, mdf, confidenceLevel);
    t.mnf = trendOf(number, time, mnf, confidenceLevel);
    return t;
}

namespace {
std::string liftsWord(std::size_t n)
{
    return std::to_string(n) + (n == 1 ? " lift" : " lifts") + " with spectral indices";
}
} // namespace

std::string FatigueTrend::slopeAbsence() const
{
    return mdf.perLift ? std::string() : liftsWord(lifts) + "; a slope needs 2";
}

std::string FatigueTrend::ciAbsence() const
{
    return mdf.perLift && mdf.perLift->ciLow ? std::string()
                                             : liftsWord(lifts) + "; a confidence interval needs 3";
}

std::string FatigueTrend::quarterAbsence() const
{
    if (mdf.quarterChangePct)
        return {};
    return lifts < 4 ? liftsWord(lifts) + "; quarters need 4"
                     : "the first quarter's mean MDF is not positive; no change in per cent of it";
}

} // namespace sare::emg
