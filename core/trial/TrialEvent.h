#pragma once
// What a TrialRunner step hands back: actions the caller must carry out on the
// suit session (arm or disarm assistance, start or stop a recording, write an
// annotation) and events for the operator's screen (phase changes, lift cues,
// counted lifts). In the order they happened.

#include "core/trial/TrialScenario.h"

#include <QString>

#include <optional>

namespace sare::trial {

enum class TrialPhase {
    Prepare,
    Relaxation,
    Baseline,
    Instructions,
    Countdown,
    Lifting,
    Rest,
    Finished,
    Aborted
};
QString trialPhaseName(TrialPhase phase); // "prepare", "relaxation", ...

enum class TrialEventKind {
    // Actions for the caller
    ArmAssistance,
    DisarmAssistance,
    StartRecording, // text: recording name
    StopRecording,
    Annotate, // text: annotation
    // Events for the operator
    PhaseChanged,
    Cue,             // lift: cue number within the run (1-based); a visual pulse, a sound where audio exists
    LiftCounted,     // lift: index; text: "valid/target"
    LiftInvalidated, // lift: index; text: reason
    Paused,
    Resumed,
    BaselineRefused, // text: why (the Fitting screen's words); the baseline is recorded again
};
QString trialEventKindName(TrialEventKind kind);
bool isAction(TrialEventKind kind);

struct TrialEvent {
    TrialEventKind kind = TrialEventKind::PhaseChanged;
    double timeS = 0.0;
    TrialPhase phase = TrialPhase::Prepare; // phase after the event
    std::optional<TrialScenario> scenario;
    int lift = 0;
    QString text;
};

} // namespace sare::trial
