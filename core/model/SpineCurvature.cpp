#include "core/model/SpineCurvature.h"

#include "core/model/Units.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sare::model {

SpineCurvature::SpineCurvature(const SpineCurvatureParameters &parameters) : m_p(parameters)
{
    if (!std::isfinite(m_p.sensorHeightMm) || m_p.sensorHeightMm <= 0.0)
        throw std::invalid_argument("SpineCurvature: sensor height h must be positive (mm)");
    if (!std::isfinite(m_p.sensorLengthMm) || m_p.sensorLengthMm <= 0.0)
        throw std::invalid_argument("SpineCurvature: sensor length L must be positive (mm)");
}

double SpineCurvature::curvaturePerM(double strainPct) const
{
    if (!std::isfinite(strainPct))
        throw std::invalid_argument("SpineCurvature: strain is not a finite number");
    // A fibre at height h above the neutral axis stretches by ε = κ h.
    return units::pctToFraction(strainPct) / (m_p.sensorHeightMm / units::kMmPerM);
}

double SpineCurvature::lumbarFlexionRad(double strainPct) const
{
    return curvaturePerM(strainPct) * m_p.sensorLengthMm / units::kMmPerM;
}

double SpineCurvature::lumbarFlexionDeg(double strainPct) const
{
    return units::radiansToDegrees(lumbarFlexionRad(strainPct));
}

double SpineCurvature::strainPctForFlexionDeg(double flexionDeg) const
{
    if (!std::isfinite(flexionDeg))
        throw std::invalid_argument("SpineCurvature: flexion is not a finite number");
    const double curvaturePerM = units::degreesToRadians(flexionDeg) / (m_p.sensorLengthMm / units::kMmPerM);
    return units::fractionToPct(curvaturePerM * m_p.sensorHeightMm / units::kMmPerM);
}

} // namespace sare::model
