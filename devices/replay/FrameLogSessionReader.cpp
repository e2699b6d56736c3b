// readFrameLogSession (RecordedSessionFile.h): a candump -L log of the suit's bus. The SKS
// pressure frames give the samples at their logged times; the host's commands and heartbeats
// give what the operator did (a frame log carries no controller state at the sample rate, only
// the 10 Hz heartbeat's coarse host state, so the recorded states are those: statesExact false).
#include "devices/replay/RecordedSessionFile.h"

#include "core/control/ControllerParameters.h"
#include "devices/FrameCodec.h"
#include "devices/runtime/CandumpLog.h"

#include <QFile>
#include <QFileInfo>

#include <optional>

namespace sare::replay {

namespace {

using control::ActuatorMode;
using control::ControllerState;
using devices::HostState;

// The controller state a heartbeat's host state stands for (ControlLoop's mapping, inverted to
// one representative: Active covers following, assisting, re-pressurising and returning home).
ControllerState representative(HostState s)
{
    switch (s) {
    case HostState::Starting:
    case HostState::Disarmed: return ControllerState::Disarmed;
    case HostState::Armed: return ControllerState::Armed;
    case HostState::Active: return ControllerState::Assisting;
    case HostState::Fault: return ControllerState::Fault;
    case HostState::EStop: return ControllerState::EStop;
    }
    return ControllerState::Fault;
}

struct LogReading {
    std::optional<HostState> host, hostBefore;
    control::TimeUs hostUs = -1;
    std::optional<ActuatorMode> mode;
    qint64 lines = 0, suitFrames = 0, otherFrames = 0, rejected = 0;
    control::TimeUs firstUs = -1;
};

} // namespace

RecordedSession readFrameLogSession(const QString &path)
{
    const QString name = QFileInfo(path).fileName();
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw ReplayInputError(QStringLiteral("%1: %2").arg(name, file.errorString()));
    RecordedSession s;
    s.path = path;
    s.kind = QStringLiteral("candump -L frame log");
    s.statesExact = false;
    devices::FrameCodec codec(1 << 20); // counter gaps are the bus's history, not a reason to stop
    LogReading r;
    const auto at = [&](control::TimeUs epochUs) { return epochUs - r.firstUs; };
    while (!file.atEnd()) {
        const QByteArray line = file.readLine().trimmed();
        ++r.lines;
        if (line.isEmpty() || line.startsWith('#'))
            continue;
        QString why;
        const std::optional<runtime::CandumpLine> entry = runtime::parseCandumpLine(line, &why);
        if (!entry)
            throw ReplayInputError(QStringLiteral("%1: line %2: %3").arg(name).arg(r.lines).arg(why));
        if (r.firstUs < 0)
            r.firstUs = entry->epochUs;
        const devices::DecodeResult d = codec.decode(entry->frame, at(entry->epochUs));
        if (!d.accepted) {
            if (d.reason == devices::RejectReason::UnknownId) {
                ++r.otherFrames;
            } else {
                ++r.rejected;
                s.rejectedFrames.emplace_back(at(entry->epochUs), devices::controllerRejectReason(d.reason));
            }
            continue;
        }
        ++r.suitFrames;
        const control::TimeUs t = at(entry->epochUs);
        if (const auto *sks = std::get_if<control::SksSample>(&d.message)) {
            s.pressure.push_back({t, sks->pressureKpa});
        } else if (const auto *hb = std::get_if<devices::HostHeartbeat>(&d.message)) {
            const ControllerState now = representative(hb->state);
            if (r.host && representative(*r.host) != now)
                s.states.push_back({t, representative(*r.host), now});
            if (r.hostUs != t)
                r.hostBefore = r.host;
            r.host = hb->state;
            r.hostUs = t;
        } else if (const auto *cmd = std::get_if<devices::ReceivedCommand>(&d.message)) {
            const ActuatorMode mode = cmd->command.mode;
            // The host state the command was decided in: a heartbeat logged at the same instant
            // already tells the state the command put the controller in.
            const HostState host = (r.hostUs == t ? r.hostBefore : r.host).value_or(HostState::Disarmed);
            if (r.mode && *r.mode != mode) {
                if (mode == ActuatorMode::Position &&
                    (host == HostState::Disarmed || host == HostState::Starting))
                    s.actions.push_back({OperatorAction::Kind::Arm, t});
                else if (mode == ActuatorMode::Home && (host == HostState::Fault || host == HostState::EStop))
                    s.actions.push_back({OperatorAction::Kind::Acknowledge, t});
                else if (mode == ActuatorMode::Home)
                    s.actions.push_back({OperatorAction::Kind::Disarm, t});
            }
            r.mode = mode;
            s.commands.push_back({t, cmd->command});
        } else if (std::get_if<devices::EStop>(&d.message)) {
            if (s.actions.empty() || s.actions.back().kind != OperatorAction::Kind::EStop ||
                t - s.actions.back().timeUs > 500000)
                s.actions.push_back({OperatorAction::Kind::EStop, t});
        }
    }
    if (s.pressure.empty())
        throw ReplayInputError(
            QStringLiteral("%1: no SKS pressure frames (0x110) among %2 frames (%3 of other IDs, %4 "
                           "rejected by CRC or length): is this a log of the suit's bus?")
                .arg(name)
                .arg(r.suitFrames + r.otherFrames + r.rejected)
                .arg(r.otherFrames)
                .arg(r.rejected));
    if (s.pressure.size() > 1)
        s.framePeriodS = double(s.pressure.back().timeUs - s.pressure.front().timeUs) * 1e-6 /
                         double(s.pressure.size() - 1);
    s.parameters = control::ControllerParameters::loadBuiltIn().defaults();
    s.parametersSource = QStringLiteral("defaults: a frame log records no parameters (give --params)");
    s.notes << QStringLiteral("states from the 10 Hz host heartbeat: transitions are compared to within "
                              "one heartbeat period");
    return s;
}

} // namespace sare::replay
