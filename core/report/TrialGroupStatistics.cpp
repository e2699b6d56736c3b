#include "core/report/TrialGroupStatistics.h"

#include <stdexcept>

namespace sare::report {

namespace {

using trial::TrialScenario;

// The subject's one scale, as the builder made it (a reference of 1 without normalisation).
emg::SubjectNormalisation scaleOf(const SubjectResult &s, emg::NormalisationMethod normalisation)
{
    return normalisation == emg::NormalisationMethod::None
               ? emg::SubjectNormalisation::none()
               : emg::SubjectNormalisation::mvc(s.normalisationReference);
}

// The assisted against the unassisted run of one load condition, from their mean amplitudes.
emg::AssistComparison comparisonOf(const SubjectResult &s, const emg::SubjectNormalisation &norm,
                                   TrialScenario assisted, TrialScenario unassisted)
{
    const ScenarioResult *a = findScenario(s, assisted);
    const ScenarioResult *u = findScenario(s, unassisted);
    if (!a || !u || !a->peak || !a->iemg || !u->peak || !u->iemg)
        throw std::invalid_argument("subject " + s.subject.toStdString() + " is in the group without both " +
                                    trial::scenarioName(assisted).toStdString() + " and " +
                                    trial::scenarioName(unassisted).toStdString() + " amplitudes");
    const double ref = norm.reference();
    return norm.compare({a->peak->mean * ref, a->iemg->mean * ref},
                        {u->peak->mean * ref, u->iemg->mean * ref});
}

std::optional<emg::GroupPhaseEfficiency> groupPhaseOf(const std::vector<emg::PhaseEfficiency> &subjects,
                                                      double confidenceLevel)
{
    if (subjects.empty())
        return std::nullopt;
    return emg::groupPhaseEfficiency(subjects, confidenceLevel);
}

} // namespace

std::optional<GroupResult> groupResultOf(std::span<const SubjectResult> subjects,
                                         emg::NormalisationMethod normalisation, double confidenceLevel)
{
    std::vector<emg::SubjectTrials> groupInput;
    std::vector<emg::PhaseEfficiency> phaseLoaded, phaseUnloaded;
    GroupResult group;
    for (const SubjectResult &s : subjects) {
        if (!s.inGroup)
            continue;
        const emg::SubjectNormalisation norm = scaleOf(s, normalisation);
        groupInput.push_back(
            {s.subject,
             comparisonOf(s, norm, TrialScenario::UnloadedAssisted, TrialScenario::UnloadedUnassisted),
             comparisonOf(s, norm, TrialScenario::LoadedAssisted, TrialScenario::LoadedUnassisted)});
        group.subjects.push_back(s.subject);
        if (s.phaseLoaded)
            phaseLoaded.push_back(*s.phaseLoaded);
        if (s.phaseUnloaded)
            phaseUnloaded.push_back(*s.phaseUnloaded);
    }
    if (groupInput.empty())
        return std::nullopt;
    const emg::GroupEfficiency g = emg::groupEfficiency(groupInput, confidenceLevel);
    group.peakLoaded = g.peakLoaded;
    group.peakUnloaded = g.peakUnloaded;
    group.iemgLoaded = g.iemgLoaded;
    group.iemgUnloaded = g.iemgUnloaded;
    group.phaseLoaded = groupPhaseOf(phaseLoaded, confidenceLevel);
    group.phaseUnloaded = groupPhaseOf(phaseUnloaded, confidenceLevel);
    group.fatigueLoaded = fatigueComparisonOf(subjects, TrialScenario::LoadedAssisted,
                                              TrialScenario::LoadedUnassisted, confidenceLevel);
    group.fatigueUnloaded = fatigueComparisonOf(subjects, TrialScenario::UnloadedAssisted,
                                                TrialScenario::UnloadedUnassisted, confidenceLevel);
    return group;
}

} // namespace sare::report
