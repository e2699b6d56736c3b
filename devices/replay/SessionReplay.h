#pragma once
// What-if replay of a recorded session (docs/replay.md): the recorded SKS pressure, at its
// recorded times, drives an AssistController with the given parameters, the operator's
// recorded actions are re-enacted at their times, and the simulated actuator node (the
// simulator's own, eq. 3) follows the controller's commands, so the stroke, and from it the
// MSAM force (eq. 2), are what these parameters would have done. Pure computation: no bus, no
// thread; a 10-minute session replays in well under a second.

#include "core/control/ControllerSettings.h"
#include "core/control/ControllerState.h"
#include "devices/replay/RecordedSession.h"

#include <optional>
#include <vector>

namespace sare::replay {

class LesForceEstimate;

struct ReplayOptions {
    // Apply the recording's own parameter changes at their times (true for a replay with the
    // recorded parameters; a what-if holds the given set throughout).
    bool applyRecordedChanges = false;
    int msamMuscles = 5;                       // the paper's five in parallel
    control::TimeUs traceDecimationUs = 10000; // stroke/force trace for plots: one point per 10 ms
    // With a subject model: each lift's LES force (eq. 1) with the replayed MSAM force and without.
    const LesForceEstimate *les = nullptr;
    bool msamWorn = true; // false for an unassisted run: no MSAM on the back, no force
};

// A lift's LES force by eq. 1 (LesForceEstimate.h).
struct LiftLesForce {
    double peakN = 0.0;           // with the MSAM force the replay predicts
    double impulseNs = 0.0;       // ∫ LES force dt over the lift
    double peakUnassistedN = 0.0; // the same lift without the suit
    double impulseUnassistedNs = 0.0;
};

struct ReplayTracePoint {
    double timeS = 0.0;
    double pressureKpa = 0.0;
    double strokeMm = 0.0;
    double msamForceN = 0.0; // eq. 2 at the MSAM's elongation for this stroke and the back's strain
    control::ControllerState state = control::ControllerState::Disarmed;
};

// One lift of the recording: cut from the recorded strain alone (trial::LiftCounter's rule),
// so two parameter sets are compared over the same lifts.
struct ReplayLift {
    int index = 0; // 1-based
    double startS = 0.0, endS = 0.0;
    double peakStrainPct = 0.0;
    std::optional<double> activationS; // first entry into Assisting (or Following) within the lift
    std::optional<double> releaseS;    // last exit from Assisting within the lift
    double assistingS = 0.0;           // time in Assisting within the lift
    double minStrokeMm = 0.0;          // stroke reached (release strategy: lower = more released)
    double peakMsamForceN = 0.0;       // eq. 2
    double meanMsamForceN = 0.0;       // over the lift
    std::optional<LiftLesForce> les;   // with ReplayOptions::les
};

struct ReplayResult {
    control::ControllerSettings settings;              // what was replayed
    std::vector<control::StateTransition> transitions; // the controller's, with reasons and faults
    // The same as a recording's state channel shows them: at the first SKS sample in the new state.
    std::vector<RecordedStateChange> stateChanges;
    std::vector<ReplayTracePoint> trace;
    std::vector<ReplayLift> lifts;
    std::vector<RecordedCommand> commands; // every command sent, as encoded (0.01 mm, 0.01 mm/s)
    double durationS = 0.0;
    QStringList notes; // operator actions the controller refused, faults it raised, ...
};

// Throws control::ParameterError when settings are invalid (the caller validates first).
ReplayResult replaySession(const RecordedSession &session, const control::ControllerSettings &settings,
                           const ReplayOptions &options = {});

} // namespace sare::replay
