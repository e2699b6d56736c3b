#pragma once
// The lifts of a replay (SessionReplay.h): cut from the recorded strain with the trial's own
// rule (trial::LiftCounter, default thresholds), so every parameter set is judged over the same
// lifts, and what the replayed controller did within each.

#include "devices/replay/SessionReplay.h"

#include <vector>

namespace sare::replay {

// The replay at one SKS sample.
struct FineSample {
    double timeS = 0.0;
    double strainPct = 0.0; // from the recorded pressure, the recording's calibration
    double strokeMm = 0.0;
    double msamForceN = 0.0;
    control::ControllerState state = control::ControllerState::Disarmed;
};

std::vector<RecordedStateChange> stateChangesOf(const std::vector<FineSample> &fine);

// Each lift's span runs from halfway since the previous lift's end to halfway to the next
// lift's start, so an activation before the strain leaves the lower threshold (a high
// activation pressure) or a release after it is back under it still belongs to its lift.
std::vector<ReplayLift> liftsOf(const std::vector<FineSample> &fine);

} // namespace sare::replay
