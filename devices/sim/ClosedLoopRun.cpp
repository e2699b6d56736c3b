#include "devices/sim/ClosedLoopRun.h"

#include "core/storage/EdfAnnotationJournal.h"
#include "devices/runtime/SuitSession.h"
#include "devices/sim/SimulatedSuit.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QThread>
#include <stdexcept>

namespace sare::sim {

using control::ControllerState;
using control::TimeUs;

namespace {

// Pumps the calling thread's events until done() or timeout.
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

// Plays the operator (arms assisted and sham scenarios) and feeds the monitor; on the suit's thread.
class Operator : public SuitObserver {
public:
    Operator(SimulatedRunMonitor &monitor, runtime::SuitSession &session, const ClosedLoopOptions &options)
        : m_monitor(monitor), m_session(session), m_options(options)
    {
    }
    void onStep(const SuitStep &step) override
    {
        m_monitor.onStep(step);
        if (!wearsSuitArmed(m_options.scenario) || m_armed ||
            double(step.timeUs - m_originUs) * 1e-6 < m_options.armAtS)
            return;
        if (m_session.status().controllerState != ControllerState::Disarmed)
            m_armed = true;
        else if (step.timeUs - m_lastArmRequestUs >= 200'000) {
            // Retried until accepted (the first samples must have arrived). A sham scenario arms
            // the controller's sham mode: pressurised, never released (AssistController.h).
            m_session.arm(isSham(m_options.scenario) ? control::ArmMode::Sham : control::ArmMode::Assist);
            m_lastArmRequestUs = step.timeUs;
        }
    }
    void onFaultInjected(const ScheduledFault &f, TimeUs t) override { m_monitor.onFaultInjected(f, t); }
    void onLiftStarted(int i, TimeUs t) override { m_monitor.onLiftStarted(i, t); }
    void onLiftEnded(int i, TimeUs t) override { m_monitor.onLiftEnded(i, t); }
    void setOrigin(TimeUs originUs) { m_originUs = originUs; }

private:
    SimulatedRunMonitor &m_monitor;
    runtime::SuitSession &m_session;
    const ClosedLoopOptions &m_options;
    bool m_armed = false;
    TimeUs m_originUs = 0;
    TimeUs m_lastArmRequestUs = -1'000'000'000;
};

// Independent streams per (subject, scenario, trial, purpose): splitmix64 of their mix. A stream
// without the scenario (paired lifts) is the same in every scenario of that subject and trial.
enum class Keyed { ByScenario, AcrossScenarios };
std::uint64_t streamSeed(const ClosedLoopOptions &o, std::uint64_t purpose, Keyed keyed = Keyed::ByScenario)
{
    const std::uint64_t scenario = keyed == Keyed::ByScenario ? std::uint64_t(o.scenario) + 1 : 0;
    std::uint64_t z = o.subjectSeed * 0x9E3779B97F4A7C15ull ^ scenario * 0xC2B2AE3D27D4EB4Full ^
                      (o.trial + 1) * 0x165667B19E3779F9ull ^ purpose * 0xD6E8FEB86659FD93ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return z == 0 ? 1 : z;
}

std::uint64_t total(const devices::LinkStatistics &s, bool rx)
{
    std::uint64_t n = 0;
    for (const auto &[id, traffic] : s.perFrameId)
        n += rx ? traffic.rxFrames : traffic.txFrames;
    return n;
}

[[noreturn]] void fail(const QString &message)
{
    throw std::runtime_error(message.toStdString());
}

} // namespace

SimulatedSuitConfig simulatedSuitConfig(const ClosedLoopOptions &o)
{
    SimulatedSuitConfig c;
    c.subject.profile = SubjectProfile::fromSeed(o.subjectSeed);
    // This subject's own physiology, drawn around the model's values by the subject's seed.
    o.subjectModel.individual(o.subjectSeed).applyTo(c.subject);
    c.subject.handLoadKg = isLoaded(o.scenario) ? kScenarioLoadKg : 0.0;
    c.subject.msamCoupled = wearsSuitArmed(o.scenario) && !o.msamDecoupled;
    c.subject.msam.muscleCount = o.msamMuscles;
    // One syringe per muscle: the actuator pushes muscleCount pistons, so its own thrust limit
    // is sized for them (the host's limit is a controller setting).
    c.actuator.thrustLimitN *= double(o.msamMuscles) / 5.0;
    c.subject.lifts.startDelayS = o.firstLiftAtS;
    c.subject.liftSeed = streamSeed(o, 1, o.pairedLifts ? Keyed::AcrossScenarios : Keyed::ByScenario);
    c.sks.seed = streamSeed(o, 2);
    c.sks.sampleRateHz = o.sksRateHz;
    c.emg.seed = streamSeed(o, 3, o.pairedEmgNoise ? Keyed::AcrossScenarios : Keyed::ByScenario);
    c.emg.fullActivationRmsV *= c.subject.emgGain;
    c.emg.muscleFatigue = o.muscleFatigue;
    if (o.emgArtefacts) {
        c.emg.mainsAmplitudeV = 10e-6;
        c.emg.ecgAmplitudeV = 40e-6;
    }
    c.faults = o.faults;
    return c;
}

ClosedLoopResult runClosedLoop(const ClosedLoopOptions &options)
{
    if (!(options.durationS > 0))
        fail(QStringLiteral("closed loop: duration must be positive"));
    if (options.connection.startsWith(QLatin1String("sim:")) && !options.realTime)
        fail(QStringLiteral("a fast run needs the private bus: virtualcan (--port) does not carry the "
                            "simulated timeline; add --realtime to watch the suit on a port"));

    SimClock clock(options.realTime ? SimClock::Mode::RealTime : SimClock::Mode::Stepped);
    SimulatedSuit suit(simulatedSuitConfig(options), clock);
    runtime::SessionOptions so;
    so.connection = options.connection;
    so.peer = &suit;
    so.time = &clock;
    so.lockstep = true; // the suit runs on this thread in both modes; only its pacing differs
    so.clockIsSimulated = !options.realTime;
    so.linkOnCallerThread = !options.realTime;
    so.statisticsIntervalMs = 100;
    so.settings = options.controller;
    so.spine = suit.config().subject.spine; // the subject's own sensor height (SubjectModel)
    so.spineSource = QStringLiteral("simulated subject model");
    so.realTimeScheduling = options.realTimeScheduling;
    runtime::SuitSession session(so);
    SimulatedRunMonitor monitor(&session.auxiliaryInput(), suit.config().emg.sampleRateHz);
    Operator op(monitor, session, options);

    QString error;
    if (!session.connectSuit(&error))
        fail(error);
    if (!pumpUntil([&] { return session.status().linkState == devices::SuitLink::State::Connected; }, 3000))
        fail(QStringLiteral("closed loop: the host link did not connect to %1").arg(options.connection));
    pumpUntil([] { return false; }, 20); // the virtualcan relay reads both "connect" lines

    if (!options.outPath.isEmpty()) {
        runtime::RecordingRequest request;
        request.path = options.outPath;
        request.info.subjectCode = QStringLiteral("SIM-%1").arg(options.subjectSeed);
        request.info.recordingNote =
            QStringLiteral("simulated %1").arg(QLatin1String(toString(options.scenario)));
        request.info.adminCode = QStringLiteral("sare simulate");
        request.syncToDisk = options.realTime; // a fast run is reproducible from its seed
        if (!options.realTime)
            request.silentChannelLagS = 3600.0;
        if (!session.startRecording(request, &error))
            fail(QStringLiteral("cannot record to %1: %2").arg(options.outPath, error));
        session.mark(QStringLiteral("scenario start %1").arg(QLatin1String(toString(options.scenario))));
    }
    // From here a failure leaves the recording for the user (the session closes it): say so.
    const auto failKeeping = [&](const QString &message) {
        if (options.outPath.isEmpty())
            fail(message);
        fail(QStringLiteral("%1 (the recording %2 is kept)").arg(message, options.outPath));
    };
    if (!options.frameLogPath.isEmpty() && !session.startFrameLog(options.frameLogPath, &error))
        failKeeping(error);
    suit.setObserver(&op);
    suit.setStopCondition(options.stopRequested);

    ClosedLoopResult result;
    result.scenario = options.scenario;
    QElapsedTimer wall;
    wall.start();
    if (options.realTime) {
        QEventLoop loop;
        QObject::connect(&suit, &SimulatedSuit::finished, &loop, &QEventLoop::quit);
        suit.startRealTime(options.durationS);
        op.setOrigin(suit.originUs());
        loop.exec();
    } else {
        op.setOrigin(clock.nowUs());
        const FastRunResult fast = suit.runFast(options.durationS, [&] {
            return session.lockstepSettled(suit.sinkFramesSent(), suit.hostFramesReceived());
        });
        result.stalls = fast.stalls;
    }
    result.wallS = double(wall.nsecsElapsed()) * 1e-9;
    const TimeUs endUs = suit.timeUs();
    const TimeUs originUs = suit.originUs();
    suit.setObserver(nullptr);

    // Let the last frames land and the link publish statistics that include them.
    pumpUntil([&] { return session.lockstepSettled(suit.sinkFramesSent(), suit.hostFramesReceived()); },
              1000);
    const qint64 statsAfter = session.status().statistics.atUs;
    pumpUntil([&] { return session.status().statistics.atUs > statsAfter; }, 1000);
    const runtime::SessionStatus status = session.status();
    result.interrupted = suit.stoppedEarly();
    if (!options.outPath.isEmpty()) {
        session.mark(result.interrupted ? QStringLiteral("interrupted") : QStringLiteral("scenario end"));
        // A write error (a full disk, a file-size limit): what reached the file and its journal
        // stay, as `sare trial run` keeps them, for `sare recover` (docs/architecture.md).
        if (!session.stopRecording(&error))
            fail(QStringLiteral("recording %1 failed: %2; what was written is kept with its journal "
                                "%3: `sare recover %1` repairs it")
                     .arg(options.outPath, error, storage::EdfAnnotationJournal::pathFor(options.outPath)));
    }
    if (!options.frameLogPath.isEmpty() && !session.stopFrameLog(&error))
        failKeeping(error);

    // A stop before the suit's first step (a signal in the first milliseconds) leaves its time
    // at or before the origin: no simulated time, never a negative one.
    result.simulatedS = endUs > originUs ? double(endUs - originUs) * 1e-6 : 0.0;
    result.suitFramesSent = suit.framesSent();
    result.suitFramesReceived = suit.framesReceived();
    result.hostFramesReceived = total(status.statistics, true);
    result.hostFramesSent = total(status.statistics, false);
    result.hostFramesRejected = status.statistics.codec.rejectedTotal();
    result.lostFrames = status.statistics.codec.lostFrames;
    result.finalStrokeMm = suit.actuator().positionMm();
    result.finalActuatorState = suit.actuator().state();
    result.latency = session.latency();
    result.hostStalls = status.hostStalls;
    result.realTime = status.realTime;
    result.recordDropped = status.recordDropped;
    result.frameLogDropped = status.frameLogDropped;
    session.pollEvents();
    result.finalControllerState = status.controllerState;
    session.disconnectSuit();

    result.transitions = session.transitions();
    for (const runtime::SessionFault &f : session.faults())
        result.latchedFaults.push_back(LatchedFault{f.record, double(f.atUs - originUs) * 1e-6});
    result.lifts = monitor.liftsCompleted();
    result.outPath = options.outPath;
    result.emg = monitor.emgSummary();

    const auto &injected = monitor.injected();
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
        const TimeUs held = monitor.actuatorHeldSinceUs(i);
        f.actuatorHeld = held >= 0;
        f.actuatorHeldAfterMs = held >= 0 ? double(held - at) / 1000.0 : 0.0;
        result.faults.push_back(f);
    }
    for (control::StateTransition &t : result.transitions)
        t.timeUs -= originUs; // report from the run's start
    return result;
}

} // namespace sare::sim
