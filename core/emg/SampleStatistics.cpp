#include "core/emg/SampleStatistics.h"

#include <boost/math/distributions/students_t.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace sare::emg {

namespace {

void require(bool ok, const std::string &message)
{
    if (!ok)
        throw std::invalid_argument(message);
}

void requireFinite(std::span<const double> values, const char *what)
{
    for (std::size_t i = 0; i < values.size(); ++i) { // message only for the failing value
        if (!std::isfinite(values[i]))
            require(false, std::string(what) + ": value " + std::to_string(i) + " is not a finite number");
    }
}

double meanOf(std::span<const double> values)
{
    double sum = 0.0;
    for (double v : values)
        sum += v;
    return sum / double(values.size());
}

double sdOf(std::span<const double> values, double mean)
{
    double squares = 0.0;
    for (double v : values)
        squares += (v - mean) * (v - mean);
    return std::sqrt(squares / double(values.size() - 1));
}

} // namespace

double studentTCritical(double confidenceLevel, double degreesOfFreedom)
{
    require(confidenceLevel > 0 && confidenceLevel < 1,
            "statistics: confidence level must be in (0, 1), got " + std::to_string(confidenceLevel));
    require(degreesOfFreedom > 0,
            "statistics: degrees of freedom must be > 0, got " + std::to_string(degreesOfFreedom));
    const boost::math::students_t dist(degreesOfFreedom);
    return boost::math::quantile(dist, 0.5 + confidenceLevel / 2.0);
}

SampleSummary summarise(std::span<const double> values, double confidenceLevel)
{
    require(!values.empty(), "statistics: no values to summarise");
    require(confidenceLevel > 0 && confidenceLevel < 1,
            "statistics: confidence level must be in (0, 1), got " + std::to_string(confidenceLevel));
    requireFinite(values, "statistics");
    SampleSummary s;
    s.n = values.size();
    s.mean = meanOf(values);
    s.confidenceLevel = confidenceLevel;
    if (s.n >= 2) {
        s.sd = sdOf(values, s.mean);
        s.ciHalfWidth = studentTCritical(confidenceLevel, double(s.n - 1)) * *s.sd / std::sqrt(double(s.n));
        s.ciLow = s.mean - *s.ciHalfWidth;
        s.ciHigh = s.mean + *s.ciHalfWidth;
    }
    return s;
}

PairedTTest pairedTTest(std::span<const double> first, std::span<const double> second)
{
    require(first.size() == second.size(), "paired t-test: the two samples differ in length (" +
                                               std::to_string(first.size()) + " vs " +
                                               std::to_string(second.size()) + ")");
    require(first.size() >= 2, "paired t-test: needs at least 2 pairs, got " + std::to_string(first.size()));
    requireFinite(first, "paired t-test (first sample)");
    requireFinite(second, "paired t-test (second sample)");

    std::vector<double> diff(first.size());
    for (std::size_t i = 0; i < first.size(); ++i)
        diff[i] = first[i] - second[i];
    PairedTTest r;
    r.n = diff.size();
    r.meanDifference = meanOf(diff);
    r.sdDifference = sdOf(diff, r.meanDifference);
    r.degreesOfFreedom = double(r.n - 1);
    if (r.sdDifference == 0.0) {
        // Identical differences: no spread to test against (as SciPy: +-inf or NaN).
        if (r.meanDifference == 0.0) {
            r.t = std::numeric_limits<double>::quiet_NaN();
            r.pTwoSided = std::numeric_limits<double>::quiet_NaN();
        } else {
            r.t = std::copysign(std::numeric_limits<double>::infinity(), r.meanDifference);
            r.pTwoSided = 0.0;
        }
        return r;
    }
    r.t = r.meanDifference / (r.sdDifference / std::sqrt(double(r.n)));
    const boost::math::students_t dist(r.degreesOfFreedom);
    r.pTwoSided = 2.0 * boost::math::cdf(boost::math::complement(dist, std::fabs(r.t)));
    return r;
}

} // namespace sare::emg
