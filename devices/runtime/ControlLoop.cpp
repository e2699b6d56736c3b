#include "devices/runtime/ControlLoop.h"

#include "devices/MonotonicClock.h"
#include "devices/SuitLink.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace sare::runtime {

using control::ControllerState;
using control::TimeUs;

namespace {

devices::HostState hostStateOf(ControllerState s)
{
    switch (s) {
    case ControllerState::Disarmed: return devices::HostState::Disarmed;
    case ControllerState::Armed: return devices::HostState::Armed;
    case ControllerState::Following:
    case ControllerState::Assisting:
    case ControllerState::Repressurising:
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

TimeUs microseconds(double ms)
{
    return TimeUs(std::llround(ms * 1000.0));
}

} // namespace

ControlLoop::ControlLoop(devices::SuitLink &link, const TimeSource &time, const ControlLoopConfig &config,
                         const ControlOutputs &outputs)
    : m_link(link), m_time(time), m_config(config), m_outputs(outputs), m_controller(config.settings),
      m_spine(config.spine), m_stallThresholdUs(microseconds(config.settings.sensorTimeoutMs / 2.0)),
      m_controlPeriodUs(microseconds(config.controlPeriodMs)),
      m_heartbeatPeriodUs(microseconds(config.heartbeatPeriodMs))
{
    m_activationKpa.store(config.settings.activationPressureKpa);
}

TimeUs ControlLoop::serviceTimeUs() const
{
    return m_config.frameTimestamps ? m_lastFrameUs : m_time.nowUs();
}

TimeUs ControlLoop::enter(TimeUs frameUs)
{
    if (frameUs > m_lastFrameUs)
        m_lastFrameUs = frameUs;
    const TimeUs now = frameUs;
    // A long gap between two runs of this loop is the host's own stall (the thread was not
    // scheduled). On the host clock it is no news about the nodes: the timeouts restart. With
    // frame timestamps the nodes' timeline already says when each frame was sent: only report it.
    const TimeUs wallUs = devices::monotonicNowUs();
    if (m_lastEntryWallUs >= 0 && wallUs - m_lastEntryWallUs > m_stallThresholdUs) {
        m_hostStalls.fetch_add(1, std::memory_order_relaxed);
        if (!m_config.frameTimestamps)
            m_controller.excuseHostStall(now);
        const double stallMs = double(wallUs - m_lastEntryWallUs) / 1000.0;
        HostRecord r;
        r.kind = HostRecord::Kind::HostStall;
        r.timeUs = now;
        r.v[0] = stallMs;
        record(r);
        if (m_outputs.events) {
            ControlEvent e;
            e.kind = ControlEvent::Kind::HostStall;
            e.timeUs = now;
            e.stallMs = stallMs;
            m_outputs.events->tryPush(e);
        }
    }
    m_lastEntryWallUs = wallUs;
    applyRequests(now);
    return now;
}

void ControlLoop::record(const HostRecord &r)
{
    if (m_outputs.record && m_recording.load(std::memory_order_relaxed))
        m_outputs.record->tryPush(r); // a full ring counts the loss; the recorder writes the gap
}

void ControlLoop::send(const control::ActuatorCommand &command, TimeUs now)
{
    m_framesWritten.fetch_add(1, std::memory_order_release);
    m_link.sendCommand(command);
    // Later than `now` while this thread works through frames that waited for it.
    m_controller.commandSent(m_time.nowUs());
    m_lastControlUs = now;
    if (devices::LiveSignals *live = m_outputs.live) // Hold and Home command no stroke: a gap, not a 0
        live->strokeCommandMm.push(double(now) * 1e-6, command.mode == control::ActuatorMode::Position
                                                           ? command.targetStrokeMm
                                                           : std::numeric_limits<double>::quiet_NaN());
}

void ControlLoop::heartbeatIfDue(TimeUs now)
{
    if (m_lastHeartbeatUs >= 0 && now - m_lastHeartbeatUs < m_heartbeatPeriodUs)
        return;
    m_lastHeartbeatUs = now;
    m_link.setHostState(hostStateOf(m_controller.state()));
    m_framesWritten.fetch_add(1, std::memory_order_release);
    m_link.sendHeartbeat();
}

void ControlLoop::requestEmergencyStop()
{
    m_estopRequested.store(true);
    m_link.sendEStop(devices::EStopReason::OperatorButton);
}

void ControlLoop::applyRequests(TimeUs now)
{
    if (m_estopRequested.exchange(false))
        send(m_controller.estop(control::EStopSource::Operator, now), now);
    if (m_armRequested.exchange(false))
        m_lastRefusal.store(m_controller.arm(now, m_armMode.load()).refusal);
    if (m_disarmRequested.exchange(false))
        m_lastRefusal.store(m_controller.disarm(now).refusal);
    if (m_ackRequested.exchange(false)) {
        m_controller.clearEStop(control::EStopSource::Operator, now);
        m_lastRefusal.store(m_controller.acknowledgeFault(now).refusal);
    }
}

void ControlLoop::publish(bool frameHandled)
{
    m_state.store(m_controller.state());
    const control::SafetyMonitor &safety = m_controller.safety();
    m_latchedFault.store(safety.faulted() ? safety.firstFault().code : control::FaultCode::None);
    const control::TransitionLog &log = m_controller.transitions();
    if (log.totalCount() != m_transitionsSeen) {
        const std::uint64_t fresh = std::min<std::uint64_t>(log.totalCount() - m_transitionsSeen, log.size());
        for (std::size_t i = log.size() - std::size_t(fresh); i < log.size(); ++i) {
            const control::StateTransition &t = log[i];
            HostRecord r;
            r.kind = HostRecord::Kind::Transition;
            r.timeUs = t.timeUs;
            r.transition = t;
            record(r);
            if (m_outputs.events) {
                ControlEvent e;
                e.kind = ControlEvent::Kind::Transition;
                e.timeUs = t.timeUs;
                e.transition = t;
                if (t.to == ControllerState::Fault || t.to == ControllerState::EStop)
                    e.fault = safety.lastFault();
                m_outputs.events->tryPush(e);
            }
        }
        m_transitionsSeen = log.totalCount();
    }
    if (frameHandled) // the lockstep barrier counts frames, not service ticks
        m_framesHandled.fetch_add(1, std::memory_order_release);
}

void ControlLoop::onSksSample(const control::SksSample &sample)
{
    const TimeUs now = enter(sample.receivedUs);
    send(m_controller.step(sample, now), now);
    m_latency.record(devices::monotonicNowUs() - m_link.frameReadWallUs());
    heartbeatIfDue(now);
    const double strain = m_controller.strainPct();
    const double curvature = m_spine.curvaturePerM(strain);
    const double flexion = m_spine.lumbarFlexionDeg(strain);
    if (devices::LiveSignals *live = m_outputs.live) {
        const double t = double(now) * 1e-6;
        live->pressureKpa.push(t, sample.pressureKpa);
        live->strainPct.push(t, strain);
        live->curvaturePerM.push(t, curvature);
        live->lumbarFlexionDeg.push(t, flexion);
        live->controllerState.push(t, double(int(m_controller.state())));
    }
    HostRecord r;
    r.kind = HostRecord::Kind::Sks;
    r.timeUs = now;
    r.v = {sample.pressureKpa, strain, curvature, flexion, double(int(m_controller.state()))};
    record(r);
    publish(true);
}

void ControlLoop::onActuatorStatus(const control::ActuatorStatus &status)
{
    const TimeUs now = enter(status.receivedUs);
    m_controller.onActuatorStatus(status);
    if (devices::LiveSignals *live = m_outputs.live) {
        const double t = double(now) * 1e-6;
        live->strokeMm.push(t, status.positionMm);
        live->thrustN.push(t, status.thrustN);
        live->linePressureMpa.push(t, status.linePressureMpa);
    }
    HostRecord r;
    r.kind = HostRecord::Kind::Status;
    r.timeUs = now;
    r.v = {status.positionMm, status.thrustN, status.linePressureMpa, double(int(status.state)),
           double(status.faultBits)};
    record(r);
    if (m_lastControlUs < 0 || now - m_lastControlUs >= m_controlPeriodUs + m_controlPeriodUs / 2)
        send(m_controller.tick(now), now);
    heartbeatIfDue(now);
    publish(true);
}

void ControlLoop::onEStop(const devices::EStop &stop)
{
    const TimeUs now = enter(m_link.frameReceivedUs());
    send(m_controller.estop(estopSourceOf(stop.source), now), now);
    publish(true);
}

void ControlLoop::onFrameRejected(devices::RejectReason reason, const QString &)
{
    m_framesRejected.fetch_add(1, std::memory_order_relaxed);
    // An identifier the suit does not use is another device's frame on a shared bus: counted by
    // the codec and the link's statistics, but no sign that the suit's own frames are damaged.
    if (reason == devices::RejectReason::UnknownId)
        return;
    const TimeUs now = enter(m_link.frameReceivedUs());
    m_controller.onFrameRejected(devices::controllerRejectReason(reason), now);
    publish(true);
}

void ControlLoop::onRawFrame(const QCanBusFrame &frame, bool transmitted, TimeUs wallUs)
{
    if (!m_outputs.frames || !m_frameLogging.load(std::memory_order_relaxed))
        return;
    FrameLogEntry e;
    // Session time: the simulated timeline for a simulated suit, so a fast run's log replays at 1x.
    e.timeUs = m_config.frameTimestamps ? (transmitted ? m_lastFrameUs : m_link.frameReceivedUs()) : wallUs;
    e.id = frame.frameId();
    e.transmitted = transmitted;
    const QByteArray payload = frame.payload(); // shares the frame's data: no allocation
    e.length = std::uint8_t(std::min<qsizetype>(payload.size(), qsizetype(e.data.size())));
    std::memcpy(e.data.data(), payload.constData(), e.length);
    m_outputs.frames->tryPush(e);
}

void ControlLoop::service()
{
    m_link.drainReceived(); // frames already here count before any timeout is judged
    const TimeUs now = enter(serviceTimeUs());
    if (m_lastControlUs < 0 || now - m_lastControlUs >= m_controlPeriodUs + m_controlPeriodUs / 2)
        send(m_controller.tick(now), now);
    heartbeatIfDue(now);
    publish(false);
}

control::SettingsApplyResult ControlLoop::applySettings(const control::ControllerSettings &settings,
                                                        std::uint32_t requestId)
{
    const control::SettingsApplyResult r = m_controller.applySettings(settings);
    if (r.applied) {
        m_activationKpa.store(settings.activationPressureKpa);
        m_stallThresholdUs = microseconds(settings.sensorTimeoutMs / 2.0);
    }
    if (m_outputs.events) {
        ControlEvent e;
        e.kind = r.applied ? ControlEvent::Kind::SettingsApplied : ControlEvent::Kind::SettingsRefused;
        e.timeUs = serviceTimeUs();
        e.settingsMask = r.applied ? r.changed : r.refused;
        e.requestId = requestId;
        m_outputs.events->tryPush(e);
    }
    return r;
}

} // namespace sare::runtime
