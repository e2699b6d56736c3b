#pragma once
// The GUI's SuitSessionFactory (docs/architecture.md, "Composition"): "sim"
// and "sim:PORT" get the simulated suit as the session's peer, every other
// connection string goes to the hardware path unchanged.

#include "app/session/ComposedSuitSession.h"
#include "ui/SuitConnection.h"

#include <optional>

namespace sare::studio {

class StudioSessionFactory : public ui::SuitSessionFactory {
public:
    std::unique_ptr<ui::SuitSessionHandle> create(const QString &connection,
                                                  const control::ControllerSettings &settings,
                                                  devices::LiveSignals &live, QString *error) override;

    // How long the simulated worker stands upright before the first lift, for sessions created
    // after the call (negative: the simulation's default of 1 s). Fitting needs 5 s still first.
    void setSimulatedFirstLiftS(double seconds) { m_simulatedFirstLiftS = seconds; }

    // One lift every `seconds` for the simulated worker of sessions created after the call, each
    // movement shortened in proportion (negative: the simulation's 4.5 s). The trials test uses it
    // to run four scenarios in seconds.
    void setSimulatedLiftPeriodS(double seconds) { m_simulatedLiftPeriodS = seconds; }

    // The whole simulated worker of sessions created after the call, in place of the two above
    // (tests: a lockstep session advanced by the test, StudioSuitSession::composed()).
    void setSimulatedWorker(const composition::SimulatedWorker &worker) { m_worker = worker; }

private:
    double m_simulatedFirstLiftS = -1.0;
    double m_simulatedLiftPeriodS = -1.0;
    std::optional<composition::SimulatedWorker> m_worker;
};

} // namespace sare::studio
