#include "devices/sim/SimulatedSuit.h"

#include "devices/InProcessCanBus.h"
#include "devices/SuitProtocol.h"

#include <QCanBus>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QThread>
#include <cmath>
#include <stdexcept>

namespace sare::sim {

using control::TimeUs;

namespace {
constexpr TimeUs kOwnStallUs = 20'000;

bool isSinkFrame(std::uint32_t id)
{
    return id == devices::frame_id::SksPressure || id == devices::frame_id::ActuatorStatus ||
           id == devices::frame_id::EStop;
}
} // namespace

SimulatedSuit::SimulatedSuit(const SimulatedSuitConfig &config, SimClock &clock, QObject *parent)
    : QObject(parent), m_config(config), m_clock(clock), m_sksModel(config.sksModel),
      m_msam(config.subject.msam), m_subject(config.subject),
      m_requestedHandLoadKg(config.subject.handLoadKg), m_requestedMsamCoupled(config.subject.msamCoupled),
      m_sks(config.sks, m_sksModel), m_actuator(config.actuator, m_msam), m_emg(config.emg),
      m_realTimeTimer(this)
{
    if (!(config.stepMs > 0 && config.stepMs <= 10))
        throw std::invalid_argument("SimulatedSuit: stepMs must be in (0, 10]");
    m_stepUs = TimeUs(std::llround(config.stepMs * 1000.0));
    const double emgPerStep = config.emg.sampleRateHz * double(m_stepUs) * 1e-6;
    if (std::abs(emgPerStep - std::round(emgPerStep)) > 1e-9 || emgPerStep < 1)
        throw std::invalid_argument("SimulatedSuit: EMG rate x step must be a whole number of samples");
    m_emgBlock.resize(std::size_t(std::llround(emgPerStep)));
    m_faultApplied.assign(config.faults.size(), false);
    m_realTimeTimer.setTimerType(Qt::PreciseTimer);
    m_realTimeTimer.setInterval(1);
    connect(&m_realTimeTimer, &QTimer::timeout, this, &SimulatedSuit::realTimeTick);
    m_lastSample = m_subject.sample(0.0, 0.0);
    m_lastActivation = m_lastSample.activation;
}

SimulatedSuit::~SimulatedSuit()
{
    disconnectBus();
}

bool SimulatedSuit::busConnected() const
{
    return m_device && m_device->state() == QCanBusDevice::ConnectedState;
}

bool SimulatedSuit::connectBus(int timeoutMs, QString *error)
{
    disconnectBus();
    QString message;
    QCanBusDevice *device = devices::createCanDevice(m_config.busPlugin, m_config.busInterface, &message);
    if (!device) {
        if (error)
            *error = QStringLiteral("simulated suit: cannot create %1 device '%2': %3")
                         .arg(m_config.busPlugin, m_config.busInterface, message);
        return false;
    }
    device->setParent(this);
    m_device = device;
    connect(device, &QCanBusDevice::framesReceived, this, &SimulatedSuit::readFrames);
    if (!device->connectDevice()) {
        if (error)
            *error = QStringLiteral("simulated suit: cannot connect '%1': %2")
                         .arg(m_config.busInterface, device->errorString());
        disconnectBus();
        return false;
    }
    QElapsedTimer waited;
    waited.start();
    while (device->state() != QCanBusDevice::ConnectedState && waited.elapsed() < timeoutMs) {
        if (device->state() == QCanBusDevice::UnconnectedState)
            break;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        QThread::usleep(200);
    }
    if (device->state() != QCanBusDevice::ConnectedState) {
        if (error)
            *error = QStringLiteral("simulated suit: '%1' did not connect within %2 ms%3")
                         .arg(m_config.busInterface)
                         .arg(timeoutMs)
                         .arg(device->errorString().isEmpty() ? QString()
                                                              : QStringLiteral(": ") + device->errorString());
        disconnectBus();
        return false;
    }
    return true;
}

void SimulatedSuit::disconnectBus()
{
    if (!m_device)
        return;
    m_device->disconnect(this);
    if (m_device->state() == QCanBusDevice::ConnectedState) {
        m_device->disconnectDevice();
        // Let the "disconnect" line reach the relay so it stops routing to this socket.
        QElapsedTimer waited;
        waited.start();
        while (m_device->state() != QCanBusDevice::UnconnectedState && waited.elapsed() < 200)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    }
    delete m_device.data();
    m_device.clear();
}

bool SimulatedSuit::attachBus(const QString &plugin, const QString &interfaceName, QString *error)
{
    m_config.busPlugin = plugin;
    m_config.busInterface = interfaceName;
    return connectBus(3000, error);
}

void SimulatedSuit::detachBus()
{
    stop();
    disconnectBus();
}

void SimulatedSuit::write(const std::vector<QCanBusFrame> &frames)
{
    for (QCanBusFrame frame : frames) {
        if (!m_device || m_device->state() != QCanBusDevice::ConnectedState) {
            ++m_writeFailures;
            continue;
        }
        const bool sinkFrame = isSinkFrame(frame.frameId());
        // The host judges the frame at the simulated time it was sent (see the header).
        frame.setTimeStamp(QCanBusFrame::TimeStamp::fromMicroSeconds(m_timeUs));
        if (!m_device->writeFrame(frame)) {
            ++m_writeFailures;
            continue;
        }
        m_framesSent.fetch_add(1, std::memory_order_relaxed);
        if (sinkFrame)
            m_sinkFramesSent.fetch_add(1, std::memory_order_release);
    }
}

void SimulatedSuit::readFrames()
{
    while (m_device && m_device->framesAvailable()) {
        const QCanBusFrame frame = m_device->readFrame();
        const TimeUs now = m_clock.nowUs();
        const std::uint32_t id = frame.frameId();
        std::vector<QCanBusFrame> answers = m_actuator.receive(frame, now);
        const std::vector<QCanBusFrame> sksAnswers = m_sks.receive(frame, now);
        answers.insert(answers.end(), sksAnswers.begin(), sksAnswers.end());
        m_framesReceived.fetch_add(1, std::memory_order_relaxed);
        if (id == devices::frame_id::ActuatorCommand || id == devices::frame_id::HostHeartbeat)
            m_hostFramesReceived.fetch_add(1, std::memory_order_release);
        write(answers);
    }
}

void SimulatedSuit::applyFaults(TimeUs timeUs)
{
    for (std::size_t i = 0; i < m_config.faults.size(); ++i) {
        const ScheduledFault &f = m_config.faults[i];
        if (m_faultApplied[i] || double(timeUs - m_originUs) * 1e-6 < f.atS)
            continue;
        m_faultApplied[i] = true;
        switch (f.kind) {
        case FaultKind::SensorSilence: m_sks.setFault(SksSensorNode::Fault::Silence); break;
        case FaultKind::SensorFrozen: m_sks.setFault(SksSensorNode::Fault::Frozen); break;
        case FaultKind::BitFlips: m_sks.setFault(SksSensorNode::Fault::BitFlips); break;
        case FaultKind::SensorOutOfRange: m_sks.setFault(SksSensorNode::Fault::OutOfRange); break;
        case FaultKind::ActuatorFault: m_actuator.injectFaultBits(control::FaultMotorDriver); break;
        case FaultKind::OverPressure: m_actuator.setLineBlocked(true); break;
        case FaultKind::StatusLost: m_actuator.setStatusSilenced(true); break;
        case FaultKind::HeartbeatLost: m_actuator.setHostLinkCut(true); break;
        case FaultKind::EStop: m_actuator.pressEStop(timeUs); break;
        }
        if (m_observer)
            m_observer->onFaultInjected(f, timeUs);
    }
}

void SimulatedSuit::doStep(TimeUs timeUs)
{
    m_timeUs = timeUs;
    if (m_clock.mode() == SimClock::Mode::Stepped)
        m_clock.advanceTo(timeUs);
    applyFaults(timeUs);

    // Actuator first (status reflects the piston the subject feels), SKS last: the host
    // answers the SKS sample with a command, which also wakes a waiting fast run.
    write(m_actuator.advance(timeUs));
    const double timeS = double(timeUs - m_originUs) * 1e-6;
    if (const double load = m_requestedHandLoadKg.load(std::memory_order_relaxed);
        load != m_subject.config().handLoadKg)
        m_subject.setHandLoadKg(load);
    if (const bool worn = m_requestedMsamCoupled.load(std::memory_order_relaxed);
        worn != m_subject.config().msamCoupled)
        m_subject.setMsamCoupled(worn);
    if (const bool cued = m_requestedFollowsCues.load(std::memory_order_relaxed);
        cued != m_subject.trajectory().followsCues())
        m_subject.followCues(cued, timeS);
    for (const std::uint64_t heard = m_cuesHeard.load(std::memory_order_relaxed); m_cuesTaken < heard;
         ++m_cuesTaken)
        m_subject.cueLift(timeS);
    m_lastSample = m_subject.sample(timeS, m_actuator.positionMm());
    const SubjectSample &s = m_lastSample;

    if (s.joints.liftIndex != m_currentLift && s.joints.liftIndex >= 0) {
        m_currentLift = s.joints.liftIndex;
        m_liftOpen = true;
        if (m_observer)
            m_observer->onLiftStarted(m_currentLift, timeUs);
    }
    if (m_liftOpen && s.joints.phase == LiftPhase::Rest) {
        m_liftOpen = false;
        ++m_liftsCompleted;
        if (m_observer)
            m_observer->onLiftEnded(m_currentLift, timeUs);
    }

    m_emg.generate(m_lastActivation, s.activation, m_emgBlock);
    m_lastActivation = s.activation;

    if (timeUs >= m_nextSksUs) {
        write(m_sks.sample(timeUs, s.strainPct));
        m_nextSksUs += m_sks.periodUs();
        if (m_nextSksUs <= timeUs)
            m_nextSksUs = timeUs + m_sks.periodUs();
    }

    if (m_observer) {
        SuitStep step;
        step.timeUs = timeUs;
        step.subject = &m_lastSample;
        step.actuatorPositionMm = m_actuator.positionMm();
        step.actuatorState = m_actuator.state();
        step.actuatorMode = m_actuator.mode();
        step.actuatorHoldingBySelf = m_actuator.holdingBySelf();
        step.emgV = m_emgBlock;
        m_observer->onStep(step);
    }
}

FastRunResult SimulatedSuit::runFast(double durationS, const std::function<bool()> &delivered, double chunkMs,
                                     int stallTimeoutMs)
{
    if (m_clock.mode() != SimClock::Mode::Stepped)
        throw std::logic_error("SimulatedSuit::runFast needs a Stepped SimClock");
    FastRunResult result;
    QElapsedTimer wall;
    wall.start();
    // A later call continues the same timeline (the subject's lifts go on).
    if (!m_started) {
        m_originUs = m_nextStepUs;
        m_started = true;
    }
    m_endUs = m_nextStepUs + TimeUs(std::llround(durationS * 1e6));
    const TimeUs chunkUs = std::max(m_stepUs, TimeUs(std::llround(chunkMs * 1000.0)));
    QElapsedTimer eventsRun; // since this call's last round of events (none yet: the first runs)
    constexpr qint64 kEventRoundNs = 1'000'000;
    TimeUs chunkEndUs = m_nextStepUs + chunkUs;
    while (m_nextStepUs <= m_endUs) {
        if (m_stop && m_stop()) {
            m_stoppedEarly = true;
            break;
        }
        doStep(m_nextStepUs);
        m_nextStepUs += m_stepUs;
        ++result.steps;
        if (m_nextStepUs < chunkEndUs && m_nextStepUs <= m_endUs)
            continue;
        chunkEndUs += chunkUs;
        // Lockstep barrier: pump this thread (our socket and, usually, the virtualcan relay)
        // until the host has handled this step's frames and its answers are here.
        QElapsedTimer waited;
        waited.start();
        int spins = 0;
        const auto *inProcess = qobject_cast<devices::InProcessCanDevice *>(m_device);
        for (;;) {
            // On this process's bus the host's link usually reads on this thread too: its frames
            // and its answers pass at once. A round of events (timers, other threads' posts)
            // runs at each advance's first barrier, so what the caller queued between advances
            // applies at the same simulated time whatever the wall clock, and after that at most
            // once per wall millisecond (docs/architecture.md, "Rings").
            if (inProcess) {
                devices::InProcessCanBus::drainOnThisThread(inProcess->busName());
                if (delivered() && eventsRun.isValid() && eventsRun.nsecsElapsed() < kEventRoundNs)
                    break;
            }
            QCoreApplication::processEvents(QEventLoop::AllEvents);
            eventsRun.start();
            if (delivered())
                break;
            if (waited.elapsed() > stallTimeoutMs) {
                ++result.stalls;
                break;
            }
            // The host's answers usually arrive on this thread's next event round (about half
            // the chunks need one). Yielding there handed a loaded machine's core to another
            // process for a whole time slice per chunk: a simulated trial beside two busy loops
            // ran over 4x slower. Yield only once this thread's own rounds stop helping.
            if (++spins < 16)
                continue;
            if (spins < 200)
                QThread::yieldCurrentThread();
            else
                QThread::usleep(20);
        }
    }
    result.wallSeconds = double(wall.nsecsElapsed()) * 1e-9;
    return result;
}

void SimulatedSuit::startRealTime(double durationS)
{
    if (m_clock.mode() != SimClock::Mode::RealTime)
        throw std::logic_error("SimulatedSuit::startRealTime needs a RealTime SimClock");
    m_nextStepUs = m_clock.nowUs();
    m_originUs = m_nextStepUs;
    m_nextSksUs = m_nextStepUs;
    m_endUs = m_originUs + TimeUs(std::llround(durationS * 1e6));
    m_realTimeTimer.start();
}

void SimulatedSuit::stop()
{
    m_realTimeTimer.stop();
}

void SimulatedSuit::realTimeTick()
{
    // Host frames that arrived while this thread was not scheduled are read before the
    // catch-up steps: a starved simulator must not make its actuator think the host went
    // quiet (a real node is never starved).
    if (m_device)
        devices::InProcessCanBus::drainPending(m_device);
    const TimeUs now = m_clock.nowUs();
    // Catch up step by step if the timer was late, so no frame is skipped. A long delay is the
    // simulator's own stall: its actuator must not blame the host for it.
    if (now - m_nextStepUs > kOwnStallUs)
        m_actuator.excuseOwnStall(now);
    if (m_stop && m_stop()) {
        m_stoppedEarly = true;
        m_endUs = m_nextStepUs - m_stepUs; // ends below, as at the end of the run
    }
    while (m_nextStepUs <= now && m_nextStepUs <= m_endUs) {
        doStep(m_nextStepUs);
        m_nextStepUs += m_stepUs;
    }
    if (m_nextStepUs > m_endUs) {
        m_realTimeTimer.stop();
        emit finished();
    }
}

} // namespace sare::sim
