#include "devices/replay/TransitionComparison.h"

#include "devices/replay/SessionReplay.h"

#include <algorithm>

#include <cmath>
#include <cstdlib>

namespace sare::replay {

using control::ControllerState;

namespace {

constexpr control::TimeUs kSearchUs = 2000000; // a pair further apart than 2 s is no pair

// Heartbeat host state (ControlLoop's mapping) as its representative controller state.
ControllerState coarse(ControllerState s)
{
    switch (s) {
    case ControllerState::Disarmed:
    case ControllerState::Armed:
    case ControllerState::Fault:
    case ControllerState::EStop: return s;
    default: return ControllerState::Assisting;
    }
}

} // namespace

bool TransitionComparison::reproduced() const
{
    if (!extra.empty())
        return false;
    for (const TransitionPair &p : pairs)
        if (!p.within)
            return false;
    return true;
}

TransitionComparison compareTransitions(const std::vector<RecordedStateChange> &recorded,
                                        const std::vector<RecordedStateChange> &replayed, double toleranceS)
{
    TransitionComparison c;
    c.toleranceMs = toleranceS * 1000.0;
    std::vector<bool> used(replayed.size(), false);
    std::size_t from = 0; // pairs keep their order: search after the last one paired
    for (const RecordedStateChange &r : recorded) {
        TransitionPair pair;
        pair.recorded = r;
        std::size_t best = replayed.size();
        for (std::size_t i = from; i < replayed.size(); ++i) {
            const RecordedStateChange &x = replayed[i];
            if (x.timeUs > r.timeUs + kSearchUs)
                break;
            if (used[i] || x.from != r.from || x.to != r.to || x.timeUs < r.timeUs - kSearchUs)
                continue;
            if (best == replayed.size() ||
                std::llabs(x.timeUs - r.timeUs) < std::llabs(replayed[best].timeUs - r.timeUs))
                best = i;
        }
        if (best < replayed.size()) {
            used[best] = true;
            from = best + 1;
            pair.replayed = replayed[best];
            pair.offsetMs = double(replayed[best].timeUs - r.timeUs) / 1000.0;
            pair.within = std::abs(pair.offsetMs) <= c.toleranceMs + 1e-9;
            c.maxOffsetMs = std::max(c.maxOffsetMs, std::abs(pair.offsetMs));
        }
        c.pairs.push_back(pair);
    }
    for (std::size_t i = 0; i < replayed.size(); ++i)
        if (!used[i])
            c.extra.push_back(replayed[i]);
    return c;
}

TransitionComparison compareWithRecording(const RecordedSession &session, const ReplayResult &replayed)
{
    std::vector<RecordedStateChange> recorded = session.states;
    std::vector<RecordedStateChange> replay =
        session.statesExact ? replayed.stateChanges : asHeartbeatStates(replayed.stateChanges);
    if (session.armedAtStart) {
        const auto firstArmed = [](const std::vector<RecordedStateChange> &v) {
            const auto it = std::find_if(v.begin(), v.end(), [](const RecordedStateChange &c) {
                return c.to == ControllerState::Armed;
            });
            return it == v.end() ? control::TimeUs(-1) : it->timeUs;
        };
        const control::TimeUs cut = std::max(firstArmed(recorded), firstArmed(replay));
        const auto before = [cut](const RecordedStateChange &c) { return c.timeUs <= cut; };
        recorded.erase(std::remove_if(recorded.begin(), recorded.end(), before), recorded.end());
        replay.erase(std::remove_if(replay.begin(), replay.end(), before), replay.end());
    }
    const double tolerance = session.statesExact ? session.framePeriodS : 0.1 + session.framePeriodS;
    return compareTransitions(recorded, replay, tolerance);
}

CommandComparison compareCommands(const std::vector<RecordedCommand> &recorded,
                                  const std::vector<RecordedCommand> &replayed)
{
    CommandComparison c;
    std::size_t j = 0;
    for (const RecordedCommand &r : recorded) {
        while (j < replayed.size() && replayed[j].timeUs < r.timeUs)
            ++j;
        if (j == replayed.size())
            break;
        if (replayed[j].timeUs != r.timeUs)
            continue; // the replay sent nothing at this instant: not a pair
        ++c.compared;
        const control::ActuatorCommand &a = r.command, &b = replayed[j].command;
        const bool same = a.mode == b.mode && std::abs(a.targetStrokeMm - b.targetStrokeMm) < 0.005 &&
                          std::abs(a.speedLimitMmPerS - b.speedLimitMmPerS) < 0.005;
        if (same)
            ++c.identical;
        else if (!c.firstDifferenceUs)
            c.firstDifferenceUs = r.timeUs;
        ++j;
    }
    return c;
}

std::vector<RecordedStateChange> asHeartbeatStates(const std::vector<RecordedStateChange> &changes)
{
    std::vector<RecordedStateChange> out;
    for (const RecordedStateChange &c : changes) {
        const ControllerState from = out.empty() ? coarse(c.from) : out.back().to;
        const ControllerState to = coarse(c.to);
        if (from != to)
            out.push_back({c.timeUs, from, to});
    }
    return out;
}

} // namespace sare::replay
