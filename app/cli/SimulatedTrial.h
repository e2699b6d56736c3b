#pragma once
// `sare trial run --simulate`'s side of the trial service (devices/runtime/TrialService.h, as the
// Trials screen's LiveTrialDriver is the screen's): for each virtual subject, a session on the
// simulated suit (app/session ComposedSuitSession) whose worker follows the trial's cues, and the
// trial service running the protocol on it: arming, live lift counting from the controller's
// strain, assistance noted, a latched fault ending the trial safely, one EDF+ per run, the studio
// database through the service's TrialDatabaseLink. By default in lockstep: the suit, the link
// and the controller step on this thread on the simulated clock, and the service ticks after
// every 20 ms of it, so a run is fast and repeats exactly; with realTime at the worker's pace.
// What this adds is only what the command prints and reports: progress, the runner's events,
// and each counting run's EMG for the trial result.

#include "core/control/ControllerSettings.h"
#include "core/report/TrialResultBuilder.h"
#include "core/trial/TrialRunner.h"
#include "core/trialdb/TrialDatabaseLink.h"
#include "devices/runtime/TrialService.h"

#include <QString>

#include <cstdint>
#include <functional>
#include <memory>

namespace sare::cli {

struct SimulatedRunInfo {
    QString recording;
    QString path;
    double simulatedS = 0.0; // the recording's length
    double wallS = 0.0;
    int suitLifts = 0; // lifts the virtual subject made while it recorded ("sim lift" annotations)
};

struct SimulatedSubject {
    trial::TrialRecord record;
    report::SubjectInput input; // EMG and counted lifts of every run that counts
    std::vector<SimulatedRunInfo> runs;
    std::vector<trial::TrialEvent> events; // everything the runner said, in order
    double simulatedS = 0.0;               // the trial, on the session's clock
    double wallS = 0.0;
    control::ControllerSettings controllerSettings; // what the controller held as the trial ended
    std::int64_t stalls = 0;                        // lockstep barrier waits that timed out
    QString stoppedReason; // why the service stopped it safely; empty when it did not
};

struct SimulatedTrialOptions {
    QString outDir;
    std::uint64_t seed = 1;
    bool skipRelaxation = false;
    // At the subject's pace: the session in real time, the service on its own timer.
    bool realTime = false;
    // Called with a line of progress ("S01 loaded-assisted: lift 3").
    std::function<void(const QString &)> progress;
    std::function<bool()> stopRequested;
    int firstScenario = 0; // resume: start at this position of the subject's order (no baseline)
    // What each subject's session starts with (a stored worker's parameter set: TrialWorker.h).
    control::ControllerSettings settings;
    // The subject's code instead of S01, S02, ... (a stored worker's own code).
    QString subjectCode;
};

class SimulatedTrial {
public:
    SimulatedTrial(const trial::TrialProtocol &protocol, SimulatedTrialOptions options);
    ~SimulatedTrial();

    // Registers every subject's trial through the service (kept for all subjects).
    void setDatabaseLink(std::unique_ptr<trialdb::TrialDatabaseLink> link);
    trialdb::TrialDatabaseLink *databaseLink() const { return m_service.databaseLink(); }
    runtime::TrialService &service() { return m_service; } // for its signals

    // One subject through the protocol; throws std::runtime_error (the session, the service, a
    // recording) with a message naming the subject.
    SimulatedSubject run(int subjectNumber);

    // The worker of subject n: `sare simulate --subject` for seed 1, with the sourced physiology,
    // following the cues from the start (upright until the first one).
    static std::uint64_t subjectSeed(std::uint64_t seed, int subjectNumber);

private:
    void collectInputs(SimulatedSubject &out) const;

    const trial::TrialProtocol &m_protocol;
    SimulatedTrialOptions m_options;
    runtime::TrialService m_service;
};

QString subjectCode(int subjectNumber); // "S01"

} // namespace sare::cli
