#pragma once
// The trend of the spectral fatigue indices over a trial (docs/architecture.md,
// "Fatigue trend"; issue 24): MDF and MNF per lift regressed by ordinary least
// squares on the lift's number and on its time (the lift's mid-point), the
// slope with its confidence interval (Student's t, n - 2 degrees of freedom),
// and the change from the first quarter of the lifts to the last:
//   q = floor(n / 4) lifts, change = (mean of the last q - mean of the first q)
//       / mean of the first q x 100 %.
// A muscle that tires shows falling MDF and MNF (negative slopes).

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace sare::emg {

// One lift with spectral indices.
struct FatiguePoint {
    double liftNumber = 0.0; // 1-based, as numbered by the segmentation
    double timeS = 0.0;      // recording time of the lift's mid-point
    double mdfHz = 0.0;
    double mnfHz = 0.0;
};

struct LinearFit {
    std::size_t n = 0;
    double slope = 0.0; // index unit per x unit
    double intercept = 0.0;
    std::optional<double> ciLow; // n >= 3 (n - 2 degrees of freedom)
    std::optional<double> ciHigh;
};

// Least squares y = a + b x. Nullopt when fewer than 2 points or x constant.
std::optional<LinearFit> fitLine(std::span<const double> x, std::span<const double> y,
                                 double confidenceLevel);

struct IndexTrend {
    std::optional<LinearFit> perLift;       // Hz per lift
    std::optional<LinearFit> perSecond;     // Hz per second of recording time
    std::optional<double> quarterChangePct; // n >= 4
};

struct FatigueTrend {
    std::size_t lifts = 0; // lifts with indices (those without are left out)
    double confidenceLevel = 0.95;
    IndexTrend mdf;
    IndexTrend mnf;

    // Why the slope is missing ("1 lift with spectral indices; a slope needs 2"), empty when present.
    std::string slopeAbsence() const;
    std::string ciAbsence() const;      // empty when the CI is present
    std::string quarterAbsence() const; // empty when the quarter change is present
};

// Points in any order; they are ordered by lift number. Throws
// std::invalid_argument for a non-finite value or a level outside (0, 1).
FatigueTrend fatigueTrendOf(std::vector<FatiguePoint> points, double confidenceLevel = 0.95);

} // namespace sare::emg
