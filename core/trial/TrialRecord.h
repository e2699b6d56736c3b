#pragma once
// What a trial runner recorded for one subject: the scenario order, every
// scenario run (a repeat is a new run; the runs it replaced stay, marked),
// every counted lift with its validity, and how the trial ended. Plain data,
// so the report builder and (later) the database can take it as it is.

#include "core/emg/LiftWindow.h"
#include "core/trial/TrialScenario.h"

#include <QString>

#include <vector>

namespace sare::trial {

struct CountedLift {
    int index = 0;       // 1-based within its run, in the order counted
    double startS = 0.0; // runner clock
    double endS = 0.0;
    double peakStrainPct = 0.0;
    bool valid = true;
    QString invalidReason; // the operator's or the runner's (suit not in the scenario's state), when !valid
};

enum class RunOutcome {
    InProgress,
    Completed,  // the protocol's lifts were counted
    Incomplete, // lifting timed out before enough valid lifts
    Repeated,   // the operator repeated the scenario; a later run replaces this one
    Aborted     // the trial was aborted during this run
};
QString runOutcomeName(RunOutcome outcome); // "in-progress", "completed", ...

struct ScenarioRun {
    TrialScenario scenario = TrialScenario::UnloadedUnassisted;
    int attempt = 1;              // 1 for the first run of this scenario, 2 for its repeat, ...
    QString recordingName;        // what StartRecording asked for
    double recordingStartS = 0.0; // runner clock at the file's zero (TrialRunner::recordingStarted)
    double recordingEndS = 0.0;
    std::vector<CountedLift> lifts;
    RunOutcome outcome = RunOutcome::InProgress;
    QString note; // why it was repeated, aborted or incomplete

    int validLifts() const;
    // Valid lifts as windows in the recording's time (0 = recording start).
    std::vector<emg::LiftWindow> validLiftWindows() const;
};

struct TrialRecord {
    QString subject; // pseudonymous code
    int subjectNumber = 1;
    std::vector<TrialScenario> order;
    QString baselineRecording; // empty without a baseline
    std::vector<ScenarioRun> runs;
    bool finished = false;
    bool aborted = false;
    QString abortReason;

    // The run that counts for a scenario: its last run that was not repeated; null if none.
    const ScenarioRun *resultRun(TrialScenario scenario) const;
};

} // namespace sare::trial
