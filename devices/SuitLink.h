#pragma once
// The host's link to the suit bus: a worker QObject that lives on its own QThread (see
// SuitLinkThread), in the manner of QGroundControl's LinkInterface. It owns the
// QCanBusDevice and a FrameCodec, decodes every frame with a monotonic receive stamp, calls
// the SampleSink on the link thread, then emits Qt signals for everyone else (queued to their
// threads). It tracks which nodes are alive, counts traffic and errors, and reconnects with
// backoff when the bus goes away.
//
// Thread rules: the send*() and setters below may be called from any thread; on the link
// thread they write at once, elsewhere they are queued to it. open()/close() run on the link
// thread (SuitLinkThread queues them).

#include "devices/FrameCodec.h"
#include "devices/LinkSettings.h"
#include "devices/LinkStatistics.h"
#include "devices/SampleSink.h"
#include "devices/SuitMessages.h"

#include <QCanBusDevice>
#include <QObject>
#include <QPointer>
#include <QTimer>
#include <array>
#include <atomic>
#include <variant>

namespace sare::devices {

using OutgoingMessage = std::variant<control::SksSample, control::ActuatorCommand, control::ActuatorStatus,
                                     HostHeartbeat, EStop, NodeIdentity, IdentityRequest>;

class SuitLink : public QObject {
    Q_OBJECT
public:
    enum class State { Disconnected, Connecting, Connected, Reconnecting };
    Q_ENUM(State)

    explicit SuitLink(LinkSettings settings, QObject *parent = nullptr);
    ~SuitLink() override;

    const LinkSettings &settings() const { return m_settings; } // immutable: safe from any thread
    State state() const { return m_state.load(); }

    // The synchronous hook, called on the link thread; nullptr removes it. The sink must
    // outlive the link or be removed first.
    void setSampleSink(SampleSink *sink) { m_sink.store(sink); }

    void sendCommand(const control::ActuatorCommand &command);
    void sendEStop(EStopReason reason); // from settings().localNode
    void sendHeartbeat();               // one heartbeat now, with the current host state
    void setHostState(HostState state) { m_hostState.store(state); }
    void requestIdentity(std::uint8_t targetNode = kAllNodes);
    void send(const OutgoingMessage &message); // any protocol message (simulated nodes)

    // Link thread only: reads every frame the device already holds (so timeouts are judged
    // after them), and the host clock at which the frame being handled was read.
    void drainReceived();
    // Link thread only: the receive path of one frame as read from the device (decode, sink,
    // signals). readFrames() calls it per frame; tests drive it directly.
    void handleFrame(const QCanBusFrame &frame);
    control::TimeUs frameReadWallUs() const { return m_frameWallUs; }
    control::TimeUs frameReceivedUs() const { return m_frameUs; } // the time it is judged at

public Q_SLOTS:
    void open();  // link thread: connect, and keep reconnecting until close()
    void close(); // link thread: disconnect, stop retrying

Q_SIGNALS:
    void stateChanged(sare::devices::SuitLink::State state, const QString &text);
    void nodeOnlineChanged(sare::devices::NodeId node, bool online);
    void sksSampleReceived(const sare::control::SksSample &sample);
    void actuatorStatusReceived(const sare::control::ActuatorStatus &status);
    void commandReceived(const sare::devices::ReceivedCommand &command);
    void heartbeatReceived(const sare::devices::HostHeartbeat &heartbeat);
    void eStopReceived(const sare::devices::EStop &stop);
    void identityReceived(const sare::devices::NodeIdentity &identity);
    void frameRejected(sare::devices::RejectReason reason, const QString &detail);
    void busError(const QString &text);
    void statisticsUpdated(const sare::devices::LinkStatistics &statistics);

private:
    void noteSocketCanInterface();
    void writeMessage(const OutgoingMessage &message);
    bool writeFrame(const QCanBusFrame &frame);
    void readFrames();
    void dispatch(const SuitMessage &message);
    void markSeen(NodeId node, control::TimeUs nowUs);
    void checkNodes();
    void publishStatistics();
    void deviceStateChanged(QCanBusDevice::CanBusDeviceState state);
    void deviceError(QCanBusDevice::CanBusError error);
    void connectTimedOut();
    void handleLoss(const QString &reason);
    void dropDevice();
    void setState(State state, const QString &text);
    void sendIdentity();

    const LinkSettings m_settings;
    std::atomic<State> m_state{State::Disconnected};
    std::atomic<SampleSink *> m_sink{nullptr};
    std::atomic<HostState> m_hostState{HostState::Starting};

    // Link-thread state.
    QPointer<QCanBusDevice> m_device;
    FrameCodec m_codec;
    TrafficMeter m_traffic;
    LinkStatistics m_statistics;
    bool m_wantOpen = false;
    bool m_everConnected = false;
    int m_backoffMs = 0;
    int m_attempt = 0;
    QString m_interfaceNote; // socketcan: what the kernel says of the interface (SocketCanInterface.h)
    control::TimeUs m_frameWallUs = 0;
    control::TimeUs m_frameUs = 0;
    std::array<control::TimeUs, kNodeCount> m_lastSeenUs{};
    std::array<bool, kNodeCount> m_online{};
    QTimer m_reconnectTimer;
    QTimer m_connectTimeout;
    QTimer m_nodeCheckTimer;
    QTimer m_heartbeatTimer;
    QTimer m_identityTimer;
    QTimer m_statisticsTimer;
};

} // namespace sare::devices

Q_DECLARE_METATYPE(sare::control::SksSample)
Q_DECLARE_METATYPE(sare::control::ActuatorStatus)
Q_DECLARE_METATYPE(sare::devices::ReceivedCommand)
Q_DECLARE_METATYPE(sare::devices::HostHeartbeat)
Q_DECLARE_METATYPE(sare::devices::EStop)
Q_DECLARE_METATYPE(sare::devices::NodeIdentity)
