#pragma once
// One closed-loop run of the simulated suit through a runtime::SuitSession
// (docs/architecture.md, "Composition"): SimulatedSuit (subject, SKS node,
// actuator node) <-> private in-process bus (or sim:PORT virtualcan) <->
// SuitSession (link thread: SuitLink + ControlLoop; writer thread: EDF+
// recorder and frame log). Used by `sare simulate`, `sare bench control` and
// the closed-loop tests. Call from a thread with an event loop (the main thread).

#include "core/control/ControllerSettings.h"
#include "core/control/ControllerState.h"
#include "core/control/FaultCode.h"
#include "devices/runtime/LatencyHistogram.h"
#include "devices/runtime/RealTimeScheduling.h"
#include "devices/sim/FaultInjection.h"
#include "devices/sim/Scenario.h"
#include "devices/sim/SimulatedRunMonitor.h"
#include "devices/sim/SubjectModel.h"

#include <QString>
#include <cstdint>
#include <functional>
#include <vector>

namespace sare::sim {

struct ClosedLoopOptions {
    Scenario scenario = Scenario::LoadedAssisted;
    double durationS = 10.0;
    QString outPath;               // EDF+ file; empty = record nothing
    QString frameLogPath;          // candump -L log of every frame the host saw; empty = none
    std::uint64_t subjectSeed = 1; // who the subject is (height, mass)
    // Which repetition of this subject and scenario: lift depths, SKS noise and EMG noise come
    // from streams seeded by (subject, scenario, trial), so an assisted and an unassisted run of
    // one subject never share noise, and repeating a trial reproduces it.
    std::uint64_t trial = 0;
    // Paired lifts: the lift-depth stream is keyed by (subject, trial) alone, so an assisted and an
    // unassisted run of one trial make the same lifts, while SKS and EMG noise stay per scenario.
    // Off by default (runs share nothing); the null test uses it to isolate the suit's effect
    // from the subject's lift-to-lift variability.
    bool pairedLifts = false;
    // Paired EMG noise: the EMG's white-noise stream keyed by (subject, trial) alone, so an
    // assisted and an unassisted run shape the same noise (common random numbers): what differs
    // between their spectra is what the activation made of them. Off by default.
    bool pairedEmgNoise = false;
    SubjectModel subjectModel;              // physiology, sources in resources/subjects/
    control::ControllerSettings controller; // the host's settings (strategy etc.)
    bool msamDecoupled = false;             // assisted scenario with the MSAM not attached (null test)
    int msamMuscles = 5;                    // artificial muscles in parallel (the paper's five)
    std::vector<ScheduledFault> faults;
    bool realTime = false;                      // 1x; otherwise fast lockstep (SimulatedSuit.h)
    QString connection = QStringLiteral("sim"); // "sim" (private bus) or "sim:PORT" (virtualcan)
    bool emgArtefacts = false;                  // mains hum and ECG in the EMG
    // The subject's EMG spectrum follows its activation history (MuscleFatigueModel): MDF falls
    // over a long run, less when the assist lowers the activation (issue 24).
    bool muscleFatigue = true;
    double sksRateHz = 500.0;
    double armAtS = 0.5;       // assisted scenarios: operator arms here (retried until accepted)
    double firstLiftAtS = 1.0; // upright until the first lift
    // Polled every simulated step: true ends the run early (a signal); the recording is closed
    // as at a normal end, with an "interrupted" annotation.
    std::function<bool()> stopRequested;
    // With realTime: the link thread asks for SCHED_FIFO and locked memory (`sare bench control`).
    bool realTimeScheduling = false;
};

struct FaultOutcome {
    ScheduledFault fault;
    double injectedAtS = 0.0;
    bool detected = false;
    double detectedAfterMs = 0.0; // host: injection -> controller enters Fault or E-stop
    QString hostFault;            // the fault the host raised
    bool actuatorHeld = false;    // actuator in Hold (commanded or by itself) from then to the end
    double actuatorHeldAfterMs = 0.0;
};

// A fault the host latched, whatever caused it.
struct LatchedFault {
    control::FaultRecord record;
    double atS = 0.0; // from the run's start
};

struct ClosedLoopResult {
    Scenario scenario = Scenario::LoadedAssisted;
    double simulatedS = 0.0;
    double wallS = 0.0;
    std::uint64_t suitFramesSent = 0;     // suit -> bus
    std::uint64_t hostFramesReceived = 0; // link rx total
    std::uint64_t hostFramesRejected = 0; // codec rejects
    std::uint64_t hostFramesSent = 0;     // link tx total
    std::uint64_t suitFramesReceived = 0;
    std::uint64_t lostFrames = 0; // codec-inferred counter gaps
    std::int64_t stalls = 0;
    int lifts = 0;
    std::vector<control::StateTransition> transitions;
    std::vector<FaultOutcome> faults;        // per injected fault
    std::vector<LatchedFault> latchedFaults; // every fault the host latched
    std::uint64_t hostStalls = 0;
    std::uint64_t recordDropped = 0, frameLogDropped = 0, frameLogFrames = 0;
    runtime::LatencyHistogram latency;
    runtime::RealTimeGrant realTime; // what the link thread was granted
    EmgSummary emg;
    QString outPath;
    double finalStrokeMm = 0.0;
    control::ActuatorState finalActuatorState = control::ActuatorState::Idle;
    control::ControllerState finalControllerState = control::ControllerState::Disarmed;
    bool interrupted = false;
};

// Throws std::runtime_error with a clear message (bus, file, arguments).
// The simulated suit a run uses: subject, scenario load and MSAM, noise streams, faults (`sare
// emulate` runs the same suit alone on a bus).
struct SimulatedSuitConfig;
SimulatedSuitConfig simulatedSuitConfig(const ClosedLoopOptions &options);

ClosedLoopResult runClosedLoop(const ClosedLoopOptions &options);

} // namespace sare::sim
