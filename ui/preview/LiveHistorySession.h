#pragma once
// The what-if preview's recording on the Thresholds screen (docs/replay.md): the GUI's live
// history as a replay::RecordedSession, cut to the last N lifts so a 15-minute history does not
// cost a 15-minute replay at every keystroke. Lifts are found on the history's strain with the
// trials' rule (trial::LiftCounter), the window widened until it holds N of them. The cut starts
// where the worker stood most upright (highest pressure) between the lift before and the first
// lift shown, at most kLeadInS before it: the replayed controller is armed there (an arm the
// controller refuses unless the pressure is above its release threshold) and ready for the lift.

#include "devices/LiveSignalBuffer.h"
#include "devices/replay/RecordedSession.h"

#include <span>

namespace sare::ui {

class LiveHistory;

struct LiveHistoryCut {
    replay::RecordedSession session; // times from the cut's start
    double offsetS = 0.0;            // history time of the session's zero
    int liftsFound = 0;              // complete lifts in the cut (at most the N asked for, + 1)
    double lastLiftEndS = 0.0;       // history time; 0 without lifts
};

class LiveHistorySession {
public:
    static constexpr double kLeadInS = 6.0;   // arming passes through Repressurising (1.4 s)
    static constexpr double kArmDelayS = 0.2; // the re-enacted arm after the first samples: it needs them

    // The last `lifts` lifts of the history, with the parameters the controller holds.
    static LiveHistoryCut lastLifts(const LiveHistory &history, const control::ParameterValues &active,
                                    int lifts);
    // The same from the history's channels (tests feed them directly).
    static LiveHistoryCut lastLifts(std::span<const devices::LiveSample> pressure,
                                    std::span<const devices::LiveSample> state,
                                    std::span<const devices::LiveSample> strain,
                                    const control::ParameterValues &active, int lifts);
};

} // namespace sare::ui
