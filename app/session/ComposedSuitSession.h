#pragma once
// How a connection string becomes a suit session, for every composition root (sare-studio,
// sare record, sare trial run --connect; docs/architecture.md, "Composition"): a
// runtime::SuitSession on the host's clock for hardware and any CAN plugin, and for "sim" or
// "sim:PORT" the same session with the simulated suit as its peer on the simulated timeline, its
// worker's EMG into the recordings. Nothing of devices/sim is created for any other connection.

#include "core/control/ControllerSettings.h"
#include "devices/LiveSignals.h"
#include "devices/runtime/SuitSession.h"
#include "devices/sim/SimClock.h"

#include <QString>
#include <cstdint>
#include <memory>
#include <optional>

namespace sare::sim {
class SimulatedRunMonitor;
class SimulatedSuit;
} // namespace sare::sim

namespace sare::runtime {
class TrialService;
}

namespace sare::composition {

// The simulated worker, when the connection is a simulated suit.
struct SimulatedWorker {
    std::uint64_t subjectSeed = 1; // subject 1 of `sare simulate`, with the sourced physiology
    double firstLiftS = -1.0;      // >= 0: upright this long before the first lift
    double liftPeriodS = -1.0;     // > 0: a lift every this many seconds (the phases scaled)
    double handLoadKg = 0.0;
    bool wearsMsam = true;
    // Fast and repeatable: the suit, the link and the control loop run on the caller's thread on
    // the simulated clock, which stands still until advance() (`sare trial run --simulate`, tests);
    // otherwise the suit runs on its own thread at 1x.
    bool lockstep = false;
    // Upright from the start until cued (a batch trial), instead of lifting at its own cadence
    // until a trial begins (the Live screen's worker).
    bool followsCues = false;
};

// The wearer's sensor geometry as measured (the fitting, or given on the command line): what the
// session computes curvature and lumbar flexion with. Without it a simulated suit uses its
// subject's own, a real suit the default (and the recording says so).
struct WearerGeometry {
    model::SpineCurvatureParameters spine;
    QString source; // at most 31 characters, e.g. "fitting of W-017", "command line"
};

bool isSimulatedConnection(const QString &connection); // "sim", "sim:PORT"

class ComposedSuitSession {
public:
    ComposedSuitSession(const QString &connection, const control::ControllerSettings &settings,
                        devices::LiveSignals *live, const SimulatedWorker &worker = {},
                        const std::optional<WearerGeometry> &wearer = std::nullopt);
    ~ComposedSuitSession();
    ComposedSuitSession(const ComposedSuitSession &) = delete;
    ComposedSuitSession &operator=(const ComposedSuitSession &) = delete;

    runtime::SuitSession &session() { return *m_session; }
    bool simulated() const { return bool(m_suit); }
    // The simulated worker takes this load and wears or takes off the MSAM from the suit's next
    // step; false, and nothing happens, on a real suit (the operator does it).
    bool setSimulatedScenario(double handLoadKg, bool wearsMsam);
    // The simulated worker lifts only when cued (a trial) or at its own cadence; cueSimulatedLift is
    // one cue heard now. False, and nothing happens, on a real suit (the worker hears the operator).
    bool setSimulatedWorkerFollowsCues(bool on);
    bool cueSimulatedLift();
    // A trial service running on this session sets up and cues its simulated worker (each
    // scenario's load and MSAM, following the cues); on a real suit it changes nothing.
    void letTrialDriveWorker(runtime::TrialService &service);
    // Lockstep only: runs the simulated suit this much further in simulated time, the host's link,
    // controller and recorder answering every step. Returns the lockstep barrier's stalls (frames
    // lost or the host stuck for a second of wall time); throws std::logic_error when not lockstep.
    std::int64_t advance(double seconds);
    bool lockstep() const { return m_lockstep; }

private:
    bool m_lockstep = false;
    sim::SimClock m_clock;
    std::unique_ptr<sim::SimulatedRunMonitor> m_emg; // the suit's observer: outlives it
    std::unique_ptr<sim::SimulatedSuit> m_suit;
    std::unique_ptr<runtime::SuitSession> m_session;
};

} // namespace sare::composition
