#include "devices/runtime/SuitSession.h"

#include "core/control/SettingsFields.h"
#include "devices/SuitLinkThread.h"
#include "devices/runtime/SessionWriter.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <stdexcept>
#include <utility>

namespace sare::runtime {

using control::ControllerState;

namespace {
constexpr int kServiceIntervalMs = 2;
constexpr int kEventIntervalMs = 50;
constexpr int kWriterIntervalMs = 20;
} // namespace

SuitSession::SuitSession(SessionOptions options, QObject *parent)
    : QObject(parent), m_options(std::move(options)), m_time(m_options.time ? m_options.time : &m_monotonic),
      m_active(m_options.settings)
{
    qRegisterMetaType<SessionFault>();
    m_eventTimer.setInterval(kEventIntervalMs);
    connect(&m_eventTimer, &QTimer::timeout, this, &SuitSession::pollEvents);
    m_writerThread.setObjectName(QStringLiteral("session-writer"));
    m_peerThread.setObjectName(QStringLiteral("simulated-suit"));
}

SuitSession::~SuitSession()
{
    disconnectSuit();
}

bool SuitSession::connectSuit(QString *error)
{
    if (m_loop)
        return true;
    try {
        m_linkSettings = devices::LinkSettings::fromConnectionString(m_options.connection);
    } catch (const std::invalid_argument &e) {
        if (error)
            *error = QString::fromUtf8(e.what());
        return false;
    }
    if (m_linkSettings.simulated && !m_options.peer) {
        if (error)
            *error = tr("connection '%1' is a simulated suit, but none was given").arg(m_options.connection);
        return false;
    }
    if (m_linkSettings.exclusivePort > 0 && !m_portClaim.claim(m_linkSettings.exclusivePort, error))
        return false;
    m_linkSettings.heartbeatIntervalMs = 0; // the control loop sends heartbeats by its own clock
    m_linkSettings.statisticsIntervalMs = m_options.statisticsIntervalMs;
    m_realTimeGrant = RealTimeScheduling::notRequested(
        m_options.linkOnCallerThread ? tr("not requested: the link runs on the caller's thread")
                                     : tr("not requested"));

    m_writer = new SessionWriter(m_recordRing, &m_auxRing, m_frameRing, *m_time, kWriterIntervalMs);
    m_writer->setClockAdvancesFile(!m_options.clockIsSimulated);
    m_writer->moveToThread(&m_writerThread);
    m_writerThread.start();
    QMetaObject::invokeMethod(m_writer, &SessionWriter::start, Qt::QueuedConnection);

    // The peer opens the bus first: with virtualcan the first device serves the port.
    if (SuitPeer *peer = m_options.peer) {
        bool attached = false;
        QString peerError;
        if (m_options.lockstep) {
            attached = peer->attachBus(m_linkSettings.plugin, m_linkSettings.interfaceName, &peerError);
        } else {
            peer->peerObject()->moveToThread(&m_peerThread);
            m_peerThread.start(QThread::TimeCriticalPriority);
            QMetaObject::invokeMethod(
                peer->peerObject(),
                [&] {
                    attached =
                        peer->attachBus(m_linkSettings.plugin, m_linkSettings.interfaceName, &peerError);
                },
                Qt::BlockingQueuedConnection);
        }
        m_peerAttached = attached;
        if (!attached) {
            if (error)
                *error = peerError;
            disconnectSuit();
            return false;
        }
    }

    devices::SuitLink *link = nullptr;
    if (m_options.linkOnCallerThread) {
        m_callerLink = std::make_unique<devices::SuitLink>(m_linkSettings);
        link = m_callerLink.get();
    } else {
        m_linkThread = std::make_unique<devices::SuitLinkThread>(m_linkSettings);
        link = m_linkThread->link();
    }
    ControlLoopConfig config;
    config.settings = m_options.settings;
    config.frameTimestamps = m_linkSettings.frameTimestamps;
    config.spine = m_options.spine;
    ControlOutputs outputs{m_options.live, &m_recordRing, &m_frameRing, &m_eventRing};
    m_loop = std::make_unique<ControlLoop>(*link, *m_time, config, outputs);
    link->setSampleSink(m_loop.get());
    connect(link, &devices::SuitLink::stateChanged, this,
            [this](devices::SuitLink::State state, const QString &text) {
                m_linkState = state;
                m_linkText = text;
                emit linkStateChanged(state, text);
            });
    connect(link, &devices::SuitLink::statisticsUpdated, this,
            [this](const devices::LinkStatistics &s) { m_statistics = s; });

    m_serviceTimer = new QTimer;
    m_serviceTimer->setTimerType(Qt::PreciseTimer);
    m_serviceTimer->setInterval(kServiceIntervalMs);
    ControlLoop *loop = m_loop.get();
    connect(m_serviceTimer, &QTimer::timeout, m_serviceTimer, [loop] { loop->service(); });
    if (m_callerLink) {
        m_callerLink->open();
        m_serviceTimer->start();
    } else {
        m_serviceTimer->moveToThread(m_linkThread->thread());
        m_linkThread->start();
        QMetaObject::invokeMethod(m_serviceTimer, qOverload<>(&QTimer::start), Qt::QueuedConnection);
        RealTimeRequest request;
        request.enabled = m_options.realTimeScheduling;
        QMetaObject::invokeMethod( // on the link thread: the policy is the calling thread's
            m_serviceTimer, [this, request] { m_realTime = std::make_unique<RealTimeScheduling>(request); },
            Qt::BlockingQueuedConnection);
        m_realTimeGrant = m_realTime->grant();
    }

    if (m_options.peer && !m_options.lockstep)
        QMetaObject::invokeMethod(
            m_options.peer->peerObject(), [peer = m_options.peer] { peer->startRealTime(); },
            Qt::QueuedConnection);
    m_eventTimer.start();
    return true;
}

void SuitSession::disconnectSuit()
{
    m_eventTimer.stop();
    if (m_recording)
        stopRecording(nullptr);
    if (m_writer && m_writer->frameLog().isOpen())
        stopFrameLog(nullptr);
    if (m_callerLink) {
        delete m_serviceTimer;
        m_serviceTimer = nullptr;
        m_callerLink->setSampleSink(nullptr);
        m_callerLink->close();
        m_callerLink.reset();
    }
    if (m_linkThread) {
        if (QTimer *timer = std::exchange(m_serviceTimer, nullptr); timer && m_linkThread->link())
            // Stopped and deleted on the link thread, where it is registered and fires.
            QMetaObject::invokeMethod(
                m_linkThread->link(), [timer] { delete timer; }, Qt::BlockingQueuedConnection);
        if (devices::SuitLink *link = m_linkThread->link())
            link->setSampleSink(nullptr);
        m_linkThread->stop();
        m_linkThread.reset();
        m_realTime.reset(); // the memory lock, if this session held the last one
    }
    if (m_loop) {
        pollEvents(); // the last transitions
        m_loop.reset();
    }
    if (SuitPeer *peer = m_options.peer; peer && m_peerAttached) {
        if (m_options.lockstep) {
            peer->detachBus();
        } else {
            QThread *owner = thread();
            QMetaObject::invokeMethod(
                peer->peerObject(),
                [peer, owner] {
                    peer->detachBus();
                    peer->peerObject()->moveToThread(owner);
                },
                Qt::BlockingQueuedConnection);
        }
        m_peerAttached = false;
    }
    if (m_peerThread.isRunning()) {
        m_peerThread.quit();
        m_peerThread.wait();
    }
    if (m_writer) {
        QMetaObject::invokeMethod(m_writer, &SessionWriter::stop, Qt::BlockingQueuedConnection);
        m_writerThread.quit();
        m_writerThread.wait();
        delete m_writer;
        m_writer = nullptr;
    }
    m_portClaim.release();
    m_linkState = devices::SuitLink::State::Disconnected;
}

void SuitSession::arm(control::ArmMode mode)
{
    if (m_loop)
        m_loop->requestArm(mode);
}

void SuitSession::disarm()
{
    if (m_loop)
        m_loop->requestDisarm();
}

void SuitSession::acknowledge()
{
    if (m_loop)
        m_loop->requestAcknowledge();
}

void SuitSession::emergencyStop()
{
    if (m_loop)
        m_loop->requestEmergencyStop();
}

std::uint32_t SuitSession::applySettings(const control::ControllerSettings &settings)
{
    const std::uint32_t id = m_nextRequest++;
    if (!m_loop) {
        m_active = settings; // applied when the session connects
        m_options.settings = settings;
        emit settingsApplied(id, settings);
        return id;
    }
    m_pendingSettings.emplace_back(id, settings);
    ControlLoop *loop = m_loop.get();
    QMetaObject::invokeMethod(
        m_serviceTimer, [loop, settings, id] { loop->applySettings(settings, id); }, Qt::QueuedConnection);
    return id;
}

void SuitSession::drainWriterNow()
{
    if (m_writer)
        QMetaObject::invokeMethod(m_writer, &SessionWriter::drainNow, Qt::BlockingQueuedConnection);
}

void SuitSession::serviceNow()
{
    if (m_loop && m_callerLink)
        m_loop->service();
}

bool SuitSession::lockstepSettled(std::uint64_t peerFramesSent, std::uint64_t peerAnswersReceived) const
{
    if (!m_loop)
        return true;
    const auto roomy = [](const auto &ring) { return ring.size() < ring.capacity() / 2; };
    return m_loop->framesHandled() >= peerFramesSent && peerAnswersReceived >= m_loop->framesWritten() &&
           roomy(m_recordRing) && roomy(m_auxRing) && roomy(m_frameRing);
}

void SuitSession::pollEvents()
{
    m_eventRing.consume([this](const ControlEvent &e) { handleEvent(e); });
}

void SuitSession::handleEvent(const ControlEvent &e)
{
    switch (e.kind) {
    case ControlEvent::Kind::Transition: {
        m_transitions.push_back(e.transition);
        const ControllerState to = e.transition.to;
        if (to == ControllerState::Fault || to == ControllerState::EStop) {
            SessionFault f;
            f.record = e.fault;
            if (f.record.code == control::FaultCode::None)
                f.record.code = e.transition.fault;
            f.atUs = e.transition.timeUs;
            f.code = QString::fromLatin1(control::toString(f.record.code));
            f.description = QString::fromLatin1(control::describe(f.record.code));
            m_faults.push_back(f);
            emit faultRaised(f);
        }
        emit controllerStateChanged(to);
        break;
    }
    case ControlEvent::Kind::HostStall: emit hostStalled(e.stallMs); break;
    case ControlEvent::Kind::SettingsApplied:
    case ControlEvent::Kind::SettingsRefused: {
        control::ControllerSettings settings = m_active;
        for (auto it = m_pendingSettings.begin(); it != m_pendingSettings.end(); ++it)
            if (it->first == e.requestId) {
                settings = it->second;
                m_pendingSettings.erase(it);
                break;
            }
        if (e.kind == ControlEvent::Kind::SettingsApplied) {
            if (m_recording) // the recording states what it ran with from here (sare replay)
                for (const QString &text : parameterChangeAnnotations(m_active, settings))
                    markAt(e.timeUs, text);
            m_active = settings;
            emit settingsApplied(e.requestId, settings);
        } else {
            QStringList fields;
            const auto table = control::settingFields();
            for (std::size_t i = 0; i < table.size(); ++i)
                if (e.settingsMask & (control::SettingsMask(1) << i))
                    fields << QLatin1String(table[i].key);
            emit settingsRefused(e.requestId, fields);
        }
        break;
    }
    }
}

SessionStatus SuitSession::status() const
{
    SessionStatus s;
    s.linkState = m_linkState;
    s.linkText = m_linkText;
    s.statistics = m_statistics;
    s.recording = m_recording;
    s.recordingPath = m_recordingPath;
    s.recordDropped = m_recordRing.dropped() + m_auxRing.dropped();
    s.frameLogDropped = m_frameRing.dropped();
    s.eventsDropped = m_eventRing.dropped();
    s.realTime = m_realTimeGrant;
    if (m_loop) {
        s.controllerState = m_loop->state();
        s.latchedFault = m_loop->latchedFault();
        s.lastRefusal = m_loop->lastRefusal();
        s.hostStalls = m_loop->hostStalls();
    }
    if (m_options.live)
        for (const devices::LiveSignalBuffer *b :
             {&m_options.live->pressureKpa, &m_options.live->strokeMm, &m_options.live->thrustN})
            s.liveDropped += b->droppedForConsumer();
    return s;
}

LatencyHistogram SuitSession::latency() const
{
    return m_loop ? m_loop->latency() : LatencyHistogram();
}

} // namespace sare::runtime
