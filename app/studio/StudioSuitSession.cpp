#include "app/studio/StudioSuitSession.h"

#include "core/control/AssistController.h"
#include "core/control/ControllerState.h"
#include "core/control/FaultCode.h"
#include "devices/SuitLinkThread.h"
#include "devices/sim/SimulatedSuit.h"

#include <QMetaObject>
#include <stdexcept>

namespace sare::studio {

namespace {
constexpr double kSecondsPerUs = 1e-6;
constexpr double kSessionLengthS = 30.0 * 24 * 3600; // the simulated worker lifts for a month

QString displayName(control::ControllerState state)
{
    switch (state) {
    case control::ControllerState::Disarmed: return QStringLiteral("Disarmed");
    case control::ControllerState::Armed: return QStringLiteral("Armed");
    case control::ControllerState::Following: return QStringLiteral("Following");
    case control::ControllerState::Assisting: return QStringLiteral("Assisting");
    case control::ControllerState::Fault: return QStringLiteral("Fault");
    case control::ControllerState::ReturningHome: return QStringLiteral("Returning home");
    case control::ControllerState::EStop: return QStringLiteral("E-stop");
    }
    return QStringLiteral("Unknown");
}
} // namespace

StudioSuitSession::StudioSuitSession(const QString &connection, devices::LiveSignals &live, QObject *parent)
    : QObject(parent), m_connection(connection), m_live(live)
{
    m_drainTimer.setInterval(33);
    connect(&m_drainTimer, &QTimer::timeout, this, &StudioSuitSession::drainHostRecords);
}

StudioSuitSession::~StudioSuitSession()
{
    stop();
}

bool StudioSuitSession::start(QString *error)
{
    devices::LinkSettings settings;
    try {
        settings = devices::LinkSettings::fromConnectionString(m_connection);
    } catch (const std::invalid_argument &e) {
        *error = QString::fromUtf8(e.what());
        return false;
    }
    settings.heartbeatIntervalMs = 0; // the controller host sends heartbeats by its clock

    if (settings.simulated) {
        sim::SimulatedSuitConfig config;
        config.busInterface = settings.interfaceName;
        config.subject.msamCoupled = true; // the worker wears the suit
        m_suit = new sim::SimulatedSuit(config, m_clock);
        m_suit->moveToThread(&m_simThread);
        m_simThread.setObjectName(QStringLiteral("simulated-suit"));
        m_simThread.start();
        bool connected = false;
        QString simError;
        QMetaObject::invokeMethod(
            m_suit, [&] { connected = m_suit->connectBus(3000, &simError); }, Qt::BlockingQueuedConnection);
        if (!connected) {
            *error = tr("simulated suit: %1").arg(simError);
            stop();
            return false;
        }
        QMetaObject::invokeMethod(
            m_suit, [this] { m_suit->startRealTime(kSessionLengthS); }, Qt::QueuedConnection);
    }

    m_linkThread = std::make_unique<devices::SuitLinkThread>(settings);
    devices::SuitLink *link = m_linkThread->link();
    m_host = std::make_unique<sim::ControlLoopHost>(*link, [this] { return m_clock.nowUs(); });
    m_host->setRecordQueue(&m_queue);
    link->setSampleSink(m_host.get());

    connect(link, &devices::SuitLink::stateChanged, this,
            [this](devices::SuitLink::State state, const QString &text) {
                QMutexLocker lock(&m_statusMutex);
                m_linkUp = state == devices::SuitLink::State::Connected;
                m_linkText = text;
            });
    connect(link, &devices::SuitLink::statisticsUpdated, this, [this](const devices::LinkStatistics &s) {
        QMutexLocker lock(&m_statusMutex);
        m_statistics = s;
    });

    m_serviceTimer = new QTimer;
    m_serviceTimer->setTimerType(Qt::PreciseTimer);
    m_serviceTimer->setInterval(2);
    m_serviceTimer->moveToThread(m_linkThread->thread());
    sim::ControlLoopHost *host = m_host.get();
    connect(m_serviceTimer, &QTimer::timeout, m_serviceTimer, [host] { host->service(); });
    m_linkThread->start();
    QMetaObject::invokeMethod(m_serviceTimer, qOverload<>(&QTimer::start), Qt::QueuedConnection);
    m_drainTimer.start();
    return true;
}

void StudioSuitSession::stop()
{
    m_drainTimer.stop();
    if (m_linkThread) {
        if (m_serviceTimer) {
            QMetaObject::invokeMethod(m_serviceTimer, &QTimer::stop, Qt::BlockingQueuedConnection);
            delete m_serviceTimer;
            m_serviceTimer = nullptr;
        }
        if (devices::SuitLink *link = m_linkThread->link())
            link->setSampleSink(nullptr);
        m_linkThread->stop();
        m_linkThread.reset();
    }
    m_host.reset();
    if (m_suit) {
        QMetaObject::invokeMethod(
            m_suit,
            [this] {
                m_suit->stop();
                m_suit->disconnectBus();
                delete m_suit;
            },
            Qt::BlockingQueuedConnection);
        m_suit = nullptr;
    }
    if (m_simThread.isRunning()) {
        m_simThread.quit();
        m_simThread.wait();
    }
}

void StudioSuitSession::drainHostRecords()
{
    m_sks.clear();
    m_status.clear();
    m_queue.drain(m_sks, m_status);
    for (const sim::HostSksRecord &r : m_sks) {
        const double t = double(r.timeUs) * kSecondsPerUs;
        m_live.pressureKpa.push(t, r.pressureKpa);
        m_live.strainPct.push(t, r.strainPct);
        m_live.curvaturePerM.push(t, r.curvaturePerM);
        m_live.lumbarFlexionDeg.push(t, r.lumbarFlexionDeg);
    }
    for (const sim::HostStatusRecord &r : m_status) {
        const double t = double(r.timeUs) * kSecondsPerUs;
        m_live.strokeMm.push(t, r.positionMm);
        m_live.thrustN.push(t, r.thrustN);
        m_live.linePressureMpa.push(t, r.linePressureMpa);
    }
}

void StudioSuitSession::requestArm()
{
    if (m_host)
        m_host->requestArm();
}

void StudioSuitSession::requestDisarm()
{
    if (m_host)
        m_host->requestDisarm();
}

void StudioSuitSession::requestAcknowledge()
{
    if (m_host)
        m_host->requestAcknowledge();
}

void StudioSuitSession::requestEmergencyStop()
{
    if (m_host)
        m_host->requestEmergencyStop();
}

double StudioSuitSession::activationThresholdKpa() const
{
    return control::ControllerSettings{}.activationPressureKpa;
}

ui::SuitStatusSnapshot StudioSuitSession::status() const
{
    ui::SuitStatusSnapshot s;
    {
        QMutexLocker lock(&m_statusMutex);
        s.linkUp = m_linkUp;
        s.linkText = m_linkText.isEmpty() ? m_connection : m_linkText;
        s.sksOnline = m_statistics.online(devices::NodeId::Sks);
        s.actuatorOnline = m_statistics.online(devices::NodeId::Actuator);
        s.busLoadPercent = 100.0 * m_statistics.busLoad;
        s.framesRejected = m_statistics.codec.rejectedTotal();
    }
    if (m_host) {
        s.controllerState = displayName(m_host->state());
        const control::FaultCode fault = m_host->latchedFault();
        if (fault != control::FaultCode::None)
            s.faultText = QString::fromLatin1(control::toString(fault));
        const control::OperatorRefusal refusal = m_host->lastRefusal();
        if (refusal != control::OperatorRefusal::None)
            s.lastRefusal = QString::fromLatin1(control::toString(refusal));
        const sim::LatencyHistogram latency = m_host->latency();
        if (latency.count() > 0)
            s.reactionP99Ms = double(latency.percentileUs(0.99)) / 1000.0;
    }
    return s;
}

} // namespace sare::studio
