#include "app/session/ComposedSuitSession.h"

#include "devices/runtime/TrialService.h"
#include "devices/sim/ClosedLoopRun.h"
#include "devices/sim/SimulatedRunMonitor.h"
#include "devices/sim/SimulatedSuit.h"
#include "devices/sim/SubjectModel.h"
#include "devices/sim/SubjectProfile.h"

#include <stdexcept>

namespace sare::composition {

bool isSimulatedConnection(const QString &connection)
{
    const QString c = connection.trimmed();
    return c == QLatin1String("sim") || c.startsWith(QLatin1String("sim:"));
}

ComposedSuitSession::ComposedSuitSession(const QString &connection,
                                         const control::ControllerSettings &settings,
                                         devices::LiveSignals *live, const SimulatedWorker &worker,
                                         const std::optional<WearerGeometry> &wearer)
    : m_lockstep(worker.lockstep && isSimulatedConnection(connection)),
      m_clock(m_lockstep ? sim::SimClock::Mode::Stepped : sim::SimClock::Mode::RealTime)
{
    runtime::SessionOptions options;
    options.settings = settings;
    options.connection = connection;
    options.live = live;
    if (isSimulatedConnection(connection)) {
        // The sourced physiology (resources/subjects/) and the noise streams of this subject, so a
        // session on the simulated suit measures what `sare simulate` measures for the same subject.
        sim::ClosedLoopOptions subject;
        subject.subjectSeed = worker.subjectSeed;
        subject.subjectModel = sim::SubjectModel::builtIn();
        sim::SimulatedSuitConfig config = sim::simulatedSuitConfig(subject);
        config.subject.msamCoupled = worker.wearsMsam;
        config.subject.handLoadKg = worker.handLoadKg;
        if (worker.firstLiftS >= 0.0)
            config.subject.lifts.startDelayS = worker.firstLiftS;
        if (worker.liftPeriodS > 0.0) {
            sim::LiftProfile &lifts = config.subject.lifts;
            const double scale = worker.liftPeriodS / lifts.periodS;
            lifts.periodS = worker.liftPeriodS;
            lifts.flexionS *= scale;
            lifts.holdS *= scale;
            lifts.extensionS *= scale;
        }
        options.spine = config.subject.spine; // the simulated worker's own sensor height
        options.spineSource = QStringLiteral("simulated subject model");
        m_suit = std::make_unique<sim::SimulatedSuit>(config, m_clock);
        options.peer = m_suit.get();
        options.time = &m_clock;
        options.realTimeScheduling = false; // SCHED_FIFO and locked memory are for the hardware
        if (m_lockstep) {
            options.lockstep = true;
            options.clockIsSimulated = true;
            options.linkOnCallerThread = true;
        }
    }
    if (wearer) {
        options.spine = wearer->spine;
        options.spineSource = wearer->source;
    }
    m_session = std::make_unique<runtime::SuitSession>(options);
    if (m_suit) {
        // The simulated worker's EMG into the session's recordings; set before the suit runs.
        m_emg = std::make_unique<sim::SimulatedRunMonitor>(&m_session->auxiliaryInput(),
                                                           m_suit->config().emg.sampleRateHz);
        m_suit->setObserver(m_emg.get());
        m_suit->setFollowsCues(worker.followsCues);
    }
}

bool ComposedSuitSession::setSimulatedScenario(double handLoadKg, bool wearsMsam)
{
    if (!m_suit)
        return false;
    m_suit->setHandLoadKg(handLoadKg);
    m_suit->setMsamCoupled(wearsMsam);
    return true;
}

bool ComposedSuitSession::setSimulatedWorkerFollowsCues(bool on)
{
    if (!m_suit)
        return false;
    m_suit->setFollowsCues(on);
    return true;
}

bool ComposedSuitSession::cueSimulatedLift()
{
    if (!m_suit)
        return false;
    m_suit->cueLift();
    return true;
}

void ComposedSuitSession::letTrialDriveWorker(runtime::TrialService &service)
{
    service.setWorkerSetup(
        [this](double loadKg, bool wearsMsam) { setSimulatedScenario(loadKg, wearsMsam); });
    service.setWorkerCues([this](bool on) { setSimulatedWorkerFollowsCues(on); },
                          [this] { cueSimulatedLift(); });
}

std::int64_t ComposedSuitSession::advance(double seconds)
{
    if (!m_lockstep)
        throw std::logic_error("ComposedSuitSession::advance: the session is not lockstep");
    sim::SimulatedSuit &suit = *m_suit;
    runtime::SuitSession &session = *m_session;
    session.serviceNow(); // the commands since the last advance apply here, whatever the wall clock
    return suit
        .runFast(seconds,
                 [&] { return session.lockstepSettled(suit.sinkFramesSent(), suit.hostFramesReceived()); })
        .stalls;
}

ComposedSuitSession::~ComposedSuitSession()
{
    m_session.reset(); // detaches the suit before it goes
}

} // namespace sare::composition
