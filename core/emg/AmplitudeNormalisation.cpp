#include "core/emg/AmplitudeNormalisation.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sare::emg {

QString normalisationMethodName(NormalisationMethod method)
{
    return method == NormalisationMethod::Mvc ? QStringLiteral("mvc") : QStringLiteral("none");
}

SubjectNormalisation SubjectNormalisation::none()
{
    return {NormalisationMethod::None, 1.0};
}

SubjectNormalisation SubjectNormalisation::mvc(double referenceValue)
{
    if (!std::isfinite(referenceValue) || referenceValue <= 0)
        throw std::invalid_argument("amplitude normalisation: the MVC reference must be > 0, got " +
                                    std::to_string(referenceValue));
    return {NormalisationMethod::Mvc, referenceValue};
}

std::vector<double> SubjectNormalisation::apply(std::span<const double> samples) const
{
    std::vector<double> out(samples.begin(), samples.end());
    for (double &v : out)
        v /= m_reference;
    return out;
}

AssistComparison SubjectNormalisation::compare(const TrialAmplitude &assisted,
                                               const TrialAmplitude &unassisted) const
{
    return {apply(assisted), apply(unassisted), m_method, m_reference};
}

} // namespace sare::emg
