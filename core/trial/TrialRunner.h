#pragma once
// The trial procedure as a pure state machine stepped on a clock (DESIGN §9),
// like the assist controller: no widgets, no I/O, no session. The caller feeds
// it time and the SKS strain and carries out the actions it returns (arm or
// disarm assistance, start/stop a recording, annotate); it never touches the
// controller's thresholds.
//
//   Prepare -start-> Relaxation -> Baseline -> per scenario in the subject's order:
//   Instructions -proceed-> Countdown -> Lifting (a cue every cadence, lifts
//   counted from the strain) -> Rest -> ... -> Finished
//
// Operator commands act at the time of the last step and return their events;
// one asked for in a phase where it means nothing throws TrialCommandError.

#include "core/fitting/BaselineCapture.h"
#include "core/trial/LiftCounter.h"
#include "core/trial/TrialEvent.h"
#include "core/trial/TrialProtocol.h"
#include "core/trial/TrialRecord.h"

#include <stdexcept>
#include <utility>
#include <vector>

namespace sare::trial {

class TrialCommandError : public std::logic_error {
public:
    explicit TrialCommandError(const QString &message) : std::logic_error(message.toStdString()) {}
};

struct TrialRunnerOptions {
    QString subject = QStringLiteral("S01"); // pseudonymous code, names the recordings
    int subjectNumber = 1;                   // row of the Latin square
    bool autoProceed = false;                // leave Instructions without the operator (headless runs)
    bool skipRelaxation = false;
    int firstScenario = 0; // resume at this position of the subject's order (no relaxation, no baseline)
};

class TrialRunner {
public:
    // Throws std::invalid_argument when firstScenario is outside the order.
    TrialRunner(const TrialProtocol &protocol, const TrialRunnerOptions &options);

    std::vector<TrialEvent> start(double nowS);
    std::vector<TrialEvent> step(double nowS, double strainPct);
    // What the suit is doing at nowS (the caller reads the controller). A lift during which the
    // suit was not in its scenario's state (not assisting in an assisted scenario, assisting in
    // an unassisted one) is counted invalid with that reason and cued again, so E compares
    // assisted with unassisted lifts only. Callers that never report keep every lift.
    void noteAssistance(double nowS, bool assisting);
    // The recording the runner asked for has its zero at fileZeroS on the runner's clock (a
    // recorder starts when it is asked, which a live caller may do later than the runner's clock
    // says): lift windows are kept relative to the file's zero, not to the request.
    void recordingStarted(const QString &recordingName, double fileZeroS);

    std::vector<TrialEvent> proceed();                             // Instructions -> Countdown
    std::vector<TrialEvent> skip();                                // end Relaxation or Rest now
    std::vector<TrialEvent> repeatScenario(const QString &reason); // Countdown, Lifting or Rest
    // The repeat the operator asked for while run runIndex (of record().runs) was the latest: refused
    // (TrialCommandError) when the trial has moved on to another run since, so an answer given late
    // never repeats a scenario the operator did not name.
    std::vector<TrialEvent> repeatRun(int runIndex, const QString &reason);
    std::vector<TrialEvent> markLiftInvalid(int liftIndex, const QString &reason); // of the latest run
    // Lift liftIndex of run runIndex, in any phase of a trial under way or finished: the lift the
    // operator named, however far the trial went on while the question was open.
    std::vector<TrialEvent> markLiftInvalid(int runIndex, int liftIndex, const QString &reason);
    std::vector<TrialEvent> pause();
    std::vector<TrialEvent> resume();
    std::vector<TrialEvent> abort(const QString &reason);

    TrialPhase phase() const { return m_phase; }
    bool paused() const { return m_paused; }
    bool done() const { return m_phase == TrialPhase::Finished || m_phase == TrialPhase::Aborted; }
    std::optional<TrialScenario> currentScenario() const;
    int scenarioPosition() const { return m_position; } // in the subject's order
    int validLifts() const;                             // of the current run
    double remainingS() const; // of a timed phase (relaxation, baseline, countdown, rest); 0 otherwise
    int baselineAttempt() const { return m_baselineAttempt; } // 1 for the first, 2 after a refusal, ...
    const TrialProtocol &protocol() const { return m_protocol; }
    const TrialRecord &record() const { return m_record; }

private:
    using Events = std::vector<TrialEvent>;
    void emitEvent(Events &out, TrialEventKind kind, const QString &text = {}, int lift = 0);
    void enter(Events &out, TrialPhase phase);
    void enterScenarioOrEnd(Events &out);
    void endRun(Events &out, RunOutcome outcome, const QString &note);
    void stepLifting(Events &out, double strainPct);
    void stepBaseline(Events &out, double strainPct);
    double phaseDurationS() const;
    ScenarioRun *currentRun();
    ScenarioRun *lastRun();
    bool assistWanted() const; // the current scenario is assisted and lifting is near
    bool suitMismatchedDuring(double fromS, double toS) const;
    void requirePhase(std::initializer_list<TrialPhase> allowed, const char *command) const;

    TrialProtocol m_protocol;
    TrialRunnerOptions m_options;
    TrialRecord m_record;
    LiftCounter m_counter;
    TrialPhase m_phase = TrialPhase::Prepare;
    int m_position = 0;
    double m_nowS = 0.0;
    double m_phaseStartS = 0.0;
    double m_nextCueS = 0.0;
    int m_cues = 0;
    bool m_recording = false;
    bool m_paused = false;
    double m_pausedAtS = 0.0;
    // When the suit was not in the scenario's state during the current run, as [from, to]
    // spans of the reports (noteAssistance); a lift overlapping one is invalid.
    std::vector<std::pair<double, double>> m_assistMismatches;
    bool m_lastNoteMismatched = false;
    // The baseline's stillness, judged as the Fitting screen judges its upright baseline.
    fitting::BaselineCapture m_baseline;
    int m_baselineAttempt = 0;
};

} // namespace sare::trial
