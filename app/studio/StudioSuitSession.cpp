#include "app/studio/StudioSuitSession.h"

#include "devices/sim/SimulatedRunMonitor.h"
#include "devices/sim/SimulatedSuit.h"
#include "devices/sim/SubjectModel.h"
#include "devices/sim/SubjectProfile.h"

namespace sare::studio {

StudioSuitSession::StudioSuitSession(const QString &connection, const control::ControllerSettings &settings,
                                     devices::LiveSignals &live, double simulatedFirstLiftS,
                                     double simulatedLiftPeriodS)
{
    runtime::SessionOptions options;
    options.settings = settings;
    options.connection = connection;
    options.live = &live;
    if (connection == QLatin1String("sim") || connection.startsWith(QLatin1String("sim:"))) {
        sim::SimulatedSuitConfig config;
        // Subject 1 of `sare simulate`, with the sourced physiology (resources/subjects/), so a trial
        // on the GUI's simulated suit measures what the command line measures.
        config.subject.profile = sim::SubjectProfile::fromSeed(1);
        sim::SubjectModel::builtIn().applyTo(config.subject);
        config.subject.msamCoupled = true; // the worker wears the suit
        if (simulatedFirstLiftS >= 0.0)
            config.subject.lifts.startDelayS = simulatedFirstLiftS;
        if (simulatedLiftPeriodS > 0.0) {
            sim::LiftProfile &lifts = config.subject.lifts;
            const double scale = simulatedLiftPeriodS / lifts.periodS;
            lifts.periodS = simulatedLiftPeriodS;
            lifts.flexionS *= scale;
            lifts.holdS *= scale;
            lifts.extensionS *= scale;
        }
        m_suit = std::make_unique<sim::SimulatedSuit>(config, m_clock);
        options.peer = m_suit.get();
        options.time = &m_clock;
        options.realTimeScheduling = false; // SCHED_FIFO and locked memory are for the hardware
    }
    m_session = std::make_unique<runtime::SuitSession>(options);
    if (m_suit) {
        // The simulated worker's EMG into the session's recordings, as `sare simulate` records it,
        // so a trial on the simulated suit has EMG to report on. Set before the suit runs.
        m_emg = std::make_unique<sim::SimulatedRunMonitor>(&m_session->auxiliaryInput(),
                                                           m_suit->config().emg.sampleRateHz);
        m_suit->setObserver(m_emg.get());
    }
}

bool StudioSuitSession::setSimulatedScenario(double handLoadKg, bool wearsMsam)
{
    if (!m_suit)
        return false;
    m_suit->setHandLoadKg(handLoadKg);
    m_suit->setMsamCoupled(wearsMsam);
    return true;
}

StudioSuitSession::~StudioSuitSession()
{
    m_session.reset(); // detaches the suit before it goes
}

} // namespace sare::studio
