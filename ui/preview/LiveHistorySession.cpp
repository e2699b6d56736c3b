#include "ui/preview/LiveHistorySession.h"

#include "core/trial/LiftCounter.h"
#include "ui/LiveHistory.h"

#include <QObject>
#include <algorithm>
#include <cmath>
#include <vector>

namespace sare::ui {

namespace {

using devices::LiveSample;

std::span<const LiveSample> from(std::span<const LiveSample> s, double t0S)
{
    const auto lo =
        std::lower_bound(s.begin(), s.end(), t0S, [](const LiveSample &a, double t) { return a.timeS < t; });
    return s.subspan(std::size_t(lo - s.begin()));
}

// Starts and ends of the lifts completed in the newest part of the strain: a window from the newest
// sample back, doubled until it holds `wanted` lifts or the whole history.
std::vector<trial::DetectedLift> newestLifts(std::span<const LiveSample> strain, int wanted)
{
    std::vector<trial::DetectedLift> lifts;
    if (strain.empty())
        return lifts;
    const double newest = strain.back().timeS;
    for (double windowS = 15.0 * wanted + 10.0;; windowS *= 2.0) {
        lifts.clear();
        trial::LiftCounter counter{trial::LiftDetection{}};
        for (const LiveSample &s : from(strain, newest - windowS))
            if (const auto lift = counter.update(s.timeS, s.value))
                lifts.push_back(*lift);
        if (int(lifts.size()) >= wanted || newest - windowS <= strain.front().timeS)
            return lifts;
    }
}

control::TimeUs usAfter(double timeS, double zeroS)
{
    return control::TimeUs(std::llround((timeS - zeroS) * 1e6));
}

} // namespace

LiveHistoryCut LiveHistorySession::lastLifts(const LiveHistory &history,
                                             const control::ParameterValues &active, int lifts)
{
    return lastLifts(history.all(LiveChannel::PressureKpa), history.all(LiveChannel::ControllerState),
                     history.all(LiveChannel::StrainPct), active, lifts);
}

LiveHistoryCut LiveHistorySession::lastLifts(std::span<const LiveSample> pressure,
                                             std::span<const LiveSample> state,
                                             std::span<const LiveSample> strain,
                                             const control::ParameterValues &active, int lifts)
{
    LiveHistoryCut cut;
    const std::vector<trial::DetectedLift> found = newestLifts(strain, std::max(1, lifts));
    if (found.empty() || pressure.empty())
        return cut;
    cut.liftsFound = int(found.size());
    cut.lastLiftEndS = found.back().endS;
    const std::size_t first = found.size() > std::size_t(lifts) ? found.size() - std::size_t(lifts) : 0;
    const double searchFrom =
        std::max(first > 0 ? found[first - 1].endS : pressure.front().timeS, found[first].startS - kLeadInS);
    cut.offsetS = std::max(pressure.front().timeS, searchFrom);
    double highest = -1.0;
    for (const LiveSample &x : from(pressure, searchFrom)) {
        if (x.timeS >= found[first].startS)
            break;
        if (x.value > highest) {
            highest = x.value;
            cut.offsetS = x.timeS;
        }
    }

    replay::RecordedSession &s = cut.session;
    s.path = QObject::tr("live history");
    s.kind = QStringLiteral("live history");
    s.parameters = active;
    s.parametersSource = QObject::tr("the controller's active settings");
    const std::span<const LiveSample> p = from(pressure, cut.offsetS);
    s.pressure.reserve(p.size());
    for (const LiveSample &x : p)
        if (std::isfinite(x.value))
            s.pressure.push_back({usAfter(x.timeS, cut.offsetS), x.value});
    if (p.size() > 1)
        s.framePeriodS = (p.back().timeS - p.front().timeS) / double(p.size() - 1);

    // The state at the cut is reached by an arm just after its zero (Disarmed -> state), so the
    // replayed controller starts where the recorded one was; each later change of the channel follows.
    const std::span<const LiveSample> st = from(state, cut.offsetS);
    auto previous = control::ControllerState::Disarmed;
    for (const LiveSample &x : st) {
        const long number = std::isfinite(x.value) ? std::lround(x.value) : -1;
        if (number < 0 || number >= control::kControllerStateCount)
            continue; // not a state: nothing to re-enact
        const auto now = control::ControllerState(number);
        if (now == previous)
            continue;
        const double at = s.states.empty() ? std::max(x.timeS, cut.offsetS + kArmDelayS) : x.timeS;
        s.states.push_back({usAfter(at, cut.offsetS), previous, now});
        previous = now;
    }
    s.statesExact = true;
    s.actions = replay::operatorActionsOf(s.states, false);
    s.notes << QObject::tr("a sham arm reads as Armed in the live history and is replayed as an arm");
    return cut;
}

} // namespace sare::ui
