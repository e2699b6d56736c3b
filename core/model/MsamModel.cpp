#include "core/model/MsamModel.h"

#include "core/model/Units.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sare::model {

// The derivation of the defaults (α, A_t, d_o) sits next to them in MsamModel.h.

namespace {

void require(bool condition, const std::string &message)
{
    if (!condition)
        throw std::invalid_argument("MsamModel: " + message);
}

std::string rangeText(double lo, double hi)
{
    std::string text = "[";
    text += std::to_string(lo);
    text += ", ";
    text += std::to_string(hi);
    text += "]";
    return text;
}

void requireIn(double value, double lo, double hi, const char *name)
{
    // The message is built only on failure: these checks sit on the simulator's 1 kHz step.
    if (std::isfinite(value) && value >= lo && value <= hi)
        return;
    require(false, std::string(name) + " " + std::to_string(value) + " is outside " + rangeText(lo, hi));
}

} // namespace

MsamModel::MsamModel(const MsamParameters &parameters) : m_p(parameters)
{
    const auto positive = [](double v, const char *name) {
        require(std::isfinite(v) && v > 0.0, std::string("parameter ") + name + " must be positive");
    };
    positive(m_p.initialLengthMm, "initialLengthMm");
    positive(m_p.youngsModulusMpa, "youngsModulusMpa");
    positive(m_p.preStretch, "preStretch");
    positive(m_p.tubeAreaMm2, "tubeAreaMm2");
    positive(m_p.tubeOuterDiameterMm, "tubeOuterDiameterMm");
    positive(m_p.pistonAreaMm2, "pistonAreaMm2");
    positive(m_p.ratedStrain, "ratedStrain");
    positive(m_p.fluidMlAtRatedStrain, "fluidMlAtRatedStrain");
    positive(m_p.maxElongationMm, "maxElongationMm");
    require(std::isfinite(m_p.springConstantNPerM) && m_p.springConstantNPerM >= 0.0,
            "parameter springConstantNPerM must not be negative");
    require(m_p.muscleCount >= 1, "parameter muscleCount must be at least 1");
    // Eq. 3 needs a positive effective area at every elongation; it is smallest at x = 0.
    const double lumenAreaMm2 = units::kPi / 4.0 * m_p.tubeOuterDiameterMm * m_p.tubeOuterDiameterMm;
    require(lumenAreaMm2 > m_p.preStretch * m_p.tubeAreaMm2,
            "π/4 d_o² must exceed α A_t (eq. 3 has no positive pressure area)");
}

double MsamModel::maxStrain() const
{
    return m_p.maxElongationMm / m_p.initialLengthMm;
}

double MsamModel::forcePerMuscleN(double elongationMm) const
{
    requireIn(elongationMm, 0.0, m_p.maxElongationMm, "elongation (mm)");
    const double stretchTerm = 1.0 - 1.0 / (1.0 + elongationMm / m_p.initialLengthMm);
    const double tubeN = m_p.preStretch * m_p.youngsModulusMpa * m_p.tubeAreaMm2 * stretchTerm;
    const double coilN = m_p.springConstantNPerM * elongationMm / units::kMmPerM;
    return tubeN + coilN; // eq. 2
}

double MsamModel::forceTotalN(double elongationMm) const
{
    return m_p.muscleCount * forcePerMuscleN(elongationMm);
}

double MsamModel::internalPressureMpa(double elongationMm) const
{
    const double forceN = forcePerMuscleN(elongationMm);
    const double areaMm2 = units::kPi / 4.0 * m_p.tubeOuterDiameterMm * m_p.tubeOuterDiameterMm -
                           m_p.preStretch * m_p.tubeAreaMm2 / (1.0 + elongationMm / m_p.initialLengthMm);
    return forceN / areaMm2; // eq. 3, N/mm² = MPa
}

double MsamModel::totalPistonAreaMm2() const
{
    return m_p.muscleCount * m_p.pistonAreaMm2;
}

double MsamModel::actuatorThrustN(double pressureMpa) const
{
    requireIn(pressureMpa, 0.0, 1.0e3, "pressure (MPa)");
    return units::forceN(pressureMpa, totalPistonAreaMm2());
}

double MsamModel::volumeMlForStrain(double strain) const
{
    requireIn(strain, 0.0, maxStrain(), "strain");
    return m_p.fluidMlAtRatedStrain * strain / m_p.ratedStrain;
}

double MsamModel::totalVolumeMlForStrain(double strain) const
{
    return m_p.muscleCount * volumeMlForStrain(strain);
}

double MsamModel::strokeMmForVolume(double volumeMlPerSyringe) const
{
    requireIn(volumeMlPerSyringe, 0.0, volumeMlForStrain(maxStrain()), "volume per syringe (ml)");
    return volumeMlPerSyringe * units::kMm3PerMl / m_p.pistonAreaMm2;
}

double MsamModel::strokeMmForStrain(double strain) const
{
    return strokeMmForVolume(volumeMlForStrain(strain));
}

double MsamModel::strainForStrokeMm(double strokeMm) const
{
    const double maxStrokeMm = strokeMmForStrain(maxStrain());
    requireIn(strokeMm, 0.0, maxStrokeMm, "stroke (mm)");
    return strokeMm / maxStrokeMm * maxStrain();
}

double MsamModel::elongationMmForStrain(double strain) const
{
    requireIn(strain, 0.0, maxStrain(), "strain");
    return strain * m_p.initialLengthMm;
}

double MsamModel::strainForElongationMm(double elongationMm) const
{
    requireIn(elongationMm, 0.0, m_p.maxElongationMm, "elongation (mm)");
    return elongationMm / m_p.initialLengthMm;
}

} // namespace sare::model
