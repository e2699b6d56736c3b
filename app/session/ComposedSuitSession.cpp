#include "app/session/ComposedSuitSession.h"

#include "devices/sim/SimulatedRunMonitor.h"
#include "devices/sim/SimulatedSuit.h"
#include "devices/sim/SubjectModel.h"
#include "devices/sim/SubjectProfile.h"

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
{
    runtime::SessionOptions options;
    options.settings = settings;
    options.connection = connection;
    options.live = live;
    if (isSimulatedConnection(connection)) {
        sim::SimulatedSuitConfig config;
        // The sourced physiology (resources/subjects/), so a session on the simulated suit measures
        // what `sare simulate` measures for the same subject.
        config.subject.profile = sim::SubjectProfile::fromSeed(worker.subjectSeed);
        sim::SubjectModel::builtIn().applyTo(config.subject);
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

ComposedSuitSession::~ComposedSuitSession()
{
    m_session.reset(); // detaches the suit before it goes
}

} // namespace sare::composition
