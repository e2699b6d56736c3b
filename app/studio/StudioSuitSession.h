#pragma once
// Composition for the GUI: the suit link on its own thread with the assist
// controller host on that same thread, and, with --simulate, the simulated
// suit on a third thread (it hosts the virtualcan relay, so a busy GUI cannot
// stall the bus). The GUI reads through SuitControlPort and LiveSignals only.

#include "devices/LinkStatistics.h"
#include "devices/LiveSignals.h"
#include "devices/SuitLink.h"
#include "devices/sim/ControlLoopHost.h"
#include "devices/sim/SimClock.h"
#include "ui/SuitControlPort.h"

#include <QMutex>
#include <QObject>
#include <QThread>
#include <QTimer>
#include <memory>

namespace sare::devices {
class SuitLinkThread;
}
namespace sare::sim {
class SimulatedSuit;
}

namespace sare::studio {

class StudioSuitSession : public QObject, public ui::SuitControlPort {
    Q_OBJECT
public:
    // connection: a LinkSettings connection string ("sim", "socketcan:can0", ...).
    StudioSuitSession(const QString &connection, devices::LiveSignals &live, QObject *parent = nullptr);
    ~StudioSuitSession() override;

    // Starts the simulated suit (for "sim"), the link and the controller. False with error set
    // when the connection string is wrong or the simulated suit cannot open its bus.
    bool start(QString *error);
    void stop();

    void requestArm() override;
    void requestDisarm() override;
    void requestAcknowledge() override;
    void requestEmergencyStop() override;
    ui::SuitStatusSnapshot status() const override;

    double activationThresholdKpa() const;

private:
    void drainHostRecords();

    QString m_connection;
    devices::LiveSignals &m_live;
    sim::SimClock m_clock{sim::SimClock::Mode::RealTime};
    QThread m_simThread;
    sim::SimulatedSuit *m_suit = nullptr; // lives on m_simThread
    std::unique_ptr<devices::SuitLinkThread> m_linkThread;
    std::unique_ptr<sim::ControlLoopHost> m_host;
    sim::HostSignalQueue m_queue;
    QTimer *m_serviceTimer = nullptr; // lives on the link thread
    QTimer m_drainTimer;              // GUI thread
    std::vector<sim::HostSksRecord> m_sks;
    std::vector<sim::HostStatusRecord> m_status;

    mutable QMutex m_statusMutex; // guards the three below (written by queued link signals)
    QString m_linkText;
    bool m_linkUp = false;
    devices::LinkStatistics m_statistics;
};

} // namespace sare::studio
