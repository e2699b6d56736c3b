#include "core/trial/TrialEvent.h"

namespace sare::trial {

QString trialPhaseName(TrialPhase phase)
{
    switch (phase) {
    case TrialPhase::Prepare: return QStringLiteral("prepare");
    case TrialPhase::Relaxation: return QStringLiteral("relaxation");
    case TrialPhase::Baseline: return QStringLiteral("baseline");
    case TrialPhase::Instructions: return QStringLiteral("instructions");
    case TrialPhase::Countdown: return QStringLiteral("countdown");
    case TrialPhase::Lifting: return QStringLiteral("lifting");
    case TrialPhase::Rest: return QStringLiteral("rest");
    case TrialPhase::Finished: return QStringLiteral("finished");
    case TrialPhase::Aborted: return QStringLiteral("aborted");
    }
    return {};
}

QString trialEventKindName(TrialEventKind kind)
{
    switch (kind) {
    case TrialEventKind::ArmAssistance: return QStringLiteral("arm-assistance");
    case TrialEventKind::DisarmAssistance: return QStringLiteral("disarm-assistance");
    case TrialEventKind::StartRecording: return QStringLiteral("start-recording");
    case TrialEventKind::StopRecording: return QStringLiteral("stop-recording");
    case TrialEventKind::Annotate: return QStringLiteral("annotate");
    case TrialEventKind::PhaseChanged: return QStringLiteral("phase-changed");
    case TrialEventKind::Cue: return QStringLiteral("cue");
    case TrialEventKind::LiftCounted: return QStringLiteral("lift-counted");
    case TrialEventKind::LiftInvalidated: return QStringLiteral("lift-invalidated");
    case TrialEventKind::Paused: return QStringLiteral("paused");
    case TrialEventKind::Resumed: return QStringLiteral("resumed");
    case TrialEventKind::BaselineRefused: return QStringLiteral("baseline-refused");
    }
    return {};
}

bool isAction(TrialEventKind kind)
{
    switch (kind) {
    case TrialEventKind::ArmAssistance:
    case TrialEventKind::DisarmAssistance:
    case TrialEventKind::StartRecording:
    case TrialEventKind::StopRecording:
    case TrialEventKind::Annotate: return true;
    default: return false;
    }
}

} // namespace sare::trial
