#pragma once
// Unit constants and conversions shared by the physical models. Names carry
// the unit; everything else in core/model carries units in its identifiers.

#include <numbers>

namespace sare::model::units {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kGravityMPerS2 = 9.81; // standard gravity, as used throughout the paper's figures

inline constexpr double kPaPerKpa = 1.0e3;
inline constexpr double kKpaPerMpa = 1.0e3;
inline constexpr double kPaPerMpa = 1.0e6;
inline constexpr double kMmPerM = 1.0e3;
inline constexpr double kMm3PerMl = 1.0e3; // 1 ml = 1 cm^3 = 1000 mm^3
inline constexpr double kPctPerUnit = 100.0;

// 1 MPa = 1 N/mm^2: pressure in MPa times area in mm^2 is a force in N.
constexpr double forceN(double pressureMpa, double areaMm2)
{
    return pressureMpa * areaMm2;
}

constexpr double degreesToRadians(double degrees)
{
    return degrees * kPi / 180.0;
}
constexpr double radiansToDegrees(double radians)
{
    return radians * 180.0 / kPi;
}

constexpr double pctToFraction(double pct)
{
    return pct / kPctPerUnit;
}
constexpr double fractionToPct(double fraction)
{
    return fraction * kPctPerUnit;
}

} // namespace sare::model::units
