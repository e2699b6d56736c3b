#pragma once
// strain(pressure) of the subject's SKS calibration. The controller takes any
// callable, so the fitted cubic of core/model (SksCalibration) or a lambda can
// be passed in; the default is the paper's linear sensitivity.

#include <functional>

namespace sare::control {

// Strain in percent for an SKS pressure in kPa.
using StrainFunction = std::function<double(double pressureKpa)>;

// SKS upright pressure and sensitivity (paper §II-A-4: 300 kPa, 4.50 kPa per %).
inline constexpr double kDefaultBaselinePressureKpa = 300.0;
inline constexpr double kDefaultSensitivityKpaPerPct = 4.5;

// strain = (baseline - pressure) / sensitivity: pressure falls as the sensor stretches.
inline StrainFunction linearStrain(double baselinePressureKpa = kDefaultBaselinePressureKpa,
                                   double sensitivityKpaPerPct = kDefaultSensitivityKpaPerPct)
{
    return [baselinePressureKpa, sensitivityKpaPerPct](double pressureKpa) {
        return (baselinePressureKpa - pressureKpa) / sensitivityKpaPerPct;
    };
}

} // namespace sare::control
