// replaySession (SessionReplay.h). The timeline mirrors the simulated suit's lockstep
// (devices/sim/SimulatedSuit.cpp): 1 ms steps; at each, the host's frames of the step before
// reach the actuator node, the node advances and reports its status at its own rate, and a
// recorded SKS sample due then is stepped through the controller, whose command the node hears
// on the next step. Heartbeats go every 100 ms as ControlLoop sends them.
#include "devices/replay/SessionReplay.h"

#include "core/control/AssistController.h"
#include "core/model/MsamModel.h"
#include "devices/FrameCodec.h"
#include "devices/SuitMessages.h"
#include "devices/replay/LesForceEstimate.h"
#include "devices/replay/ReplayLifts.h"
#include "devices/sim/ActuatorNode.h"

#include <algorithm>
#include <cmath>

namespace sare::replay {

namespace {

using control::ControllerState;
using control::TimeUs;

constexpr TimeUs kStepUs = 1000;
constexpr TimeUs kHeartbeatUs = 100000;
constexpr TimeUs kArmRetryUs = 1000000; // an arm the replay refuses is retried this long
constexpr TimeUs kUnexplainedFaultUs = 50000;

devices::HostState hostStateOf(ControllerState s)
{
    switch (s) {
    case ControllerState::Disarmed: return devices::HostState::Disarmed;
    case ControllerState::Armed: return devices::HostState::Armed;
    case ControllerState::Fault: return devices::HostState::Fault;
    case ControllerState::EStop: return devices::HostState::EStop;
    default: return devices::HostState::Active;
    }
}

model::MsamParameters msamFor(int muscles)
{
    model::MsamParameters p;
    p.muscleCount = muscles;
    return p;
}

// One replay: the controller, the actuator node and the host's codec, stepped together.
class Replayer {
public:
    Replayer(const RecordedSession &session, const control::ControllerSettings &settings,
             const ReplayOptions &options)
        : m_session(session), m_options(options),
          m_controller(settings,
                       control::linearStrain(session.baselinePressureKpa, session.sensitivityKpaPerPct)),
          m_msam(msamFor(options.msamMuscles)), m_node(nodeConfig(options), m_msam)
    {
        m_result.settings = settings;
    }

    ReplayResult run();

private:
    static sim::ActuatorNodeConfig nodeConfig(const ReplayOptions &o)
    {
        sim::ActuatorNodeConfig c;
        c.thrustLimitN *= double(o.msamMuscles) / 5.0; // one syringe per muscle, as the simulator
        return c;
    }
    void step(TimeUs t);
    void applyActions(TimeUs t);
    void applyChanges(TimeUs t);
    void send(const control::ActuatorCommand &command, TimeUs t);
    void record(TimeUs t, double pressureKpa);
    double msamForceN(double strainPct) const;

    const RecordedSession &m_session;
    const ReplayOptions m_options;
    control::AssistController m_controller;
    model::MsamModel m_msam;
    sim::ActuatorNode m_node;
    devices::FrameCodec m_host;
    std::vector<QCanBusFrame> m_toNode;
    std::size_t m_sample = 0, m_action = 0, m_change = 0, m_recordedState = 0, m_rejected = 0;
    TimeUs m_lastCommandUs = -1, m_lastHeartbeatUs = -1, m_lastTraceUs = -1;
    TimeUs m_armPendingSinceUs = -1;
    control::ArmMode m_armMode = control::ArmMode::Assist;
    double m_strokeMm = 0.0;
    std::vector<FineSample> m_fine; // every SKS sample's state, stroke and force, for the lifts
    ReplayResult m_result;
};

double Replayer::msamForceN(double strainPct) const
{
    // eq. 2 as the virtual subject applies it (docs/replay.md): the back lengthens the MSAM by
    // ε L; the fluid the actuator left in the syringes lets it lengthen freely by x_f; the
    // difference is stretched against its stiffness and pulls along the back.
    const double limit = m_msam.maxElongationMm();
    const double xb = std::clamp(strainPct / 100.0 * m_session.sensorLengthMm, 0.0, limit);
    const double maxStroke = m_msam.strokeMmForStrain(m_msam.maxStrain());
    const double xf = std::clamp(
        m_msam.elongationMmForStrain(m_msam.strainForStrokeMm(std::clamp(m_strokeMm, 0.0, maxStroke))), 0.0,
        limit);
    return xf >= xb ? 0.0 : std::max(0.0, m_msam.forceTotalN(xb) - m_msam.forceTotalN(xf));
}

void Replayer::send(const control::ActuatorCommand &command, TimeUs t)
{
    control::ActuatorCommand c = command;
    c.targetStrokeMm = std::clamp(c.targetStrokeMm, 0.0, 200.0);
    c.speedLimitMmPerS = std::clamp(c.speedLimitMmPerS, 0.0, 500.0);
    m_toNode.push_back(m_host.encode(c));
    // As the frame carries it, to compare with a frame log's commands.
    c.targetStrokeMm = std::round(c.targetStrokeMm * 100.0) / 100.0;
    c.speedLimitMmPerS = std::round(c.speedLimitMmPerS * 100.0) / 100.0;
    m_result.commands.push_back({t, c});
    m_lastCommandUs = t;
    if (m_lastHeartbeatUs < 0 || t - m_lastHeartbeatUs >= kHeartbeatUs) {
        m_lastHeartbeatUs = t;
        m_toNode.push_back(m_host.encode(devices::HostHeartbeat{t, hostStateOf(m_controller.state())}));
    }
}

void Replayer::applyActions(TimeUs t)
{
    const std::vector<OperatorAction> &actions = m_session.actions;
    for (; m_action < actions.size() && actions[m_action].timeUs <= t; ++m_action) {
        const OperatorAction &a = actions[m_action];
        switch (a.kind) {
        case OperatorAction::Kind::Arm:
        case OperatorAction::Kind::ArmSham:
            m_armMode =
                a.kind == OperatorAction::Kind::ArmSham ? control::ArmMode::Sham : control::ArmMode::Assist;
            m_armPendingSinceUs = t;
            break;
        case OperatorAction::Kind::Disarm: m_controller.disarm(t); break;
        case OperatorAction::Kind::Acknowledge:
            m_controller.clearEStop(control::EStopSource::Operator, t);
            if (m_controller.state() == ControllerState::Fault ||
                m_controller.state() == ControllerState::EStop) {
                const control::OperatorResult r = m_controller.acknowledgeFault(t);
                if (!r.accepted)
                    m_result.notes << QStringLiteral("%1 s: acknowledge refused (%2)")
                                          .arg(double(t) * 1e-6, 0, 'f', 3)
                                          .arg(QLatin1String(control::toString(r.refusal)));
            }
            break;
        case OperatorAction::Kind::EStop:
            send(m_controller.estop(control::EStopSource::Operator, t), t);
            break;
        }
    }
    if (m_armPendingSinceUs >= 0) {
        const control::OperatorResult r = m_controller.arm(t, m_armMode);
        if (r.accepted || m_controller.state() != ControllerState::Disarmed) {
            if (t - m_armPendingSinceUs > 2 * kStepUs)
                m_result.notes << QStringLiteral("%1 s: the arm was accepted %2 ms after the recorded one")
                                      .arg(double(t) * 1e-6, 0, 'f', 3)
                                      .arg(double(t - m_armPendingSinceUs) / 1000.0, 0, 'f', 0);
            m_armPendingSinceUs = -1;
        } else if (t - m_armPendingSinceUs > kArmRetryUs) {
            m_result.notes << QStringLiteral(
                                  "%1 s: the arm was refused (%2) for a second; the replay stays disarmed")
                                  .arg(double(m_armPendingSinceUs) * 1e-6, 0, 'f', 3)
                                  .arg(QLatin1String(control::toString(r.refusal)));
            m_armPendingSinceUs = -1;
        }
    }
    // A fault the recording shows and the replayed controller did not raise came from what the
    // replay has no record of (the actuator's fault bits, the link): the operator's next move
    // was to acknowledge it, so the replay disarms there to follow the recording on.
    const std::vector<RecordedStateChange> &states = m_session.states;
    for (; m_recordedState < states.size() && states[m_recordedState].timeUs + kUnexplainedFaultUs <= t;
         ++m_recordedState) {
        const RecordedStateChange &c = states[m_recordedState];
        if (c.to != ControllerState::Fault)
            continue;
        const ControllerState now = m_controller.state();
        if (now != ControllerState::Fault && now != ControllerState::EStop) {
            m_result.notes << QStringLiteral("%1 s: the recording shows a fault no recorded signal carries "
                                             "(actuator or link); the replay disarms there")
                                  .arg(double(c.timeUs) * 1e-6, 0, 'f', 3);
            m_controller.disarm(t);
        }
    }
}

void Replayer::applyChanges(TimeUs t)
{
    if (!m_options.applyRecordedChanges)
        return;
    for (; m_change < m_session.parameterChanges.size() && m_session.parameterChanges[m_change].timeUs <= t;
         ++m_change) {
        control::ParameterValues values =
            control::ControllerParameters::fromSettings(m_controller.settings());
        const control::ParameterValues &changed = m_session.parameterChanges[m_change].values;
        for (auto it = changed.begin(); it != changed.end(); ++it)
            values.insert(it.key(), it.value());
        const control::SettingsApplyResult r =
            m_controller.applySettings(control::ControllerParameters::toSettings(values));
        if (!r.applied)
            m_result.notes << QStringLiteral("%1 s: the recorded parameter change was refused in state %2")
                                  .arg(double(t) * 1e-6, 0, 'f', 3)
                                  .arg(QLatin1String(control::toString(r.state)));
    }
}

void Replayer::record(TimeUs t, double pressureKpa)
{
    const double strain = (m_session.baselinePressureKpa - pressureKpa) / m_session.sensitivityKpaPerPct;
    FineSample f;
    f.timeS = double(t) * 1e-6;
    f.strainPct = strain;
    f.strokeMm = m_strokeMm;
    f.msamForceN = m_options.msamWorn ? msamForceN(strain) : 0.0;
    f.state = m_controller.state();
    m_fine.push_back(f);
    if (m_lastTraceUs < 0 || t - m_lastTraceUs >= m_options.traceDecimationUs) {
        m_lastTraceUs = t;
        m_result.trace.push_back({f.timeS, pressureKpa, f.strokeMm, f.msamForceN, f.state});
    }
}

void Replayer::step(TimeUs t)
{
    std::vector<QCanBusFrame> delivered;
    delivered.swap(m_toNode);
    for (const QCanBusFrame &frame : delivered)
        m_node.receive(frame, t);
    for (const QCanBusFrame &frame : m_node.advance(t)) {
        const devices::DecodeResult d = m_host.decode(frame, t);
        if (const auto *status = d.accepted ? std::get_if<control::ActuatorStatus>(&d.message) : nullptr) {
            m_controller.onActuatorStatus(*status);
            m_strokeMm = status->positionMm;
            if (m_lastCommandUs < 0 || t - m_lastCommandUs >= 3 * kStepUs)
                send(m_controller.tick(t), t);
        }
    }
    for (; m_rejected < m_session.rejectedFrames.size() && m_session.rejectedFrames[m_rejected].first <= t;
         ++m_rejected)
        m_controller.onFrameRejected(m_session.rejectedFrames[m_rejected].second, t);
    applyActions(t);
    applyChanges(t);
    const std::vector<PressureSample> &p = m_session.pressure;
    for (; m_sample < p.size() && p[m_sample].timeUs <= t; ++m_sample) {
        send(m_controller.step({t, p[m_sample].pressureKpa, 0}, t), t);
        record(t, p[m_sample].pressureKpa);
    }
}

ReplayResult Replayer::run()
{
    const std::vector<PressureSample> &p = m_session.pressure;
    if (p.empty())
        return m_result;
    const TimeUs first = p.front().timeUs, last = p.back().timeUs;
    m_fine.reserve(p.size());
    const control::TransitionLog &log = m_controller.transitions();
    std::uint64_t seen = 0;
    for (TimeUs t = first; t <= last; t += kStepUs) {
        step(t);
        if (log.totalCount() != seen) { // the ring keeps 64: collect each step's new ones
            const std::uint64_t fresh = std::min<std::uint64_t>(log.totalCount() - seen, log.size());
            for (std::size_t i = log.size() - std::size_t(fresh); i < log.size(); ++i)
                m_result.transitions.push_back(log[i]);
            seen = log.totalCount();
        }
    }
    m_result.durationS = double(last - first) * 1e-6;
    m_result.stateChanges = stateChangesOf(m_fine);
    m_result.lifts = liftsOf(m_fine);
    if (m_options.les) {
        const std::vector<LiftLesForce> les =
            m_options.les->perLift(m_fine, m_result.lifts, m_options.msamWorn);
        for (std::size_t i = 0; i < les.size(); ++i)
            m_result.lifts[i].les = les[i];
    }
    return m_result;
}

} // namespace

ReplayResult replaySession(const RecordedSession &session, const control::ControllerSettings &settings,
                           const ReplayOptions &options)
{
    Replayer replayer(session, settings, options);
    return replayer.run();
}

} // namespace sare::replay
