#include "core/emg/Efficiency.h"

#include <cmath>
#include <stdexcept>

namespace sare::emg {

double efficiency(double assisted, double unassisted, const std::string &what)
{
    if (!std::isfinite(unassisted) || unassisted <= 0)
        throw std::invalid_argument("efficiency of " + what + ": the unassisted value must be > 0, got " +
                                    std::to_string(unassisted));
    if (!std::isfinite(assisted) || assisted < 0)
        throw std::invalid_argument("efficiency of " + what + ": the assisted value must be >= 0, got " +
                                    std::to_string(assisted));
    return 1.0 - assisted / unassisted; // eq. 9
}

EfficiencyPair efficiencyOf(const AssistComparison &comparison, const std::string &condition)
{
    const std::string suffix = condition.empty() ? std::string() : " (" + condition + ")";
    return {efficiency(comparison.assisted().peak, comparison.unassisted().peak, "peak" + suffix),
            efficiency(comparison.assisted().iemg, comparison.unassisted().iemg, "iEMG" + suffix)};
}

SubjectEfficiency subjectEfficiency(const AssistComparison &unloaded, const AssistComparison &loaded)
{
    if (unloaded.method() != loaded.method() || unloaded.reference() != loaded.reference())
        throw std::invalid_argument("subject efficiency: the loaded and unloaded comparisons use different "
                                    "amplitude normalisations; one subject must share one reference");
    return {efficiencyOf(loaded, "loaded"), efficiencyOf(unloaded, "unloaded")};
}

} // namespace sare::emg
