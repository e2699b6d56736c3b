#pragma once
// The actuator node: the motor controller of the linear actuator that pushes the
// syringes. It follows ActuatorCommand frames within the commanded speed limit
// (a ramp, capped by its own maximum speed), computes line pressure (eq. 3) and
// thrust from the MSAM/syringe model at its stroke, reports ActuatorStatus at
// its rate, and enforces its own limits: over-travel, over-pressure and
// over-thrust set fault bits and latch a hold. It holds position by itself
// (state HeartbeatLost, fault bit CommandTimeout) when host heartbeats or
// commands stop, and on any E-stop frame. A latched fault or E-stop clears only
// with a Home command once the cause has gone.
// Pure logic: the simulated suit feeds it frames and time and sends its frames.

#include "core/control/SuitSignals.h"
#include "core/model/MsamModel.h"
#include "devices/FrameCodec.h"

#include <QCanBusFrame>
#include <vector>

namespace sare::sim {

struct ActuatorNodeConfig {
    double statusRateHz = 200.0;
    double maxSpeedMmPerS = 80.0;  // the actuator's own speed limit
    double travelLimitMm = 54.1;   // 3 ml syringe travel
    double pressureLimitMpa = 5.0; // node's own hard limit (host limit is lower)
    double thrustLimitN = 1400.0;
    double commandTimeoutMs = 100.0;     // commands come at 500 Hz
    double heartbeatTimeoutMs = 350.0;   // heartbeats come at 10 Hz
    double blockedLinePressureMpa = 5.2; // what the over-pressure fault reports
};

class ActuatorNode {
public:
    ActuatorNode(const ActuatorNodeConfig &config, const model::MsamModel &msam);

    // A frame from the bus. Returns frames to send in answer (identity on request).
    std::vector<QCanBusFrame> receive(const QCanBusFrame &frame, control::TimeUs nowUs);
    // Moves the piston to nowUs and checks limits and watchdogs; returns frames due
    // (status at its rate, E-stop repeats, identity at 1 Hz).
    std::vector<QCanBusFrame> advance(control::TimeUs nowUs);
    control::TimeUs statusPeriodUs() const { return m_statusPeriodUs; }

    // Fault injection.
    void injectFaultBits(std::uint8_t bits) { m_injectedBits |= bits; }
    void setLineBlocked(bool blocked) { m_lineBlocked = blocked; }
    void setStatusSilenced(bool silenced) { m_statusSilenced = silenced; }
    void setHostLinkCut(bool cut) { m_hostLinkCut = cut; }
    void pressEStop(control::TimeUs nowUs);

    double positionMm() const { return m_positionMm; }
    double velocityMmPerS() const { return m_velocityMmPerS; }
    double linePressureMpa() const { return m_linePressureMpa; }
    double thrustN() const { return m_thrustN; }
    control::ActuatorState state() const { return m_state; }
    control::ActuatorMode mode() const { return m_mode; }
    std::uint8_t faultBits() const { return m_faultBits; }
    bool holdingBySelf() const; // watchdog, fault or E-stop hold
    // The simulator itself was not scheduled until untilUs: the host could not have answered
    // frames the node had not yet sent, so the watchdog counts from there (a real node is never
    // starved; see docs/architecture.md, "Time").
    void excuseOwnStall(control::TimeUs untilUs);
    double targetMm() const { return m_targetMm; }
    std::uint64_t commandsAccepted() const { return m_commandsAccepted; }
    const devices::CodecCounters &rxCounters() const { return m_codec.counters(); }

private:
    void updateHydraulics();
    void checkLimits();
    QCanBusFrame statusFrame(control::TimeUs nowUs);
    QCanBusFrame identityFrame(control::TimeUs nowUs);

    ActuatorNodeConfig m_config;
    const model::MsamModel &m_msam;
    devices::FrameCodec m_codec;
    control::TimeUs m_statusPeriodUs;
    control::TimeUs m_lastAdvanceUs = -1;
    control::TimeUs m_nextStatusUs = 0;
    control::TimeUs m_nextIdentityUs = 0;

    double m_positionMm = 0.0;
    double m_velocityMmPerS = 0.0;
    double m_targetMm = 0.0;
    double m_speedLimitMmPerS = 0.0;
    control::ActuatorMode m_mode = control::ActuatorMode::Hold;
    control::ActuatorState m_state = control::ActuatorState::Idle;
    double m_linePressureMpa = 0.0;
    double m_thrustN = 0.0;

    bool m_commandSeen = false;
    control::TimeUs m_lastCommandUs = 0;
    bool m_heartbeatSeen = false;
    control::TimeUs m_lastHeartbeatUs = 0;
    bool m_watchdogTripped = false;

    std::uint8_t m_faultBits = 0;    // latched own faults
    std::uint8_t m_injectedBits = 0; // present while injected
    bool m_lineBlocked = false;
    bool m_statusSilenced = false;
    bool m_hostLinkCut = false;

    bool m_estopLatched = false;
    bool m_estopPressed = false; // this node's own button
    control::TimeUs m_nextEStopUs = 0;
    control::TimeUs m_lastEStopRxUs = -1;
    std::uint64_t m_commandsAccepted = 0;
};

} // namespace sare::sim
