// TrialRunner's operator commands (TrialRunner.h): each checks the phase it is allowed in and
// returns what the runner does about it.
#include "core/trial/TrialRunner.h"

#include <algorithm>

namespace sare::trial {

std::vector<TrialEvent> TrialRunner::proceed()
{
    requirePhase({TrialPhase::Instructions}, "proceed");
    if (m_paused)
        throw TrialCommandError(QStringLiteral("proceed is not possible while paused"));
    Events out;
    enter(out, TrialPhase::Countdown);
    return out;
}

std::vector<TrialEvent> TrialRunner::skip()
{
    requirePhase({TrialPhase::Relaxation, TrialPhase::Rest}, "skip");
    Events out;
    m_paused = false;
    emitEvent(out, TrialEventKind::Annotate, QStringLiteral("%1 skipped").arg(trialPhaseName(m_phase)));
    if (m_phase == TrialPhase::Relaxation && m_protocol.baselineS > 0.0)
        enter(out, TrialPhase::Baseline);
    else
        enterScenarioOrEnd(out);
    return out;
}

std::vector<TrialEvent> TrialRunner::repeatScenario(const QString &reason)
{
    requirePhase({TrialPhase::Countdown, TrialPhase::Lifting, TrialPhase::Rest}, "repeat");
    Events out;
    if (m_phase == TrialPhase::Rest) {
        // The scenario just finished is run again; its run stays in the record, superseded.
        --m_position;
        ScenarioRun *run = lastRun();
        run->outcome = RunOutcome::Repeated;
        run->note = reason;
        emitEvent(out, TrialEventKind::Annotate,
                  QStringLiteral("repeated %1 run %2: %3")
                      .arg(scenarioName(run->scenario))
                      .arg(run->attempt)
                      .arg(reason));
    } else {
        endRun(out, RunOutcome::Repeated, reason);
    }
    m_paused = false;
    m_counter.reset();
    enter(out, TrialPhase::Instructions);
    return out;
}

std::vector<TrialEvent> TrialRunner::repeatRun(int runIndex, const QString &reason)
{
    if (runIndex < 0 || runIndex != int(m_record.runs.size()) - 1 ||
        (m_phase != TrialPhase::Rest && !currentRun()))
        throw TrialCommandError(
            QStringLiteral("the trial has moved on from that scenario run: nothing was repeated"));
    return repeatScenario(reason);
}

std::vector<TrialEvent> TrialRunner::markLiftInvalid(int liftIndex, const QString &reason)
{
    requirePhase({TrialPhase::Lifting, TrialPhase::Rest, TrialPhase::Finished}, "mark a lift invalid");
    return markLiftInvalid(int(m_record.runs.size()) - 1, liftIndex, reason);
}

std::vector<TrialEvent> TrialRunner::markLiftInvalid(int runIndex, int liftIndex, const QString &reason)
{
    if (m_phase == TrialPhase::Prepare || m_phase == TrialPhase::Aborted)
        throw TrialCommandError(
            QStringLiteral("mark a lift invalid is not possible in phase %1").arg(trialPhaseName(m_phase)));
    ScenarioRun *run = runIndex >= 0 && runIndex < int(m_record.runs.size())
                           ? &m_record.runs[std::size_t(runIndex)]
                           : nullptr;
    if (!run || liftIndex < 1 || liftIndex > int(run->lifts.size()))
        throw TrialCommandError(QStringLiteral("there is no lift %1 in this scenario run").arg(liftIndex));
    if (reason.trimmed().isEmpty())
        throw TrialCommandError(QStringLiteral("a lift is marked invalid with a reason"));
    CountedLift &lift = run->lifts[std::size_t(liftIndex - 1)];
    if (!lift.valid)
        throw TrialCommandError(QStringLiteral("lift %1 is already invalid").arg(liftIndex));
    lift.valid = false;
    lift.invalidReason = reason;
    Events out;
    // A lift of an earlier run is marked in the file being written now: it says whose lift it was.
    const QString which =
        run == lastRun() ? QString()
                         : QStringLiteral("%1 run %2 ").arg(scenarioName(run->scenario)).arg(run->attempt);
    emitEvent(out, TrialEventKind::Annotate,
              QStringLiteral("%1lift %2 invalid: %3").arg(which).arg(liftIndex).arg(reason));
    emitEvent(out, TrialEventKind::LiftInvalidated, reason, liftIndex);
    return out;
}

std::vector<TrialEvent> TrialRunner::pause()
{
    requirePhase({TrialPhase::Relaxation, TrialPhase::Baseline, TrialPhase::Instructions,
                  TrialPhase::Countdown, TrialPhase::Lifting, TrialPhase::Rest},
                 "pause");
    if (m_paused)
        throw TrialCommandError(QStringLiteral("the trial is already paused"));
    Events out;
    // No assistance while the subject is told to stop; the recording goes on (every sample is kept).
    if (assistWanted())
        emitEvent(out, TrialEventKind::DisarmAssistance);
    m_paused = true;
    m_pausedAtS = m_nowS;
    m_counter.reset(); // a lift interrupted by the pause is not counted
    emitEvent(out, TrialEventKind::Annotate, QStringLiteral("paused"));
    emitEvent(out, TrialEventKind::Paused);
    return out;
}

std::vector<TrialEvent> TrialRunner::resume()
{
    if (!m_paused)
        throw TrialCommandError(QStringLiteral("the trial is not paused"));
    Events out;
    const double pausedFor = m_nowS - m_pausedAtS;
    m_phaseStartS += pausedFor; // timers stand still while paused
    if (m_phase == TrialPhase::Baseline) {
        // The subject was told to stop: the stillness is judged on a baseline captured whole again.
        m_phaseStartS = m_nowS;
        m_baseline.restart();
    }
    m_nextCueS += pausedFor;
    m_paused = false;
    emitEvent(out, TrialEventKind::Annotate, QStringLiteral("resumed"));
    emitEvent(out, TrialEventKind::Resumed);
    if (assistWanted())
        emitEvent(out, TrialEventKind::ArmAssistance);
    return out;
}

void TrialRunner::recordingStarted(const QString &recordingName, double fileZeroS)
{
    for (auto run = m_record.runs.rbegin(); run != m_record.runs.rend(); ++run)
        if (run->recordingName == recordingName) {
            run->recordingStartS = fileZeroS;
            return;
        }
}

std::vector<TrialEvent> TrialRunner::abort(const QString &reason)
{
    if (done())
        throw TrialCommandError(QStringLiteral("the trial has already ended"));
    Events out;
    m_paused = false;
    if (currentRun()) {
        endRun(out, RunOutcome::Aborted, reason);
    } else if (m_recording) { // the baseline
        emitEvent(out, TrialEventKind::Annotate, QStringLiteral("aborted: %1").arg(reason));
        emitEvent(out, TrialEventKind::StopRecording, m_record.baselineRecording);
        m_recording = false;
    }
    if (out.empty() || out.back().kind != TrialEventKind::DisarmAssistance)
        emitEvent(out, TrialEventKind::DisarmAssistance);
    m_record.aborted = true;
    m_record.abortReason = reason;
    enter(out, TrialPhase::Aborted);
    return out;
}

} // namespace sare::trial
