#include "app/cli/SessionReport.h"

#include "devices/SocketCanInterface.h"
#include "devices/SuitProtocol.h"

#include <QJsonArray>

namespace sare::cli {

namespace {

QString linkStateName(devices::SuitLink::State state)
{
    switch (state) {
    case devices::SuitLink::State::Disconnected: return QStringLiteral("disconnected");
    case devices::SuitLink::State::Connecting: return QStringLiteral("connecting");
    case devices::SuitLink::State::Connected: return QStringLiteral("connected");
    case devices::SuitLink::State::Reconnecting: return QStringLiteral("reconnecting");
    }
    return QStringLiteral("unknown");
}

QString hexId(std::uint32_t id)
{
    return QStringLiteral("0x%1").arg(id, 3, 16, QLatin1Char('0'));
}

// Frames the node sent, and their rate over the last statistics period.
QJsonObject nodeJson(const devices::LinkStatistics &s, devices::NodeId node)
{
    std::uint64_t frames = 0;
    double rate = 0.0;
    for (const auto &[id, traffic] : s.perFrameId) {
        const devices::CanFrameSpec *spec = devices::findFrame(id);
        if (spec && spec->sender == static_cast<std::uint8_t>(node)) {
            frames += traffic.rxFrames;
            rate += traffic.rxRateHz;
        }
    }
    return QJsonObject{{QStringLiteral("online"), s.online(node)},
                       {QStringLiteral("rx_frames"), double(frames)},
                       {QStringLiteral("rx_rate_hz"), rate}};
}

} // namespace

QJsonObject sessionReportJson(const runtime::SuitSession &session, control::TimeUs originUs)
{
    const runtime::SessionStatus st = session.status();
    const devices::LinkStatistics &s = st.statistics;
    QJsonObject o;
    o[QStringLiteral("connection")] = session.linkSettings().connectionString;
    o[QStringLiteral("link_state")] = linkStateName(st.linkState);
    o[QStringLiteral("link_text")] = st.linkText;
    if (session.linkSettings().plugin == QLatin1String("socketcan")) {
        const auto info = devices::SocketCanInterfaceInfo::inspect(session.linkSettings().interfaceName);
        o[QStringLiteral("interface")] =
            QJsonObject{{QStringLiteral("name"), info.name},
                        {QStringLiteral("exists"), info.exists},
                        {QStringLiteral("up"), info.up},
                        {QStringLiteral("virtual"), info.isVirtual},
                        {QStringLiteral("bitrate"), info.bitrate},
                        {QStringLiteral("expected_bitrate"), session.linkSettings().bitrateBitsPerSecond},
                        {QStringLiteral("tx_queue_len"), info.txQueueLength},
                        {QStringLiteral("note"), info.note(session.linkSettings().bitrateBitsPerSecond)}};
    }
    o[QStringLiteral("nodes")] =
        QJsonObject{{QStringLiteral("sks"), nodeJson(s, devices::NodeId::Sks)},
                    {QStringLiteral("actuator"), nodeJson(s, devices::NodeId::Actuator)}};
    std::uint64_t rx = 0;
    QJsonArray frames;
    for (const auto &[id, traffic] : s.perFrameId) {
        rx += traffic.rxFrames;
        const devices::CanFrameSpec *spec = devices::findFrame(id);
        frames.append(
            QJsonObject{{QStringLiteral("id"), hexId(id)},
                        {QStringLiteral("name"), spec ? QString::fromLatin1(spec->name) : QString()},
                        {QStringLiteral("rx"), double(traffic.rxFrames)},
                        {QStringLiteral("tx"), double(traffic.txFrames)},
                        {QStringLiteral("rx_rate_hz"), traffic.rxRateHz},
                        {QStringLiteral("tx_rate_hz"), traffic.txRateHz}});
    }
    o[QStringLiteral("frames")] = frames;
    o[QStringLiteral("frames_received")] = double(rx);
    o[QStringLiteral("frames_rejected")] = double(s.codec.rejectedTotal());
    o[QStringLiteral("frames_lost")] = double(s.codec.lostFrames);
    o[QStringLiteral("tx_failed")] = double(s.txFailed);
    o[QStringLiteral("tx_dropped")] = double(s.txDropped);
    o[QStringLiteral("bus_errors")] = double(s.busErrors);
    o[QStringLiteral("reconnects")] = double(s.reconnects);
    o[QStringLiteral("bus_load")] = s.busLoad;
    o[QStringLiteral("controller_state")] = QLatin1String(control::toString(st.controllerState));
    o[QStringLiteral("latched_fault")] = QLatin1String(control::toString(st.latchedFault));
    QJsonArray transitions;
    for (const control::StateTransition &t : session.transitions())
        transitions.append(transitionJson(t, originUs, QStringLiteral("at_s")));
    o[QStringLiteral("transitions")] = transitions;
    QJsonArray faults;
    for (const runtime::SessionFault &f : session.faults())
        faults.append(QJsonObject{{QStringLiteral("code"), f.code},
                                  {QStringLiteral("description"), f.description},
                                  {QStringLiteral("at_s"), double(f.atUs - originUs) * 1e-6},
                                  {QStringLiteral("value"), f.record.value},
                                  {QStringLiteral("limit"), f.record.limit}});
    o[QStringLiteral("faults")] = faults;
    o[QStringLiteral("host_stalls")] = double(st.hostStalls);
    o[QStringLiteral("realtime")] = realTimeJson(st.realTime); // the link thread's
    o[QStringLiteral("rings_dropped")] =
        QJsonObject{{QStringLiteral("recorder"), double(st.recordDropped)},
                    {QStringLiteral("frame_log"), double(st.frameLogDropped)},
                    {QStringLiteral("events"), double(st.eventsDropped)}};
    return o;
}

QJsonObject realTimeJson(const runtime::RealTimeGrant &g)
{
    QJsonObject o;
    o[QStringLiteral("requested")] = g.requested;
    o[QStringLiteral("granted")] = g.granted;
    o[QStringLiteral("policy")] = g.policy;
    o[QStringLiteral("priority")] = g.priority;
    o[QStringLiteral("memory_locked")] = g.memoryLocked;
    o[QStringLiteral("reason")] = g.reason;
    return o;
}

QJsonObject transitionJson(const control::StateTransition &t, control::TimeUs originUs,
                           const QString &timeKey)
{
    QJsonObject j{{timeKey, double(t.timeUs - originUs) * 1e-6},
                  {QStringLiteral("from"), QLatin1String(control::toString(t.from))},
                  {QStringLiteral("to"), QLatin1String(control::toString(t.to))},
                  {QStringLiteral("reason"), QLatin1String(control::toString(t.reason))}};
    if (t.fault != control::FaultCode::None)
        j[QStringLiteral("fault")] = QLatin1String(control::toString(t.fault));
    return j;
}

QString sessionReportText(const QJsonObject &o)
{
    const QJsonObject sks = o[QStringLiteral("nodes")][QStringLiteral("sks")].toObject();
    const QJsonObject act = o[QStringLiteral("nodes")][QStringLiteral("actuator")].toObject();
    const auto node = [](const QJsonObject &n) {
        return QStringLiteral("%1, %2 frames")
            .arg(n[QStringLiteral("online")].toBool() ? QStringLiteral("online") : QStringLiteral("OFFLINE"))
            .arg(n[QStringLiteral("rx_frames")].toInteger());
    };
    QString text =
        QStringLiteral("link: %1 (%2)\n")
            .arg(o[QStringLiteral("link_state")].toString(), o[QStringLiteral("link_text")].toString());
    text += QStringLiteral("SKS node: %1; actuator node: %2\n").arg(node(sks), node(act));
    text +=
        QStringLiteral("frames received %1, rejected %2, send failures %3, bus errors %4, reconnects %5\n")
            .arg(o[QStringLiteral("frames_received")].toInteger())
            .arg(o[QStringLiteral("frames_rejected")].toInteger())
            .arg(o[QStringLiteral("tx_failed")].toInteger() + o[QStringLiteral("tx_dropped")].toInteger())
            .arg(o[QStringLiteral("bus_errors")].toInteger())
            .arg(o[QStringLiteral("reconnects")].toInteger());
    text += QStringLiteral("controller: %1, %2 transitions, %3 faults, %4 host stalls")
                .arg(o[QStringLiteral("controller_state")].toString())
                .arg(o[QStringLiteral("transitions")].toArray().size())
                .arg(o[QStringLiteral("faults")].toArray().size())
                .arg(o[QStringLiteral("host_stalls")].toInteger());
    return text;
}

} // namespace sare::cli
