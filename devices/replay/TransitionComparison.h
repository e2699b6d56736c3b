#pragma once
// Whether a replay reproduced a recording (docs/replay.md, "Validation"): each recorded change
// of controller state is paired with the replay's same change (from and to) nearest in time,
// in order; it is reproduced when every pair lies within the tolerance (one frame period for
// an EDF+'s state channel) and the replay made no change the recording lacks.

#include "devices/replay/RecordedSession.h"

#include <optional>
#include <vector>

namespace sare::replay {

struct TransitionPair {
    RecordedStateChange recorded;
    std::optional<RecordedStateChange> replayed; // none: the replay never made this change
    double offsetMs = 0.0;                       // replayed - recorded
    bool within = false;
};

struct TransitionComparison {
    std::vector<TransitionPair> pairs;
    std::vector<RecordedStateChange> extra; // replayed changes the recording lacks
    double toleranceMs = 0.0;
    double maxOffsetMs = 0.0; // largest |offset| among the pairs found
    bool reproduced() const;
};

TransitionComparison compareTransitions(const std::vector<RecordedStateChange> &recorded,
                                        const std::vector<RecordedStateChange> &replayed, double toleranceS);

struct ReplayResult;

// The recording's own check: its states against the replay's, at the tolerance its kind allows
// (one SKS sample for an EDF+, one heartbeat period for a frame log), leaving out the first
// re-pressurisation of a recording that starts mid-arm (RecordedSession::armedAtStart).
TransitionComparison compareWithRecording(const RecordedSession &session, const ReplayResult &replayed);

// A frame log's commands against the replay's at the same instants (the log's 0x100 frames, at
// the recorded SKS sample that each answered): how many are identical in mode, target and speed
// limit as the frame carries them, and the first that is not.
struct CommandComparison {
    std::size_t compared = 0;
    std::size_t identical = 0;
    std::optional<control::TimeUs> firstDifferenceUs;
};
CommandComparison compareCommands(const std::vector<RecordedCommand> &recorded,
                                  const std::vector<RecordedCommand> &replayed);

// A frame log's states are the heartbeat's coarse host states (RecordedSession::statesExact):
// the replay's changes seen the same way, repeats merged.
std::vector<RecordedStateChange> asHeartbeatStates(const std::vector<RecordedStateChange> &changes);

} // namespace sare::replay
