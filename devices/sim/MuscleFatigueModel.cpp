#include "devices/sim/MuscleFatigueModel.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sare::sim {

void MuscleFatigueParameters::validate() const
{
    if (!(referenceActivation > 0.0 && referenceActivation <= 1.0))
        throw std::invalid_argument("MuscleFatigueParameters: referenceActivation must be in (0, 1]");
    if (!(referenceDurationS > 0.0 && std::isfinite(referenceDurationS)))
        throw std::invalid_argument("MuscleFatigueParameters: referenceDurationS must be positive");
    if (!(recoveryHalfTimeS > 0.0 && std::isfinite(recoveryHalfTimeS)))
        throw std::invalid_argument("MuscleFatigueParameters: recoveryHalfTimeS must be positive");
    if (!(referenceSlopePerS > 0.0 && referenceSlopePerS * referenceDurationS < 1.0))
        throw std::invalid_argument(
            "MuscleFatigueParameters: referenceSlopePerS must be positive and below 1 / referenceDurationS");
}

double MuscleFatigueModel::sustainedSlopePerS(double declinePerS, double recoveryTauS, double activation,
                                              double durationS)
{
    // S(t) = S_inf + (1 - S_inf) e^{-lambda t}; slope = 12 / T^3 * integral_0^T (t - T/2) S(t) dt.
    const double lambda = declinePerS * activation + 1.0 / recoveryTauS;
    const double sInf = (1.0 / recoveryTauS) / lambda;
    const double t = durationS;
    const double decay = std::exp(-lambda * t);
    const double centred =
        (1.0 - decay * (1.0 + lambda * t)) / (lambda * lambda) - 0.5 * t * (1.0 - decay) / lambda;
    return 12.0 / (t * t * t) * (1.0 - sInf) * centred;
}

MuscleFatigueModel::MuscleFatigueModel(const MuscleFatigueParameters &parameters) : m_parameters(parameters)
{
    parameters.validate();
    m_recoveryTauS = parameters.recoveryHalfTimeS / std::numbers::ln2;
    // k such that the source's protocol gives the source's slope: widen [low, high] by doubling
    // until the slope reaches the target (more decline, steeper slope, for any k that gets there
    // first), then bisect.
    const double target = -parameters.referenceSlopePerS;
    const auto slope = [&](double k) {
        return sustainedSlopePerS(k, m_recoveryTauS, parameters.referenceActivation,
                                  parameters.referenceDurationS);
    };
    double low = 0.0;
    double high = parameters.referenceSlopePerS / parameters.referenceActivation;
    for (int i = 0; i < 60 && slope(high) > target; ++i) {
        low = high;
        high *= 2.0;
    }
    if (slope(high) > target)
        throw std::invalid_argument("MuscleFatigueParameters: no decline rate gives referenceSlopePerS");
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (low + high);
        (slope(mid) > target ? low : high) = mid;
    }
    m_declinePerS = 0.5 * (low + high);
}

void MuscleFatigueModel::advance(double activation, double dtS)
{
    if (!(dtS > 0.0))
        return;
    const double a = std::clamp(activation, 0.0, 1.0);
    const double lambda = m_declinePerS * a + 1.0 / m_recoveryTauS;
    const double sInf = (1.0 / m_recoveryTauS) / lambda;
    m_ratio = sInf + (m_ratio - sInf) * std::exp(-lambda * dtS);
}

} // namespace sare::sim
