#include "devices/sim/ActuatorNode.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sare::sim {

using control::ActuatorMode;
using control::ActuatorState;
using control::TimeUs;

namespace {
constexpr TimeUs kIdentityPeriodUs = 1'000'000;
constexpr TimeUs kEStopRepeatUs = 100'000;  // DBC: repeated every 100 ms while active
constexpr TimeUs kEStopReleaseUs = 300'000; // E-stop frames absent this long: cause gone
constexpr double kAtTargetMm = 0.01;
constexpr std::uint16_t kActuatorSerial = 0xAC01;
TimeUs msToUs(double ms)
{
    return TimeUs(std::llround(ms * 1000.0));
}
} // namespace

ActuatorNode::ActuatorNode(const ActuatorNodeConfig &config, const model::MsamModel &msam)
    : m_config(config), m_msam(msam)
{
    if (!(config.statusRateHz > 0 && config.statusRateHz <= 2000))
        throw std::invalid_argument("ActuatorNode: status rate must be in (0, 2000] Hz");
    if (!(config.maxSpeedMmPerS > 0) || !(config.travelLimitMm > 0))
        throw std::invalid_argument("ActuatorNode: speed and travel limits must be positive");
    m_statusPeriodUs = TimeUs(std::llround(1e6 / config.statusRateHz));
    updateHydraulics();
}

void ActuatorNode::excuseOwnStall(TimeUs untilUs)
{
    if (m_commandSeen && m_lastCommandUs < untilUs)
        m_lastCommandUs = untilUs;
    if (m_heartbeatSeen && m_lastHeartbeatUs < untilUs)
        m_lastHeartbeatUs = untilUs;
}

bool ActuatorNode::holdingBySelf() const
{
    return m_watchdogTripped || m_faultBits != 0 || m_estopLatched;
}

void ActuatorNode::pressEStop(TimeUs nowUs)
{
    m_estopPressed = true;
    m_estopLatched = true;
    m_nextEStopUs = nowUs;
}

std::vector<QCanBusFrame> ActuatorNode::receive(const QCanBusFrame &frame, TimeUs nowUs)
{
    std::vector<QCanBusFrame> out;
    const std::uint32_t id = frame.frameId();
    const bool fromHost = id == devices::frame_id::ActuatorCommand ||
                          id == devices::frame_id::HostHeartbeat || id == devices::frame_id::IdentityRequest;
    if (fromHost && m_hostLinkCut)
        return out; // the wire from the host is cut
    if (id != devices::frame_id::ActuatorCommand && id != devices::frame_id::HostHeartbeat &&
        id != devices::frame_id::EStop && id != devices::frame_id::IdentityRequest)
        return out; // not for this node (SKS pressure is broadcast)
    const devices::DecodeResult r = m_codec.decode(frame, nowUs);
    if (!r.accepted)
        return out;
    if (const auto *cmd = std::get_if<devices::ReceivedCommand>(&r.message)) {
        m_commandSeen = true;
        m_lastCommandUs = nowUs;
        ++m_commandsAccepted;
        const control::ActuatorCommand &c = cmd->command;
        if (c.mode == ActuatorMode::Home) {
            // Home acknowledges a latched fault or E-stop once its cause has gone.
            const bool estopGone =
                !m_estopPressed && (m_lastEStopRxUs < 0 || nowUs - m_lastEStopRxUs > kEStopReleaseUs);
            if (m_estopLatched && estopGone)
                m_estopLatched = false;
            if (m_faultBits != 0 && m_injectedBits == 0 && !m_lineBlocked) {
                m_faultBits = 0;
                updateHydraulics();
                checkLimits();
            }
        }
        if (!holdingBySelf() || c.mode == ActuatorMode::Home) {
            m_mode = c.mode;
            m_targetMm = c.mode == ActuatorMode::Home ? 0.0 : c.targetStrokeMm;
            m_speedLimitMmPerS = c.speedLimitMmPerS;
            if (c.targetStrokeMm > m_config.travelLimitMm && c.mode == ActuatorMode::Position)
                m_faultBits |= control::FaultOverTravel;
        }
    } else if (std::holds_alternative<devices::HostHeartbeat>(r.message)) {
        m_heartbeatSeen = true;
        m_lastHeartbeatUs = nowUs;
    } else if (std::holds_alternative<devices::EStop>(r.message)) {
        m_estopLatched = true;
        m_lastEStopRxUs = nowUs;
    } else if (const auto *req = std::get_if<devices::IdentityRequest>(&r.message)) {
        if (req->targetNode == devices::kAllNodes ||
            req->targetNode == static_cast<std::uint8_t>(devices::NodeId::Actuator))
            out.push_back(identityFrame(nowUs));
    }
    return out;
}

void ActuatorNode::updateHydraulics()
{
    // Stroke -> fluid volume -> the MSAM's elongation -> eq. 3 line pressure -> thrust.
    const double maxStrain = m_msam.maxStrain();
    const double strokeForMax = m_msam.strokeMmForStrain(maxStrain);
    const double stroke = std::clamp(m_positionMm, 0.0, strokeForMax);
    const double elongation = m_msam.elongationMmForStrain(m_msam.strainForStrokeMm(stroke));
    double pressure = elongation > 0 ? m_msam.internalPressureMpa(elongation) : 0.0;
    if (m_lineBlocked)
        pressure = std::max(pressure, m_config.blockedLinePressureMpa);
    m_linePressureMpa = pressure;
    m_thrustN = m_msam.actuatorThrustN(pressure);
}

void ActuatorNode::checkLimits()
{
    if (m_linePressureMpa > m_config.pressureLimitMpa)
        m_faultBits |= control::FaultOverPressure;
    if (m_thrustN > m_config.thrustLimitN)
        m_faultBits |= control::FaultOverThrust;
    if (m_positionMm > m_config.travelLimitMm)
        m_faultBits |= control::FaultOverTravel;
    m_faultBits |= m_injectedBits;
}

std::vector<QCanBusFrame> ActuatorNode::advance(TimeUs nowUs)
{
    std::vector<QCanBusFrame> out;
    const double dtS = m_lastAdvanceUs < 0 ? 0.0 : double(nowUs - m_lastAdvanceUs) * 1e-6;
    m_lastAdvanceUs = nowUs;

    // Watchdog: once a host has been heard, silence of either stream makes the node hold.
    const bool commandsStale = m_commandSeen && nowUs - m_lastCommandUs > msToUs(m_config.commandTimeoutMs);
    const bool heartbeatStale =
        m_heartbeatSeen && nowUs - m_lastHeartbeatUs > msToUs(m_config.heartbeatTimeoutMs);
    if (commandsStale || heartbeatStale) {
        if (!m_watchdogTripped)
            m_mode = ActuatorMode::Hold;
        m_watchdogTripped = true;
    } else if (m_watchdogTripped && m_commandSeen && m_heartbeatSeen) {
        m_watchdogTripped = false; // host is back: its next command takes over
    }

    // Motion: ramp toward the target within min(commanded, own) speed; hold otherwise.
    double velocity = 0.0;
    const bool moving =
        !holdingBySelf() && (m_mode == ActuatorMode::Position || m_mode == ActuatorMode::Home);
    if (moving && dtS > 0) {
        const double target = std::clamp(m_targetMm, 0.0, m_config.travelLimitMm);
        const double speed = std::min(std::max(m_speedLimitMmPerS, 0.0), m_config.maxSpeedMmPerS);
        const double error = target - m_positionMm;
        const double stepMm = std::min(std::abs(error), speed * dtS);
        m_positionMm += std::copysign(stepMm, error);
        velocity = std::copysign(stepMm, error) / dtS;
    }
    m_velocityMmPerS = velocity;
    updateHydraulics();
    checkLimits();

    if (m_watchdogTripped)
        m_state = ActuatorState::HeartbeatLost;
    else if (m_faultBits != 0)
        m_state = ActuatorState::Fault;
    else if (m_estopLatched)
        m_state = ActuatorState::EStopLatched;
    else if (!m_commandSeen)
        m_state = ActuatorState::Idle;
    else if (std::abs(velocity) > 0 && m_mode == ActuatorMode::Home)
        m_state = ActuatorState::Homing;
    else if (std::abs(velocity) > 0 || std::abs(m_targetMm - m_positionMm) > kAtTargetMm)
        m_state = m_mode == ActuatorMode::Hold ? ActuatorState::Holding : ActuatorState::Moving;
    else
        m_state = ActuatorState::Holding;

    if (m_estopPressed && nowUs >= m_nextEStopUs) {
        devices::EStop stop;
        stop.receivedUs = nowUs;
        stop.source = devices::NodeId::Actuator;
        stop.reason = devices::EStopReason::OperatorButton;
        out.push_back(m_codec.encode(stop));
        m_nextEStopUs = nowUs + kEStopRepeatUs;
    }
    if (nowUs >= m_nextIdentityUs) {
        out.push_back(identityFrame(nowUs));
        m_nextIdentityUs = nowUs + kIdentityPeriodUs;
    }
    if (nowUs >= m_nextStatusUs) {
        if (!m_statusSilenced)
            out.push_back(statusFrame(nowUs));
        m_nextStatusUs += m_statusPeriodUs;
        if (m_nextStatusUs <= nowUs)
            m_nextStatusUs = nowUs + m_statusPeriodUs;
    }
    return out;
}

QCanBusFrame ActuatorNode::statusFrame(TimeUs nowUs)
{
    control::ActuatorStatus s;
    s.receivedUs = nowUs;
    s.positionMm = std::max(0.0, m_positionMm);
    s.thrustN = std::clamp(m_thrustN, -2000.0, 2000.0);
    s.linePressureMpa = std::clamp(m_linePressureMpa, 0.0, 20.0);
    s.state = m_state;
    // The watchdog hold is reported as CommandTimeout (not latched: it clears when the host is back).
    s.faultBits = (m_faultBits | (m_watchdogTripped ? control::FaultCommandTimeout : 0)) & 0x3F;
    return m_codec.encode(s);
}

QCanBusFrame ActuatorNode::identityFrame(TimeUs nowUs)
{
    devices::NodeIdentity id;
    id.receivedUs = nowUs;
    id.node = devices::NodeId::Actuator;
    id.firmwareMajor = 1;
    id.serialNumber = kActuatorSerial;
    id.hardwareRevision = 2;
    return m_codec.encode(id);
}

} // namespace sare::sim
