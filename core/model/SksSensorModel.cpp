#include "core/model/SksSensorModel.h"

#include "core/model/Units.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sare::model {

// The Fig. 5b reconstruction and the choice of defaults are described in SksSensorModel.h.
SksParameters SksParameters::paperDefaults()
{
    return SksParameters{};
}

namespace {

[[noreturn]] void fail(const std::string &message)
{
    throw std::invalid_argument("SksSensorModel: " + message);
}

struct Path {
    double arcDeg, arcMm, tangentMm, inclinationDeg, departureDeg;
};

// Arc, tangent and angles for loops of radius g whose centres are offset (d1, d2).
bool loopPath(double d1, double d2, double g, double knotDeg, Path &out)
{
    const double halfCentreMm = 0.5 * std::sqrt(d1 * d1 + d2 * d2);
    if (!(g > 0.0) || !(halfCentreMm > g))
        return false;
    out.inclinationDeg = units::radiansToDegrees(std::atan2(d1, d2));
    out.departureDeg = units::radiansToDegrees(std::acos(g / halfCentreMm));
    out.arcDeg = 180.0 - out.departureDeg - knotDeg - out.inclinationDeg;
    out.arcMm = units::kPi * g * out.arcDeg / 180.0;
    out.tangentMm = std::sqrt(halfCentreMm * halfCentreMm - g * g);
    return out.arcDeg >= 0.0;
}

} // namespace

SksSensorModel::SksSensorModel(const SksParameters &parameters) : m_p(parameters)
{
    const auto positive = [](double v, const char *name) {
        if (!std::isfinite(v) || v <= 0.0)
            fail(std::string("parameter ") + name + " must be positive");
    };
    positive(m_p.d1Mm, "d1Mm");
    positive(m_p.d2Mm, "d2Mm");
    positive(m_p.loopRadiusMm, "loopRadiusMm");
    positive(m_p.initialPressureKpa, "initialPressureKpa");
    positive(m_p.pressureExponent, "pressureExponent");
    positive(m_p.maxStrainPct, "maxStrainPct");
    if (!std::isfinite(m_p.knotAngleDeg) || m_p.knotAngleDeg < 0.0 || m_p.knotAngleDeg >= 90.0)
        fail("parameter knotAngleDeg must lie in [0, 90)");
    // The geometry must have a tangent and a non-negative arc over the whole range, and
    // the path must lengthen with strain so that pressure is monotone (the inverse needs it).
    constexpr int kChecks = 200;
    double previousMm = 0.0;
    for (int i = 0; i <= kChecks; ++i) {
        const double strainPct = m_p.maxStrainPct * i / kChecks;
        double lengthMm = 0.0;
        try {
            lengthMm = geometryAt(strainPct).pathLengthMm();
        } catch (const std::invalid_argument &) {
            fail("geometry (d_1, d_2, g_i, φ_c) has no valid loop path at " + std::to_string(strainPct) +
                 " % strain");
        }
        if (i > 0 && !(lengthMm > previousMm))
            fail("tube path does not lengthen with strain near " + std::to_string(strainPct) + " %");
        previousMm = lengthMm;
    }
}

void SksSensorModel::checkStrain(double strainPct) const
{
    if (!std::isfinite(strainPct) || strainPct < 0.0 || strainPct > m_p.maxStrainPct)
        fail("strain " + std::to_string(strainPct) + " % is outside the model's range [0, " +
             std::to_string(m_p.maxStrainPct) + "] %");
}

SksElementGeometry SksSensorModel::geometryAt(double strainPct) const
{
    checkStrain(strainPct);
    const double strain = units::pctToFraction(strainPct);
    const double d1 = m_p.d1Mm, d2 = m_p.d2Mm, gi = m_p.loopRadiusMm;
    const double knotRad = units::degreesToRadians(m_p.knotAngleDeg);

    SksElementGeometry geo;
    geo.strainPct = strainPct;
    geo.deltaDMm = strain * (2.0 * gi * std::cos(knotRad) + d2); // eq. 4
    const double quarterCentreSq = (d1 * d1 + d2 * d2) / 4.0;
    // eq. 5 solved for g_p.
    const double gpSq = geo.deltaDMm * geo.deltaDMm / 4.0 + quarterCentreSq -
                        (1.0 + strain) * (1.0 + strain) * (quarterCentreSq - gi * gi);
    if (!(gpSq > 0.0))
        fail("eq. 5 gives no loop radius at " + std::to_string(strainPct) + " % strain");
    geo.loopRadiusMm = std::sqrt(gpSq);

    Path path{};
    if (!loopPath(d1, d2 + geo.deltaDMm, geo.loopRadiusMm, m_p.knotAngleDeg, path))
        fail("loops have no crossing tangent at " + std::to_string(strainPct) + " % strain");
    geo.inclinationDeg = path.inclinationDeg;
    geo.departureDeg = path.departureDeg;
    geo.arcMm = path.arcMm;
    geo.tangentMm = path.tangentMm;
    geo.knotMm = 2.0 * gi * knotRad; // 2 g_i π φ_c / 180, unchanged by stretching
    return geo;
}

double SksSensorModel::pathLengthRatio(double strainPct) const
{
    return geometryAt(strainPct).pathLengthMm() / geometryAt(0.0).pathLengthMm(); // eq. 7
}

double SksSensorModel::pressureKpa(double strainPct) const
{
    return m_p.initialPressureKpa * std::pow(pathLengthRatio(strainPct), -m_p.pressureExponent);
}

double SksSensorModel::sensitivityKpaPerPct(double strainPct) const
{
    checkStrain(strainPct);
    // Central difference, one-sided at the ends of the range.
    constexpr double kStepPct = 1.0e-4;
    const double lo = std::max(0.0, strainPct - kStepPct);
    const double hi = std::min(m_p.maxStrainPct, strainPct + kStepPct);
    return (pressureKpa(lo) - pressureKpa(hi)) / (hi - lo);
}

double SksSensorModel::averageSensitivityKpaPerPct(double fromPct, double toPct) const
{
    checkStrain(fromPct);
    checkStrain(toPct);
    if (!(toPct > fromPct))
        fail("average sensitivity needs toPct > fromPct");
    return (pressureKpa(fromPct) - pressureKpa(toPct)) / (toPct - fromPct);
}

double SksSensorModel::strainPct(double pressureKpa) const
{
    const double highKpa = m_p.initialPressureKpa;
    const double lowKpa = this->pressureKpa(m_p.maxStrainPct);
    if (!std::isfinite(pressureKpa) || pressureKpa > highKpa || pressureKpa < lowKpa)
        fail("pressure " + std::to_string(pressureKpa) + " kPa is outside the model's range [" +
             std::to_string(lowKpa) + ", " + std::to_string(highKpa) + "] kPa");
    // Pressure falls monotonically with strain (checked at construction): bisect.
    double lo = 0.0, hi = m_p.maxStrainPct;
    for (int i = 0; i < 60 && hi - lo > 1.0e-12; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (this->pressureKpa(mid) > pressureKpa)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

} // namespace sare::model
