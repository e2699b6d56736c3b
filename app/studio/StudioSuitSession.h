#pragma once
// The GUI's suit session: a ComposedSuitSession (app/session) behind the SuitSessionHandle that
// the GUI's SuitConnection owns. The session publishes into the workstation's LiveSignals.

#include "app/session/ComposedSuitSession.h"
#include "ui/SuitConnection.h"

namespace sare::studio {

class StudioSuitSession : public ui::SuitSessionHandle {
public:
    // simulatedFirstLiftS >= 0: the simulated worker stands upright that long before the first
    // lift (the fitting screen's baseline needs 5 s still); negative keeps the simulation's default.
    StudioSuitSession(const QString &connection, const control::ControllerSettings &settings,
                      devices::LiveSignals &live, double simulatedFirstLiftS = -1.0,
                      double simulatedLiftPeriodS = -1.0);
    StudioSuitSession(const QString &connection, const control::ControllerSettings &settings,
                      devices::LiveSignals &live, const composition::SimulatedWorker &worker);

    runtime::SuitSession &session() override { return m_composed.session(); }
    bool setSimulatedScenario(double handLoadKg, bool wearsMsam) override
    {
        return m_composed.setSimulatedScenario(handLoadKg, wearsMsam);
    }
    bool setSimulatedWorkerFollowsCues(bool on) override
    {
        return m_composed.setSimulatedWorkerFollowsCues(on);
    }
    bool cueSimulatedLift() override { return m_composed.cueSimulatedLift(); }
    // A lockstep session (tests) is advanced through it (ComposedSuitSession::advance).
    composition::ComposedSuitSession &composed() { return m_composed; }

    static composition::SimulatedWorker worker(double firstLiftS, double liftPeriodS);

private:
    composition::ComposedSuitSession m_composed;
};

} // namespace sare::studio
