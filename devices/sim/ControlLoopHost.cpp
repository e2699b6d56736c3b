#include "devices/sim/ControlLoopHost.h"

#include "devices/MonotonicClock.h"
#include "devices/SuitLink.h"

#include <QMutexLocker>
#include <algorithm>
#include <cmath>

namespace sare::sim {

using control::ControllerState;
using control::TimeUs;

void HostSignalQueue::push(const HostSksRecord &r)
{
    QMutexLocker lock(&m_mutex);
    m_sks.push_back(r);
}

void HostSignalQueue::push(const HostStatusRecord &r)
{
    QMutexLocker lock(&m_mutex);
    m_status.push_back(r);
}

void HostSignalQueue::drain(std::vector<HostSksRecord> &sks, std::vector<HostStatusRecord> &status)
{
    QMutexLocker lock(&m_mutex);
    sks.insert(sks.end(), m_sks.begin(), m_sks.end());
    status.insert(status.end(), m_status.begin(), m_status.end());
    m_sks.clear();
    m_status.clear();
}

namespace {
devices::HostState hostStateOf(ControllerState s)
{
    switch (s) {
    case ControllerState::Disarmed: return devices::HostState::Disarmed;
    case ControllerState::Armed: return devices::HostState::Armed;
    case ControllerState::Following:
    case ControllerState::Assisting:
    case ControllerState::ReturningHome: return devices::HostState::Active;
    case ControllerState::Fault: return devices::HostState::Fault;
    case ControllerState::EStop: return devices::HostState::EStop;
    }
    return devices::HostState::Fault;
}

control::EStopSource estopSourceOf(devices::NodeId node)
{
    switch (node) {
    case devices::NodeId::Sks: return control::EStopSource::SensorNode;
    case devices::NodeId::Actuator: return control::EStopSource::ActuatorNode;
    case devices::NodeId::Host: return control::EStopSource::Operator;
    }
    return control::EStopSource::External;
}

control::FrameRejectReason rejectReasonOf(devices::RejectReason r)
{
    switch (r) {
    case devices::RejectReason::BadCrc: return control::FrameRejectReason::Crc;
    case devices::RejectReason::RepeatedCounter:
    case devices::RejectReason::SkippedCounter: return control::FrameRejectReason::Counter;
    case devices::RejectReason::WrongLength: return control::FrameRejectReason::Length;
    default: return control::FrameRejectReason::Other;
    }
}
} // namespace

ControlLoopHost::ControlLoopHost(devices::SuitLink &link, Clock clock, const ControlLoopHostConfig &config)
    : m_link(link), m_clock(std::move(clock)), m_config(config), m_controller(config.settings),
      m_spine(config.spine), m_controlPeriodUs(TimeUs(std::llround(config.controlPeriodMs * 1000.0))),
      m_heartbeatPeriodUs(TimeUs(std::llround(config.heartbeatPeriodMs * 1000.0)))
{
}

TimeUs ControlLoopHost::frameTimeUs()
{
    if (!m_timeline)
        return m_clock();
    TimeUs t = 0;
    if (m_timeline->pop(t))
        m_lastFrameUs = t;
    return m_lastFrameUs;
}

TimeUs ControlLoopHost::serviceTimeUs() const
{
    return m_timeline ? m_lastFrameUs : m_clock();
}

void ControlLoopHost::send(const control::ActuatorCommand &command, TimeUs now)
{
    m_framesWritten.fetch_add(1, std::memory_order_release);
    m_commandsSent.fetch_add(1, std::memory_order_relaxed);
    m_link.sendCommand(command);
    m_lastControlUs = now;
}

void ControlLoopHost::heartbeatIfDue(TimeUs now)
{
    if (m_lastHeartbeatUs >= 0 && now - m_lastHeartbeatUs < m_heartbeatPeriodUs)
        return;
    m_lastHeartbeatUs = now;
    m_link.setHostState(hostStateOf(m_controller.state()));
    m_framesWritten.fetch_add(1, std::memory_order_release);
    m_link.sendHeartbeat();
}

void ControlLoopHost::requestEmergencyStop()
{
    m_estopRequested.store(true);
    m_link.sendEStop(devices::EStopReason::OperatorButton);
}

void ControlLoopHost::applyRequests(TimeUs now)
{
    if (m_estopRequested.exchange(false))
        send(m_controller.estop(control::EStopSource::Operator, now), now);
    if (m_armRequested.exchange(false))
        m_lastRefusal.store(m_controller.arm(now).refusal);
    if (m_disarmRequested.exchange(false))
        m_lastRefusal.store(m_controller.disarm(now).refusal);
    if (m_ackRequested.exchange(false)) {
        m_controller.clearEStop(control::EStopSource::Operator, now);
        m_lastRefusal.store(m_controller.acknowledgeFault(now).refusal);
    }
}

void ControlLoopHost::collectTransitions()
{
    const control::TransitionLog &log = m_controller.transitions();
    m_state.store(m_controller.state());
    m_latchedFault.store(m_controller.safety().faulted() ? m_controller.safety().firstFault().code
                                                         : control::FaultCode::None);
    if (log.totalCount() == m_transitionsSeen)
        return;
    const std::uint64_t fresh = std::min<std::uint64_t>(log.totalCount() - m_transitionsSeen, log.size());
    QMutexLocker lock(&m_mutex);
    for (std::size_t i = log.size() - std::size_t(fresh); i < log.size(); ++i)
        m_transitions.push_back(log[i]);
    m_transitionsSeen = log.totalCount();
}

void ControlLoopHost::finishFrame()
{
    collectTransitions();
    m_framesHandled.fetch_add(1, std::memory_order_release);
}

void ControlLoopHost::onSksSample(const control::SksSample &sample)
{
    const TimeUs receivedWallUs = sample.receivedUs;
    const TimeUs now = frameTimeUs();
    applyRequests(now);
    control::SksSample s = sample;
    s.receivedUs = now;
    send(m_controller.step(s, now), now);
    const TimeUs latencyUs = devices::monotonicNowUs() - receivedWallUs;
    {
        QMutexLocker lock(&m_mutex);
        m_latency.record(latencyUs);
    }
    heartbeatIfDue(now);
    if (m_queue) {
        HostSksRecord r;
        r.timeUs = now;
        r.pressureKpa = sample.pressureKpa;
        r.strainPct = m_controller.strainPct();
        r.curvaturePerM = m_spine.curvaturePerM(r.strainPct);
        r.lumbarFlexionDeg = m_spine.lumbarFlexionDeg(r.strainPct);
        r.controllerState = int(m_controller.state());
        m_queue->push(r);
    }
    finishFrame();
}

void ControlLoopHost::onActuatorStatus(const control::ActuatorStatus &status)
{
    const TimeUs now = frameTimeUs();
    control::ActuatorStatus s = status;
    s.receivedUs = now;
    m_controller.onActuatorStatus(s);
    if (m_queue) {
        HostStatusRecord r;
        r.timeUs = now;
        r.positionMm = status.positionMm;
        r.thrustN = status.thrustN;
        r.linePressureMpa = status.linePressureMpa;
        r.actuatorState = int(status.state);
        r.faultBits = status.faultBits;
        m_queue->push(r);
    }
    service();
    finishFrame();
}

void ControlLoopHost::onEStop(const devices::EStop &stop)
{
    const TimeUs now = frameTimeUs();
    send(m_controller.estop(estopSourceOf(stop.source), now), now);
    finishFrame();
}

void ControlLoopHost::onFrameRejected(devices::RejectReason reason, const QString &)
{
    const TimeUs now = frameTimeUs();
    m_framesRejected.fetch_add(1, std::memory_order_relaxed);
    m_controller.onFrameRejected(rejectReasonOf(reason), now);
    service();
    finishFrame();
}

void ControlLoopHost::service()
{
    const TimeUs now = serviceTimeUs();
    applyRequests(now);
    if (m_lastControlUs < 0 || now - m_lastControlUs >= m_controlPeriodUs + m_controlPeriodUs / 2)
        send(m_controller.tick(now), now);
    heartbeatIfDue(now);
    collectTransitions();
}

std::vector<control::StateTransition> ControlLoopHost::takeTransitions()
{
    QMutexLocker lock(&m_mutex);
    std::vector<control::StateTransition> out(m_transitions.begin() + std::ptrdiff_t(m_transitionsTaken),
                                              m_transitions.end());
    m_transitionsTaken = m_transitions.size();
    return out;
}

std::vector<control::StateTransition> ControlLoopHost::allTransitions() const
{
    QMutexLocker lock(&m_mutex);
    return m_transitions;
}

LatencyHistogram ControlLoopHost::latency() const
{
    QMutexLocker lock(&m_mutex);
    return m_latency;
}

} // namespace sare::sim
