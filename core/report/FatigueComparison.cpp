#include "core/report/FatigueComparison.h"

#include "core/report/TrialResult.h"

#include <tuple>

namespace sare::report {

namespace {

using SlopeOf = const std::optional<emg::LinearFit> &(*)(const emg::FatigueTrend &);

// Why a run gives no slope, for the comparison's "missing" list.
QString absence(const ScenarioResult *run)
{
    if (!run)
        return QStringLiteral("no run");
    if (!run->error.isEmpty())
        return run->error;
    if (!run->fatigue)
        return QStringLiteral("no spectral indices (made without the spectral stage)");
    return QString::fromStdString(run->fatigue->slopeAbsence());
}

void finish(SlopeComparison &c, double level)
{
    if (!c.assisted.empty()) {
        c.assistedSummary = emg::summarise(c.assisted, level);
        c.unassistedSummary = emg::summarise(c.unassisted, level);
    }
    if (c.assisted.size() >= 2)
        c.test = emg::pairedTTest(c.assisted, c.unassisted);
    else
        c.testUnavailable = QStringLiteral("%1 subject%2 with both slopes; a paired test needs 2")
                                .arg(c.assisted.size())
                                .arg(c.assisted.size() == 1 ? "" : "s");
}

} // namespace

std::optional<FatigueComparison> fatigueComparisonOf(std::span<const SubjectResult> subjects,
                                                     trial::TrialScenario assisted,
                                                     trial::TrialScenario unassisted, double confidenceLevel)
{
    FatigueComparison out;
    bool anyTrend = false;
    const auto mdf = [](const emg::FatigueTrend &t) -> const std::optional<emg::LinearFit> & {
        return t.mdf.perLift;
    };
    const auto mnf = [](const emg::FatigueTrend &t) -> const std::optional<emg::LinearFit> & {
        return t.mnf.perLift;
    };
    for (const SubjectResult &s : subjects) {
        if (!s.inGroup)
            continue;
        const ScenarioResult *a = findScenario(s, assisted);
        const ScenarioResult *u = findScenario(s, unassisted);
        anyTrend = anyTrend || (a && a->fatigue) || (u && u->fatigue);
        const auto add = [&](SlopeComparison &c, SlopeOf slope) {
            const bool hasA = a && a->fatigue && slope(*a->fatigue);
            const bool hasU = u && u->fatigue && slope(*u->fatigue);
            if (hasA && hasU) {
                c.subjects.push_back(s.subject);
                c.assisted.push_back(slope(*a->fatigue)->slope);
                c.unassisted.push_back(slope(*u->fatigue)->slope);
                return;
            }
            for (const auto &[has, run, scenario] :
                 {std::tuple{hasA, a, assisted}, std::tuple{hasU, u, unassisted}})
                if (!has)
                    c.missing << QStringLiteral("%1: %2: %3")
                                     .arg(s.subject, trial::scenarioName(scenario), absence(run));
        };
        add(out.mdf, mdf);
        add(out.mnf, mnf);
    }
    if (!anyTrend)
        return std::nullopt;
    finish(out.mdf, confidenceLevel);
    finish(out.mnf, confidenceLevel);
    return out;
}

} // namespace sare::report
