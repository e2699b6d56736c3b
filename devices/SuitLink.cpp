#include "devices/SuitLink.h"

#include "devices/InProcessCanBus.h"
#include "devices/LinkLog.h"
#include "devices/MonotonicClock.h"
#include "devices/SocketCanInterface.h"
#include "devices/SuitProtocol.h"

#include <QCanBus>
#include <QThread>
#include <algorithm>

namespace sare::devices {

Q_LOGGING_CATEGORY(lcLink, "sare.link", QtWarningMsg)

using control::ActuatorStatus;
using control::SksSample;

namespace {

int nodeIndex(NodeId node)
{
    return static_cast<int>(node) - 1;
}

// Which node sent a decoded message (E-stop and identity carry it; others by frame table).
NodeId senderOf(const SuitMessage &message)
{
    struct Visitor {
        NodeId operator()(const SksSample &) const { return NodeId::Sks; }
        NodeId operator()(const ActuatorStatus &) const { return NodeId::Actuator; }
        NodeId operator()(const ReceivedCommand &) const { return NodeId::Host; }
        NodeId operator()(const HostHeartbeat &) const { return NodeId::Host; }
        NodeId operator()(const EStop &m) const { return m.source; }
        NodeId operator()(const NodeIdentity &m) const { return m.node; }
        NodeId operator()(const IdentityRequest &) const { return NodeId::Host; }
    };
    return std::visit(Visitor{}, message);
}

} // namespace

SuitLink::SuitLink(LinkSettings settings, QObject *parent)
    : QObject(parent), m_settings(std::move(settings)), m_reconnectTimer(this), m_connectTimeout(this),
      m_nodeCheckTimer(this), m_heartbeatTimer(this), m_identityTimer(this), m_statisticsTimer(this)
{
    m_reconnectTimer.setSingleShot(true);
    m_connectTimeout.setSingleShot(true);
    m_nodeCheckTimer.setTimerType(Qt::PreciseTimer);
    m_heartbeatTimer.setTimerType(Qt::PreciseTimer);
    connect(&m_reconnectTimer, &QTimer::timeout, this, &SuitLink::open);
    connect(&m_connectTimeout, &QTimer::timeout, this, &SuitLink::connectTimedOut);
    connect(&m_nodeCheckTimer, &QTimer::timeout, this, &SuitLink::checkNodes);
    connect(&m_heartbeatTimer, &QTimer::timeout, this, &SuitLink::sendHeartbeat);
    connect(&m_identityTimer, &QTimer::timeout, this, &SuitLink::sendIdentity);
    connect(&m_statisticsTimer, &QTimer::timeout, this, &SuitLink::publishStatistics);
    m_backoffMs = m_settings.reconnectInitialMs;
}

SuitLink::~SuitLink()
{
    dropDevice();
}

void SuitLink::open()
{
    m_wantOpen = true;
    if (m_device)
        return;
    m_nodeCheckTimer.start(std::max(5, m_settings.nodeTimeoutMs / 5));
    m_statisticsTimer.start(std::max(50, m_settings.statisticsIntervalMs));
    ++m_attempt;
    setState(m_everConnected ? State::Reconnecting : State::Connecting,
             QStringLiteral("connecting to %1 (attempt %2)").arg(m_settings.connectionString).arg(m_attempt));
    QString error;
    QCanBusDevice *device = createCanDevice(m_settings.plugin, m_settings.interfaceName, &error);
    if (!device) {
        handleLoss(QStringLiteral("cannot create %1 device '%2': %3")
                       .arg(m_settings.plugin, m_settings.interfaceName, error));
        return;
    }
    device->setParent(this);
    m_device = device;
    if (m_settings.plugin == QLatin1String("socketcan"))
        noteSocketCanInterface();
    connect(device, &QCanBusDevice::framesReceived, this, &SuitLink::readFrames);
    connect(device, &QCanBusDevice::stateChanged, this, &SuitLink::deviceStateChanged);
    connect(device, &QCanBusDevice::errorOccurred, this, &SuitLink::deviceError);
    if (!device->connectDevice()) {
        if (m_device == device) // not already handled through stateChanged/errorOccurred
            handleLoss(QStringLiteral("cannot connect: %1%2")
                           .arg(device->errorString(), m_interfaceNote.isEmpty()
                                                           ? QString()
                                                           : QStringLiteral(" (%1)").arg(m_interfaceNote)));
        return;
    }
    // Backends that connect synchronously (socketcan) are connected already.
    if (m_device == device && device->state() != QCanBusDevice::ConnectedState)
        m_connectTimeout.start(m_settings.connectTimeoutMs);
}

void SuitLink::close()
{
    m_wantOpen = false;
    m_reconnectTimer.stop();
    m_connectTimeout.stop();
    m_heartbeatTimer.stop();
    m_identityTimer.stop();
    m_nodeCheckTimer.stop();
    m_statisticsTimer.stop();
    dropDevice();
    for (NodeId node : {NodeId::Sks, NodeId::Actuator, NodeId::Host})
        if (m_online[nodeIndex(node)]) {
            m_online[nodeIndex(node)] = false;
            emit nodeOnlineChanged(node, false);
        }
    setState(State::Disconnected, QStringLiteral("disconnected from %1").arg(m_settings.connectionString));
}

void SuitLink::deviceStateChanged(QCanBusDevice::CanBusDeviceState deviceState)
{
    // Only the current device is connected to this slot (dropDevice() disconnects the old one).
    if (deviceState == QCanBusDevice::ConnectedState) {
        m_connectTimeout.stop();
        if (m_everConnected)
            ++m_statistics.reconnects;
        m_everConnected = true;
        m_backoffMs = m_settings.reconnectInitialMs;
        m_attempt = 0;
        m_codec.resetCounters(); // whatever was on the bus before is a fresh start now
        setState(State::Connected,
                 QStringLiteral("connected to %1%2")
                     .arg(m_settings.connectionString,
                          m_interfaceNote.isEmpty() ? QString() : QStringLiteral("; ") + m_interfaceNote));
        if (m_settings.heartbeatIntervalMs > 0 && m_settings.localNode == NodeId::Host) {
            m_heartbeatTimer.start(m_settings.heartbeatIntervalMs);
            sendHeartbeat();
        }
        if (m_settings.identityIntervalMs > 0)
            m_identityTimer.start(m_settings.identityIntervalMs);
        sendIdentity();
    } else if (deviceState == QCanBusDevice::UnconnectedState && m_device) {
        handleLoss(m_state.load() == State::Connected ? QStringLiteral("bus lost")
                                                      : QStringLiteral("connection failed"));
    }
}

void SuitLink::deviceError(QCanBusDevice::CanBusError error)
{
    ++m_statistics.busErrors;
    const QString text = m_device ? m_device->errorString() : QString();
    emit busError(text);
    if (error == QCanBusDevice::ConnectionError)
        handleLoss(QStringLiteral("connection error: %1").arg(text));
}

void SuitLink::noteSocketCanInterface()
{
    // createCanDevice leaves the bitrate to the system; what the kernel says of it is told here.
    const SocketCanInterfaceInfo info = SocketCanInterfaceInfo::inspect(m_settings.interfaceName);
    const QString note = info.note(m_settings.bitrateBitsPerSecond);
    if (note != m_interfaceNote && !note.isEmpty()) {
        // A wrong bitrate or a down interface is the operator's to fix; a vcan is only worth a note.
        if (info.isVirtual)
            qCInfo(lcLink, "%s", qUtf8Printable(note));
        else
            qCWarning(lcLink, "%s", qUtf8Printable(note));
    }
    m_interfaceNote = note;
}

void SuitLink::connectTimedOut()
{
    handleLoss(QStringLiteral("no connection within %1 ms").arg(m_settings.connectTimeoutMs));
}

void SuitLink::handleLoss(const QString &reason)
{
    m_connectTimeout.stop();
    m_heartbeatTimer.stop();
    m_identityTimer.stop();
    dropDevice();
    if (!m_wantOpen)
        return;
    const int delay = m_backoffMs;
    m_backoffMs = std::min(m_backoffMs * 2, m_settings.reconnectMaxMs);
    setState(State::Reconnecting, QStringLiteral("%1; reconnecting to %2 in %3 ms")
                                      .arg(reason, m_settings.connectionString)
                                      .arg(delay));
    m_reconnectTimer.start(delay);
}

void SuitLink::dropDevice()
{
    if (!m_device)
        return;
    QCanBusDevice *device = m_device;
    m_device = nullptr;
    device->disconnect(this);
    device->deleteLater(); // may be inside one of its own signals
}

void SuitLink::setState(State newState, const QString &text)
{
    m_state.store(newState);
    emit stateChanged(newState, text);
}

void SuitLink::drainReceived()
{
    readFrames();
}

void SuitLink::readFrames()
{
    while (m_device && m_device->framesAvailable())
        handleFrame(m_device->readFrame());
}

void SuitLink::handleFrame(const QCanBusFrame &frame)
{
    const control::TimeUs wallUs = monotonicNowUs();
    m_frameWallUs = wallUs;
    // The receive time the controller judges by: the frame's own stamp when its sender
    // keeps a timeline (a simulated node), else the host clock now.
    const control::TimeUs nowUs = m_settings.frameTimestamps ? frame.timeStamp().seconds() * 1'000'000 +
                                                                   frame.timeStamp().microSeconds()
                                                             : wallUs;
    m_frameUs = nowUs;
    if (SampleSink *sink = m_sink.load())
        sink->onRawFrame(frame, false, wallUs);
    if (frame.frameType() == QCanBusFrame::ErrorFrame) {
        ++m_statistics.busErrors;
        emit busError(m_device ? m_device->interpretErrorFrame(frame) : QString());
        return;
    }
    m_traffic.countRx(frame);
    const DecodeResult result = m_codec.decode(frame, nowUs);
    if (!result.accepted) {
        if (SampleSink *sink = m_sink.load())
            sink->onFrameRejected(result.reason, result.detail);
        emit frameRejected(result.reason, result.detail);
        return;
    }
    markSeen(senderOf(result.message), wallUs);
    dispatch(result.message);
}

void SuitLink::dispatch(const SuitMessage &message)
{
    SampleSink *sink = m_sink.load();
    if (const auto *m = std::get_if<SksSample>(&message)) {
        if (sink)
            sink->onSksSample(*m);
        emit sksSampleReceived(*m);
    } else if (const auto *m = std::get_if<ActuatorStatus>(&message)) {
        if (sink)
            sink->onActuatorStatus(*m);
        emit actuatorStatusReceived(*m);
    } else if (const auto *m = std::get_if<EStop>(&message)) {
        if (sink)
            sink->onEStop(*m);
        emit eStopReceived(*m);
    } else if (const auto *m = std::get_if<ReceivedCommand>(&message)) {
        if (sink)
            sink->onCommand(*m);
        emit commandReceived(*m);
    } else if (const auto *m = std::get_if<HostHeartbeat>(&message)) {
        if (sink)
            sink->onHeartbeat(*m);
        emit heartbeatReceived(*m);
    } else if (const auto *m = std::get_if<NodeIdentity>(&message)) {
        emit identityReceived(*m);
    } else if (const auto *m = std::get_if<IdentityRequest>(&message)) {
        if (m->targetNode == kAllNodes || m->targetNode == static_cast<std::uint8_t>(m_settings.localNode))
            sendIdentity();
    }
}

void SuitLink::markSeen(NodeId node, control::TimeUs nowUs)
{
    if (node == m_settings.localNode)
        return;
    const int i = nodeIndex(node);
    m_lastSeenUs[i] = nowUs;
    if (!m_online[i]) {
        m_online[i] = true;
        if (SampleSink *sink = m_sink.load())
            sink->onNodeOnlineChanged(node, true);
        emit nodeOnlineChanged(node, true);
    }
}

void SuitLink::checkNodes()
{
    const control::TimeUs nowUs = monotonicNowUs();
    const control::TimeUs timeoutUs = control::TimeUs(m_settings.nodeTimeoutMs) * 1000;
    for (NodeId node : {NodeId::Sks, NodeId::Actuator, NodeId::Host}) {
        const int i = nodeIndex(node);
        if (!m_online[i] || nowUs - m_lastSeenUs[i] <= timeoutUs)
            continue;
        m_online[i] = false;
        // Its frames start a fresh counter sequence when it comes back.
        for (const CanFrameSpec &f : suitFrames())
            if (f.sender == static_cast<std::uint8_t>(node) || f.sender == kAnySender)
                m_codec.resetCounters(f.id);
        if (SampleSink *sink = m_sink.load())
            sink->onNodeOnlineChanged(node, false);
        emit nodeOnlineChanged(node, false);
    }
}

void SuitLink::publishStatistics()
{
    const control::TimeUs nowUs = monotonicNowUs();
    m_statistics.atUs = nowUs;
    m_statistics.codec = m_codec.counters();
    m_statistics.nodeOnline = m_online;
    m_traffic.snapshot(nowUs, m_settings.bitrateBitsPerSecond, m_statistics);
    emit statisticsUpdated(m_statistics);
}

bool SuitLink::writeFrame(const QCanBusFrame &frame)
{
    if (!m_device || m_device->state() != QCanBusDevice::ConnectedState) {
        ++m_statistics.txDropped;
        return false;
    }
    if (!m_device->writeFrame(frame)) {
        ++m_statistics.txFailed;
        return false;
    }
    m_traffic.countTx(frame);
    if (SampleSink *sink = m_sink.load())
        sink->onRawFrame(frame, true, monotonicNowUs());
    return true;
}

void SuitLink::writeMessage(const OutgoingMessage &message)
{
    // Encoding throws for values outside the protocol's ranges: a caller's bug, reported
    // as a bus error instead of taking the link thread down.
    try {
        writeFrame(std::visit([this](const auto &m) { return m_codec.encode(m); }, message));
    } catch (const std::invalid_argument &e) {
        ++m_statistics.txFailed;
        emit busError(QStringLiteral("not sent: %1").arg(QString::fromUtf8(e.what())));
    }
}

void SuitLink::send(const OutgoingMessage &message)
{
    if (QThread::currentThread() == thread()) {
        writeMessage(message);
        return;
    }
    QMetaObject::invokeMethod(
        this, [this, message] { writeMessage(message); }, Qt::QueuedConnection);
}

void SuitLink::sendCommand(const control::ActuatorCommand &command)
{
    send(command);
}

void SuitLink::sendEStop(EStopReason reason)
{
    send(EStop{0, m_settings.localNode, reason});
}

void SuitLink::sendHeartbeat()
{
    send(HostHeartbeat{0, m_hostState.load()});
}

void SuitLink::requestIdentity(std::uint8_t targetNode)
{
    send(IdentityRequest{0, targetNode});
}

void SuitLink::sendIdentity()
{
    NodeIdentity identity = m_settings.localIdentity;
    identity.node = m_settings.localNode;
    send(identity);
}

} // namespace sare::devices
