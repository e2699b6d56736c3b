#pragma once
// Descriptive statistics across lifts or across subjects, and the paired
// t-test across subjects (assisted vs unassisted). SD uses n - 1; the
// confidence interval uses Student's t with n - 1 degrees of freedom. With
// n = 1 the SD and the interval do not exist and are reported as absent.

#include <optional>
#include <span>

namespace sare::emg {

struct SampleSummary {
    std::size_t n = 0;
    double mean = 0.0;
    std::optional<double> sd;          // n >= 2
    double confidenceLevel = 0.95;     // e.g. 0.95
    std::optional<double> ciHalfWidth; // t(1 - alpha/2, n - 1) * sd / sqrt(n)
    std::optional<double> ciLow;       // mean - half width
    std::optional<double> ciHigh;      // mean + half width
};

// Throws std::invalid_argument for no values, a non-finite value or a level
// outside (0, 1).
SampleSummary summarise(std::span<const double> values, double confidenceLevel = 0.95);

// Two-sided quantile helper: t such that P(|T| <= t) = confidenceLevel, df > 0.
double studentTCritical(double confidenceLevel, double degreesOfFreedom);

struct PairedTTest {
    std::size_t n = 0;
    double meanDifference = 0.0; // mean of (first - second)
    double sdDifference = 0.0;   // n - 1
    double t = 0.0;              // +-inf when the differences are equal and non-zero; NaN when all zero
    double degreesOfFreedom = 0.0;
    double pTwoSided = 0.0; // 0 for t = +-inf; NaN when t is NaN
};

// Paired t-test on (first[i], second[i]). Throws std::invalid_argument when
// the lengths differ, n < 2 or a value is not finite.
PairedTTest pairedTTest(std::span<const double> first, std::span<const double> second);

} // namespace sare::emg
