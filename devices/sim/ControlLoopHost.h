#pragma once
// The host side of the closed loop, on the link thread: a SampleSink that feeds
// every SKS sample, actuator status, E-stop and rejected frame to the
// AssistController (which owns the SafetyMonitor) and writes the command it
// returns at once through the SuitLink, without an event-loop hop. Between
// samples service() ticks the controller once per control period and sends the
// host heartbeat, both by the given clock. With a FrameTimeline (fast
// simulation) "now" is instead the simulated send time of the frame being
// handled (service() keeps the last one), so a fast run keeps every period and
// timeout in simulated time.
//
// Reaction latency = wall-clock time from the link's receive stamp of an SKS
// frame (monotonicNowUs, taken as the frame is read) to the return of
// sendCommand() for the command that answers it.
//
// Operator requests (arm, disarm, acknowledge) may come from any thread: they are
// applied on the link thread at the next frame or service().

#include "core/control/AssistController.h"
#include "core/model/SksSensorModel.h"
#include "core/model/SpineCurvature.h"
#include "devices/SampleSink.h"
#include "devices/sim/FrameTimeline.h"
#include "devices/sim/LatencyHistogram.h"

#include <QMutex>
#include <atomic>
#include <functional>
#include <vector>

namespace sare::devices {
class SuitLink;
}

namespace sare::sim {

// What the host saw, for the recorder (simulated time).
struct HostSksRecord {
    control::TimeUs timeUs = 0;
    double pressureKpa = 0, strainPct = 0, curvaturePerM = 0, lumbarFlexionDeg = 0;
    int controllerState = 0;
};
struct HostStatusRecord {
    control::TimeUs timeUs = 0;
    double positionMm = 0, thrustN = 0, linePressureMpa = 0;
    int actuatorState = 0;
    int faultBits = 0;
};

// Link thread pushes, recorder thread drains.
class HostSignalQueue {
public:
    void push(const HostSksRecord &r);
    void push(const HostStatusRecord &r);
    void drain(std::vector<HostSksRecord> &sks, std::vector<HostStatusRecord> &status);

private:
    QMutex m_mutex;
    std::vector<HostSksRecord> m_sks;
    std::vector<HostStatusRecord> m_status;
};

struct ControlLoopHostConfig {
    control::ControllerSettings settings;
    double controlPeriodMs = 2.0; // tick() when no sample arrived for 1.5 periods
    double heartbeatPeriodMs = 100.0;
    model::SpineCurvatureParameters spine;
};

class ControlLoopHost : public devices::SampleSink {
public:
    using Clock = std::function<control::TimeUs()>;

    ControlLoopHost(devices::SuitLink &link, Clock clock, const ControlLoopHostConfig &config = {});

    void setRecordQueue(HostSignalQueue *queue) { m_queue = queue; }
    // Before the link opens: take each sink frame's time from the timeline.
    void setFrameTimeline(FrameTimeline *timeline) { m_timeline = timeline; }

    // SampleSink (link thread).
    void onSksSample(const control::SksSample &sample) override;
    void onActuatorStatus(const control::ActuatorStatus &status) override;
    void onEStop(const devices::EStop &stop) override;
    void onFrameRejected(devices::RejectReason reason, const QString &detail) override;

    // Link thread: controller tick and heartbeat when due.
    void service();

    // Any thread.
    void requestArm() { m_armRequested.store(true); }
    void requestDisarm() { m_disarmRequested.store(true); }
    // Acknowledge also releases the operator's own E-stop, so one button clears both.
    void requestAcknowledge() { m_ackRequested.store(true); }
    // The operator's stop: sends an E-stop frame at once (any thread) and puts the
    // controller in EStop at the next frame or service().
    void requestEmergencyStop();
    control::FaultCode latchedFault() const { return m_latchedFault.load(); }
    control::ControllerState state() const { return m_state.load(); }
    control::OperatorRefusal lastRefusal() const { return m_lastRefusal.load(); }
    std::uint64_t framesHandled() const { return m_framesHandled.load(std::memory_order_acquire); }
    std::uint64_t framesWritten() const { return m_framesWritten.load(std::memory_order_acquire); }
    std::uint64_t framesRejected() const { return m_framesRejected.load(); }
    std::uint64_t commandsSent() const { return m_commandsSent.load(); }
    // New state transitions since the last call (oldest first).
    std::vector<control::StateTransition> takeTransitions();
    std::vector<control::StateTransition> allTransitions() const;
    LatencyHistogram latency() const;

private:
    control::TimeUs frameTimeUs(); // "now" for a sink callback
    control::TimeUs serviceTimeUs() const;
    void applyRequests(control::TimeUs now);
    void send(const control::ActuatorCommand &command, control::TimeUs now);
    void heartbeatIfDue(control::TimeUs now);
    void collectTransitions();
    void finishFrame();

    devices::SuitLink &m_link;
    Clock m_clock;
    ControlLoopHostConfig m_config;
    control::AssistController m_controller;
    model::SksSensorModel m_sks;
    model::SpineCurvature m_spine;
    HostSignalQueue *m_queue = nullptr;
    FrameTimeline *m_timeline = nullptr;
    control::TimeUs m_lastFrameUs = 0;
    control::TimeUs m_controlPeriodUs;
    control::TimeUs m_heartbeatPeriodUs;
    control::TimeUs m_lastControlUs = -1;
    control::TimeUs m_lastHeartbeatUs = -1;
    std::uint64_t m_transitionsSeen = 0;

    std::atomic<bool> m_armRequested{false}, m_disarmRequested{false}, m_ackRequested{false};
    std::atomic<bool> m_estopRequested{false};
    std::atomic<control::FaultCode> m_latchedFault{control::FaultCode::None};
    std::atomic<control::ControllerState> m_state{control::ControllerState::Disarmed};
    std::atomic<control::OperatorRefusal> m_lastRefusal{control::OperatorRefusal::None};
    std::atomic<std::uint64_t> m_framesHandled{0}, m_framesWritten{0}, m_framesRejected{0}, m_commandsSent{0};

    mutable QMutex m_mutex; // guards the members below
    LatencyHistogram m_latency;
    std::vector<control::StateTransition> m_transitions;
    std::size_t m_transitionsTaken = 0;
};

} // namespace sare::sim
