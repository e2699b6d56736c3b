#pragma once
// The simulated suit (DESIGN §7): a virtual subject wearing the SKS sensor node
// and the actuator node, speaking the suit's real CAN frames over a Qt CAN bus
// device (virtualcan by default), in-process. It lives on the thread that
// creates it (a GUI may move it to a QThread before connectBus()).
//
// Every frame carries the simulated time of the step that sent it as its
// timestamp, and the host judges it by that stamp (LinkSettings::frameTimestamps):
// a starved simulator catches up step by step and sends a burst, not a gap.
//
// Two ways to run, both with real frames on a real bus connection:
//   Real time (1x): a 1 ms precise timer steps the simulation up to the shared
//     SimClock (RealTime mode), like hardware.
//   Fast: the simulation steps as fast as the loop allows, in lockstep chunks
//     with the host. Each step (1 ms of simulated time) sets the SimClock
//     (Stepped mode) and puts its frames, stamped with that time, on the bus;
//     after each chunk (chunkMs, 10 ms by default) the suit pumps this thread's
//     events until the host has handled every frame sent and every frame the
//     host answered with has arrived here (the `delivered` predicate the
//     composition gives: SuitSession::lockstepSettled). The host judges each
//     frame by its stamp, so every
//     timeout, rate and detection time is in simulated time and the run is
//     repeatable, while frames, codec, link thread, controller and recorder are
//     the real ones. The price: the host's answers reach the actuator at the end
//     of the chunk, i.e. up to chunkMs of simulated transport delay. The host's
//     reaction latency is measured in wall-clock time regardless.
//
// On the default in-process bus (InProcessCanBus.h) nothing else applies. With
// virtualcan (sim:PORT) Qt runs its TCP relay in the thread that opened the
// process's first virtualcan device and serves only that first port: the
// session attaches the suit before the host link.

#include "core/model/MsamModel.h"
#include "core/model/SksSensorModel.h"
#include "devices/runtime/SuitPeer.h"
#include "devices/sim/ActuatorNode.h"
#include "devices/sim/FaultInjection.h"
#include "devices/sim/SimClock.h"
#include "devices/sim/SksSensorNode.h"
#include "devices/sim/SyntheticEmg.h"
#include "devices/sim/VirtualSubject.h"

#include <QCanBusDevice>
#include <QObject>
#include <QPointer>
#include <QTimer>
#include <atomic>
#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace sare::sim {

struct SimulatedSuitConfig {
    QString busPlugin = QStringLiteral("virtualcan");
    QString busInterface = QStringLiteral("tcp://127.0.0.1:35468/can0");
    VirtualSubjectConfig subject;
    SksNodeConfig sks;
    ActuatorNodeConfig actuator;
    SyntheticEmgConfig emg;
    model::SksParameters sksModel = model::SksParameters::paperDefaults();
    double stepMs = 1.0; // simulation step: physics, EMG block, frames due
    std::vector<ScheduledFault> faults;
};

// What one simulation step produced (valid during the observer call).
struct SuitStep {
    control::TimeUs timeUs = 0;
    const SubjectSample *subject = nullptr;
    double actuatorPositionMm = 0.0;
    control::ActuatorState actuatorState = control::ActuatorState::Idle;
    control::ActuatorMode actuatorMode = control::ActuatorMode::Hold;
    bool actuatorHoldingBySelf = false;
    std::span<const double> emgV; // this step's EMG samples (10 kHz)
};

// Called on the suit's thread.
class SuitObserver {
public:
    virtual ~SuitObserver() = default;
    virtual void onStep(const SuitStep &step) = 0;
    virtual void onFaultInjected(const ScheduledFault &, control::TimeUs) {}
    virtual void onLiftStarted(int, control::TimeUs) {}
    virtual void onLiftEnded(int, control::TimeUs) {}
};

struct FastRunResult {
    std::int64_t steps = 0;
    std::int64_t stalls = 0; // barrier waits that hit the stall timeout (frames lost or host stuck)
    double wallSeconds = 0.0;
};

class SimulatedSuit : public QObject, public runtime::SuitPeer {
    Q_OBJECT
public:
    SimulatedSuit(const SimulatedSuitConfig &config, SimClock &clock, QObject *parent = nullptr);
    ~SimulatedSuit() override;

    // Opens the bus device on this thread and waits (pumping events) until connected.
    bool connectBus(int timeoutMs, QString *error);
    void disconnectBus();
    bool busConnected() const;

    void setObserver(SuitObserver *observer) { m_observer = observer; }
    // From any thread, from the suit's next step: the load the worker holds and whether the MSAM
    // is worn (the GUI's trial sets up the simulated worker for each scenario as the operator
    // would: the box for the loaded ones, the MSAM for the assisted ones).
    void setHandLoadKg(double kg) { m_requestedHandLoadKg.store(kg, std::memory_order_relaxed); }
    void setMsamCoupled(bool coupled) { m_requestedMsamCoupled.store(coupled, std::memory_order_relaxed); }
    // Any thread, from the suit's next step: the worker lifts only when cued (a trial), or at its own
    // cadence; cueLift is one cue heard now (LiftTrajectory::followCues, cue).
    void setFollowsCues(bool on) { m_requestedFollowsCues.store(on, std::memory_order_relaxed); }
    void cueLift() { m_cuesHeard.fetch_add(1, std::memory_order_relaxed); }

    // SuitPeer: the session's bus; startRealTime() runs until stop() (or realTimeDurationS).
    QObject *peerObject() override { return this; }
    bool attachBus(const QString &plugin, const QString &interfaceName, QString *error) override;
    void detachBus() override;
    void startRealTime() override { startRealTime(m_realTimeDurationS); }
    void setRealTimeDuration(double seconds) { m_realTimeDurationS = seconds; }
    // Checked every step in both modes: true ends the run as if its duration were reached.
    void setStopCondition(std::function<bool()> stop) { m_stop = std::move(stop); }
    bool stoppedEarly() const { return m_stoppedEarly; }

    // Fast mode (SimClock Stepped). Blocks this thread for durationS more of simulated time;
    // a later call continues the same timeline.
    FastRunResult runFast(double durationS, const std::function<bool()> &delivered, double chunkMs = 10.0,
                          int stallTimeoutMs = 1000);
    // Real-time mode (SimClock RealTime): returns at once; emits finished() at durationS.
    void startRealTime(double durationS);
    void stop();

    // Frames the host's sample sink sees (SKS, status, E-stop; identity frames excluded).
    std::uint64_t sinkFramesSent() const { return m_sinkFramesSent.load(); }
    std::uint64_t framesSent() const { return m_framesSent.load(); }
    // Commands and heartbeats received from the host.
    std::uint64_t hostFramesReceived() const { return m_hostFramesReceived.load(); }
    std::uint64_t framesReceived() const { return m_framesReceived.load(); }
    std::uint64_t writeFailures() const { return m_writeFailures; }

    const VirtualSubject &subject() const { return m_subject; }
    const ActuatorNode &actuator() const { return m_actuator; }
    const SksSensorNode &sksNode() const { return m_sks; }
    const SubjectSample &lastSample() const { return m_lastSample; }
    control::TimeUs timeUs() const { return m_timeUs; }
    // Clock time of the run's first step: the subject's and the fault schedule's zero.
    control::TimeUs originUs() const { return m_originUs; }
    int liftsCompleted() const { return m_liftsCompleted; }
    const SimulatedSuitConfig &config() const { return m_config; }

Q_SIGNALS:
    void finished();

private:
    void doStep(control::TimeUs timeUs);
    void applyFaults(control::TimeUs timeUs);
    void write(const std::vector<QCanBusFrame> &frames);
    void readFrames();
    void realTimeTick();

    SimulatedSuitConfig m_config;
    SimClock &m_clock;
    model::SksSensorModel m_sksModel;
    model::MsamModel m_msam;
    VirtualSubject m_subject;
    std::atomic<double> m_requestedHandLoadKg;
    std::atomic<bool> m_requestedMsamCoupled;
    std::atomic<bool> m_requestedFollowsCues{false};
    std::atomic<std::uint64_t> m_cuesHeard{0};
    std::uint64_t m_cuesTaken = 0; // the suit's thread
    SksSensorNode m_sks;
    ActuatorNode m_actuator;
    SyntheticEmg m_emg;
    SuitObserver *m_observer = nullptr;
    double m_realTimeDurationS = 30.0 * 24 * 3600;
    std::function<bool()> m_stop;
    bool m_stoppedEarly = false;
    QPointer<QCanBusDevice> m_device;
    QTimer m_realTimeTimer;

    control::TimeUs m_stepUs;
    control::TimeUs m_timeUs = 0;
    control::TimeUs m_originUs = 0;
    bool m_started = false;
    control::TimeUs m_nextStepUs = 0;
    control::TimeUs m_endUs = 0;
    control::TimeUs m_nextSksUs = 0;
    std::vector<double> m_emgBlock;
    double m_lastActivation = 0.0;
    SubjectSample m_lastSample;
    std::vector<bool> m_faultApplied;
    int m_currentLift = -1;
    bool m_liftOpen = false;
    int m_liftsCompleted = 0;

    std::atomic<std::uint64_t> m_framesSent{0};
    std::atomic<std::uint64_t> m_sinkFramesSent{0};
    std::atomic<std::uint64_t> m_framesReceived{0};
    std::atomic<std::uint64_t> m_hostFramesReceived{0};
    std::uint64_t m_writeFailures = 0;
};

} // namespace sare::sim
