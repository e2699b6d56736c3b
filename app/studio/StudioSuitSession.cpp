#include "app/studio/StudioSuitSession.h"

namespace sare::studio {

composition::SimulatedWorker StudioSuitSession::worker(double firstLiftS, double liftPeriodS)
{
    composition::SimulatedWorker w; // subject 1 of `sare simulate`, wearing the suit
    w.firstLiftS = firstLiftS;
    w.liftPeriodS = liftPeriodS;
    return w;
}

StudioSuitSession::StudioSuitSession(const QString &connection, const control::ControllerSettings &settings,
                                     devices::LiveSignals &live, double simulatedFirstLiftS,
                                     double simulatedLiftPeriodS)
    : m_composed(connection, settings, &live, worker(simulatedFirstLiftS, simulatedLiftPeriodS))
{
}

StudioSuitSession::StudioSuitSession(const QString &connection, const control::ControllerSettings &settings,
                                     devices::LiveSignals &live, const composition::SimulatedWorker &worker)
    : m_composed(connection, settings, &live, worker)
{
}

} // namespace sare::studio
