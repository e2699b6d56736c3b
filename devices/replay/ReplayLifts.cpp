#include "devices/replay/ReplayLifts.h"

#include "core/trial/LiftCounter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sare::replay {

using control::ControllerState;

std::vector<RecordedStateChange> stateChangesOf(const std::vector<FineSample> &fine)
{
    std::vector<RecordedStateChange> changes;
    for (std::size_t k = 1; k < fine.size(); ++k)
        if (fine[k].state != fine[k - 1].state)
            changes.push_back(
                {control::TimeUs(std::llround(fine[k].timeS * 1e6)), fine[k - 1].state, fine[k].state});
    return changes;
}

namespace {

bool assisting(ControllerState s)
{
    return s == ControllerState::Assisting || s == ControllerState::Following;
}

void measure(const std::vector<FineSample> &fine, double fromS, double toS, ReplayLift &lift)
{
    const auto begin = std::lower_bound(fine.begin(), fine.end(), fromS,
                                        [](const FineSample &f, double t) { return f.timeS < t; });
    double forceSum = 0.0;
    std::size_t n = 0;
    lift.minStrokeMm = std::numeric_limits<double>::infinity();
    bool was = begin != fine.begin() && assisting(std::prev(begin)->state);
    for (auto it = begin; it != fine.end() && it->timeS < toS; ++it) {
        const bool is = assisting(it->state);
        if (is && !was && !lift.activationS)
            lift.activationS = it->timeS;
        if (!is && was)
            lift.releaseS = it->timeS;
        if (is && std::next(it) != fine.end())
            lift.assistingS += std::next(it)->timeS - it->timeS;
        was = is;
        lift.minStrokeMm = std::min(lift.minStrokeMm, it->strokeMm);
        lift.peakMsamForceN = std::max(lift.peakMsamForceN, it->msamForceN);
        forceSum += it->msamForceN;
        ++n;
    }
    if (was && lift.activationS)
        lift.releaseS.reset(); // still assisting at the span's end: released in the next one
    lift.meanMsamForceN = n ? forceSum / double(n) : 0.0;
    if (!std::isfinite(lift.minStrokeMm))
        lift.minStrokeMm = 0.0;
}

} // namespace

std::vector<ReplayLift> liftsOf(const std::vector<FineSample> &fine)
{
    trial::LiftCounter counter(trial::LiftDetection{});
    std::vector<trial::DetectedLift> detected;
    for (const FineSample &f : fine)
        if (const std::optional<trial::DetectedLift> lift = counter.update(f.timeS, f.strainPct))
            detected.push_back(*lift);
    std::vector<ReplayLift> lifts;
    if (fine.empty())
        return lifts;
    for (std::size_t i = 0; i < detected.size(); ++i) {
        ReplayLift lift;
        lift.index = int(i) + 1;
        lift.startS = detected[i].startS;
        lift.endS = detected[i].endS;
        lift.peakStrainPct = detected[i].peakStrainPct;
        const double from = i == 0 ? fine.front().timeS : (detected[i - 1].endS + lift.startS) / 2.0;
        // The last lift's span ends as far after it as it began before (1 s for a lone lift): a
        // lift the recording cut short after it is not this one's.
        const double to = i + 1 < detected.size() ? (lift.endS + detected[i + 1].startS) / 2.0
                                                  : std::min(fine.back().timeS + 1e-9,
                                                             lift.endS + (i == 0 ? 1.0 : lift.startS - from));
        measure(fine, from, to, lift);
        lifts.push_back(lift);
    }
    return lifts;
}

} // namespace sare::replay
