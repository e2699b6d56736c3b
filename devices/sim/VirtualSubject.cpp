#include "devices/sim/VirtualSubject.h"

#include "core/model/Anthropometrics.h"
#include "core/model/Units.h"

#include <algorithm>
#include <stdexcept>

namespace sare::sim {

namespace {
model::TwoLinkBody bodyOf(const SubjectProfile &profile)
{
    return model::Anthropometrics(profile.bodyMassKg, profile.heightM).twoLinkBody();
}
} // namespace

VirtualSubject::VirtualSubject(const VirtualSubjectConfig &config)
    : m_config(config), m_trajectory(config.lifts, config.profile.seed),
      m_body(bodyOf(config.profile), config.body), m_msam(config.msam), m_spine(config.spine)
{
    if (config.handLoadKg < 0)
        throw std::invalid_argument("VirtualSubject: handLoadKg must not be negative");
    if (!(config.maxLesForceN > 0))
        throw std::invalid_argument("VirtualSubject: maxLesForceN must be positive");
    if (config.baselineActivation < 0 || config.baselineActivation >= 1)
        throw std::invalid_argument("VirtualSubject: baselineActivation must be in [0, 1)");
}

double VirtualSubject::assistForceN(double backElongationMm, double freeElongationMm) const
{
    const double limit = m_msam.maxElongationMm();
    const double xb = std::clamp(backElongationMm, 0.0, limit);
    const double xf = std::clamp(freeElongationMm, 0.0, limit);
    if (xf >= xb)
        return 0.0;
    return std::max(0.0, m_msam.forceTotalN(xb) - m_msam.forceTotalN(xf));
}

SubjectSample VirtualSubject::sample(double timeS, double actuatorStrokeMm) const
{
    using namespace model::units;
    SubjectSample s;
    s.timeS = timeS;
    s.joints = m_trajectory.at(timeS);
    s.lumbarFlexionDeg = radiansToDegrees(s.joints.lumbarRad);
    s.strainPct = std::clamp(m_spine.strainPctForFlexionDeg(s.lumbarFlexionDeg), 0.0, m_config.maxStrainPct);

    const double maxStrain = m_msam.maxStrain();
    s.backElongationMm = m_msam.elongationMmForStrain(std::min(pctToFraction(s.strainPct), maxStrain));
    const double maxStroke = m_msam.strokeMmForStrain(maxStrain);
    const double stroke = std::clamp(actuatorStrokeMm, 0.0, maxStroke);
    s.freeElongationMm = m_msam.elongationMmForStrain(m_msam.strainForStrokeMm(stroke));
    s.assistForceN = m_config.msamCoupled ? assistForceN(s.backElongationMm, s.freeElongationMm) : 0.0;
    s.assistTorqueNm = m_body.assistTorqueNm(s.assistForceN);

    const Eigen::Vector2d q(s.joints.hipRad, s.joints.lumbarRad);
    const Eigen::Vector2d qd(s.joints.hipRadPerS, s.joints.lumbarRadPerS);
    const Eigen::Vector2d qdd(s.joints.hipRadPerS2, s.joints.lumbarRadPerS2);
    const Eigen::Vector2d unassisted = m_body.inverseDynamics(q, qd, qdd, {m_config.handLoadKg, 0.0});
    const Eigen::Vector2d assisted =
        m_body.inverseDynamics(q, qd, qdd, {m_config.handLoadKg, s.assistForceN});
    s.hipTorqueNm = assisted[0];
    s.lumbarTorqueNm = assisted[1];
    s.lesForceDemandN = m_body.lesForceN(unassisted[1]);
    s.lesForceN = m_body.lesForceN(assisted[1], s.assistForceN);
    s.activation = std::clamp(m_config.baselineActivation + s.lesForceN / m_config.maxLesForceN, 0.0, 1.0);
    return s;
}

} // namespace sare::sim
