#include "devices/sim/ClosedLoopRun.h"

#include "devices/LinkSettings.h"
#include "devices/MonotonicClock.h"
#include "devices/SuitLinkThread.h"
#include "devices/sim/ControlLoopHost.h"
#include "devices/sim/SimulatedSuit.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QThread>
#include <QTimer>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace sare::sim {

using control::ControllerState;
using control::TimeUs;

namespace {

// Pumps the calling thread's events (the virtualcan relay lives there) until done() or timeout.
template <typename Done> bool pumpUntil(Done done, int timeoutMs)
{
    QElapsedTimer waited;
    waited.start();
    while (!done()) {
        if (waited.elapsed() > timeoutMs)
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        QThread::usleep(200);
    }
    return true;
}

// Forwards to the recorder and plays the operator: arms assisted scenarios.
class RunObserver : public SuitObserver {
public:
    RunObserver(ClosedLoopRecorder &recorder, ControlLoopHost &host, const ClosedLoopOptions &options)
        : m_recorder(recorder), m_host(host), m_options(options)
    {
    }
    void onStep(const SuitStep &step) override
    {
        m_recorder.onStep(step);
        const double timeS = double(step.timeUs) * 1e-6;
        if (isAssisted(m_options.scenario) && !m_armed && timeS >= m_options.armAtS) {
            if (m_host.state() != ControllerState::Disarmed)
                m_armed = true;
            else if (step.timeUs - m_lastArmRequestUs >= 200'000) {
                m_host.requestArm();
                m_lastArmRequestUs = step.timeUs;
            }
        }
        if (++m_steps % 100 == 0)
            m_recorder.addTransitions(m_host.takeTransitions());
    }
    void onFaultInjected(const ScheduledFault &f, TimeUs t) override { m_recorder.onFaultInjected(f, t); }
    void onLiftStarted(int i, TimeUs t) override { m_recorder.onLiftStarted(i, t); }
    void onLiftEnded(int i, TimeUs t) override { m_recorder.onLiftEnded(i, t); }

private:
    ClosedLoopRecorder &m_recorder;
    ControlLoopHost &m_host;
    const ClosedLoopOptions &m_options;
    bool m_armed = false;
    TimeUs m_lastArmRequestUs = -1'000'000;
    std::int64_t m_steps = 0;
};

SimulatedSuitConfig suitConfigFor(const ClosedLoopOptions &o)
{
    SimulatedSuitConfig c;
    c.busInterface = QStringLiteral("tcp://127.0.0.1:%1/can0").arg(o.port);
    c.subject.profile = SubjectProfile::fromSeed(o.subjectSeed);
    c.subject.handLoadKg = isLoaded(o.scenario) ? kScenarioLoadKg : 0.0;
    c.subject.msamCoupled = isAssisted(o.scenario);
    c.subject.lifts.startDelayS = o.firstLiftAtS;
    c.sks.seed = o.subjectSeed;
    c.sks.sampleRateHz = o.sksRateHz;
    c.emg.seed = o.subjectSeed;
    if (o.emgArtefacts) {
        c.emg.mainsAmplitudeV = 10e-6;
        c.emg.ecgAmplitudeV = 40e-6;
    }
    c.faults = o.faults;
    return c;
}

std::uint64_t total(const devices::LinkStatistics &s, bool rx)
{
    std::uint64_t n = 0;
    for (const auto &[id, traffic] : s.perFrameId)
        n += rx ? traffic.rxFrames : traffic.txFrames;
    return n;
}

} // namespace

ClosedLoopResult runClosedLoop(const ClosedLoopOptions &options)
{
    if (!(options.durationS > 0))
        throw std::runtime_error("closed loop: duration must be positive");
    if (options.port < 1 || options.port > 65535)
        throw std::runtime_error("closed loop: port must be 1-65535");

    SimClock clock(options.realTime ? SimClock::Mode::RealTime : SimClock::Mode::Stepped);
    SimulatedSuit suit(suitConfigFor(options), clock);
    QString error;
    // The suit connects first, from this thread, so the virtualcan relay lives here.
    if (!suit.connectBus(3000, &error))
        throw std::runtime_error(error.toStdString());

    devices::LinkSettings settings = devices::LinkSettings::fromConnectionString(
        QStringLiteral("virtualcan:tcp://127.0.0.1:%1/can0").arg(options.port));
    settings.heartbeatIntervalMs = 0; // ControlLoopHost sends heartbeats by the SimClock
    settings.statisticsIntervalMs = 100;
    auto linkThread = std::make_unique<devices::SuitLinkThread>(settings);
    devices::SuitLink *link = linkThread->link();

    ControlLoopHostConfig hostConfig;
    hostConfig.controlPeriodMs = 1000.0 / options.sksRateHz;
    ControlLoopHost host(
        *link, [&clock] { return clock.nowUs(); }, hostConfig);
    HostSignalQueue queue;
    host.setRecordQueue(&queue);
    FrameTimeline timeline;
    if (!options.realTime) {
        host.setFrameTimeline(&timeline);
        suit.setFrameTimeline(&timeline);
    }
    link->setSampleSink(&host);

    auto *serviceTimer = new QTimer;
    serviceTimer->setTimerType(Qt::PreciseTimer);
    serviceTimer->setInterval(2);
    serviceTimer->moveToThread(linkThread->thread());
    QObject::connect(serviceTimer, &QTimer::timeout, serviceTimer, [&host] { host.service(); });
    linkThread->start();
    QMetaObject::invokeMethod(serviceTimer, qOverload<>(&QTimer::start), Qt::QueuedConnection);

    const auto shutDown = [&] {
        QMetaObject::invokeMethod(serviceTimer, &QTimer::stop, Qt::BlockingQueuedConnection);
        if (devices::SuitLink *l = linkThread->link())
            l->setSampleSink(nullptr);
        linkThread->stop();
        delete serviceTimer;
        suit.disconnectBus();
    };

    const bool linkUp = pumpUntil([&] { return link->state() == devices::SuitLink::State::Connected; }, 3000);
    // Let the relay read both clients' "connect" lines before the first frame is routed.
    QElapsedTimer settle;
    settle.start();
    while (settle.elapsed() < 50)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    if (!linkUp) {
        shutDown();
        throw std::runtime_error(QStringLiteral("closed loop: the host link did not connect to %1")
                                     .arg(settings.connectionString)
                                     .toStdString());
    }

    ClosedLoopRecorder recorder(queue, suit.config().emg.sampleRateHz);
    if (!options.outPath.isEmpty() &&
        !recorder.open(options.outPath, QStringLiteral("SIM-%1").arg(options.subjectSeed),
                       QLatin1String(toString(options.scenario)))) {
        shutDown();
        throw std::runtime_error(QStringLiteral("cannot record to %1: %2")
                                     .arg(options.outPath, recorder.errorString())
                                     .toStdString());
    }
    RunObserver observer(recorder, host, options);
    suit.setObserver(&observer);

    ClosedLoopResult result;
    result.scenario = options.scenario;
    QElapsedTimer wall;
    wall.start();
    if (options.realTime) {
        QEventLoop loop;
        QObject::connect(&suit, &SimulatedSuit::finished, &loop, &QEventLoop::quit);
        suit.startRealTime(options.durationS);
        loop.exec();
    } else {
        const FastRunResult fast = suit.runFast(options.durationS, [&] {
            // Order matters: frames handled first, then the answers they caused.
            const bool handled = host.framesHandled() >= suit.sinkFramesSent();
            return handled && suit.hostFramesReceived() >= host.framesWritten();
        });
        result.stalls = fast.stalls;
    }
    result.wallS = double(wall.nsecsElapsed()) * 1e-9;
    const TimeUs endUs = suit.timeUs();
    suit.setObserver(nullptr);

    // Let the last frames land and the link publish statistics that include them.
    const TimeUs statsAfterUs = devices::monotonicNowUs();
    pumpUntil([&] { return link->lastStatistics().atUs > statsAfterUs + 20'000; }, 1000);
    const devices::LinkStatistics stats = link->lastStatistics();

    result.simulatedS = double(endUs - suit.originUs()) * 1e-6;
    result.suitFramesSent = suit.framesSent();
    result.suitFramesReceived = suit.framesReceived();
    result.hostFramesReceived = total(stats, true);
    result.hostFramesSent = total(stats, false);
    result.hostFramesRejected = stats.codec.rejectedTotal();
    result.lostFrames = stats.codec.lostFrames;
    result.finalStrokeMm = suit.actuator().positionMm();
    result.finalActuatorState = suit.actuator().state();
    shutDown();

    result.finalControllerState = host.state();
    recorder.addTransitions(host.takeTransitions());
    result.transitions = host.allTransitions();
    const TimeUs originUs = suit.originUs();
    result.latency = host.latency();
    result.lifts = recorder.liftsCompleted();
    if (!recorder.finish(endUs))
        throw std::runtime_error(QStringLiteral("recording %1 failed: %2")
                                     .arg(options.outPath, recorder.errorString())
                                     .toStdString());
    result.outPath = recorder.path();
    result.emg = recorder.emgSummary();

    const auto &injected = recorder.injected();
    for (std::size_t i = 0; i < injected.size(); ++i) {
        FaultOutcome f;
        f.fault = injected[i].first;
        const TimeUs at = injected[i].second;
        f.injectedAtS = double(at - originUs) * 1e-6;
        for (const control::StateTransition &t : result.transitions) {
            if (t.timeUs >= at && (t.to == ControllerState::Fault || t.to == ControllerState::EStop)) {
                f.detected = true;
                f.detectedAfterMs = double(t.timeUs - at) / 1000.0;
                f.hostFault = QString::fromLatin1(control::toString(t.fault));
                break;
            }
        }
        const TimeUs held = recorder.actuatorHeldSinceUs(i);
        f.actuatorHeld = held >= 0;
        f.actuatorHeldAfterMs = held >= 0 ? double(held - at) / 1000.0 : 0.0;
        result.faults.push_back(f);
    }
    for (control::StateTransition &t : result.transitions)
        t.timeUs -= originUs; // report from the run's start
    return result;
}

} // namespace sare::sim
