#pragma once
// The GUI's one connection to a suit: opens and closes suit sessions on the
// operator's request and tells every screen when a session opens or is about
// to close. Screens hold a SuitConnection&, never a session pointer of their
// own past sessionClosing(). How a connection string becomes a session (the
// simulated suit for "sim", hardware otherwise) is the composition root's
// business (app/studio), behind SuitSessionFactory.

#include "core/control/ControllerSettings.h"

#include <QObject>
#include <QString>
#include <memory>

namespace sare::devices {
struct LiveSignals;
}
namespace sare::runtime {
class SuitSession;
}

namespace sare::ui {

// Owns one session and whatever it needs (a simulated suit, its clock).
class SuitSessionHandle {
public:
    virtual ~SuitSessionHandle() = default;
    virtual runtime::SuitSession &session() = 0;
    // The simulated worker is set up for a trial scenario: this load in the hands, the MSAM worn
    // or taken off. False, and nothing happens, on a real suit, where the operator does it.
    virtual bool setSimulatedScenario(double /*handLoadKg*/, bool /*wearsMsam*/) { return false; }
    // The simulated worker lifts only when cued (a trial runs) or at its own cadence; a cue heard
    // now. False, and nothing happens, on a real suit, where the worker hears the operator.
    virtual bool setSimulatedWorkerFollowsCues(bool /*on*/) { return false; }
    virtual bool cueSimulatedLift() { return false; }
};

class SuitSessionFactory {
public:
    virtual ~SuitSessionFactory() = default;
    // A session not yet connected; nullptr with *error when the string cannot make one.
    virtual std::unique_ptr<SuitSessionHandle> create(const QString &connection,
                                                      const control::ControllerSettings &settings,
                                                      devices::LiveSignals &live, QString *error) = 0;
};

class SuitConnection : public QObject {
    Q_OBJECT
public:
    SuitConnection(SuitSessionFactory &factory, devices::LiveSignals &live, QObject *parent = nullptr);
    ~SuitConnection() override;

    // Closes any open session, then opens and connects a new one. False with *error (also
    // emitted as connectionFailed) when it cannot.
    bool connectTo(const QString &connection, QString *error = nullptr);
    void disconnectSuit();

    runtime::SuitSession *session() const; // nullptr while not connected
    QString connectionString() const { return m_connection; }
    // The settings a new session starts with: the last ones the controller accepted.
    const control::ControllerSettings &settings() const { return m_settings; }
    // True while the controller could move the actuator (Armed, Following, Assisting).
    bool isAssistActive() const;
    // Safe to call at any time: without a session there is nothing to stop.
    void emergencyStop();
    devices::LiveSignals &live() { return m_live; }
    // While set (e.g. a trial runs, and the protocol decides when the suit assists) the operator
    // cannot arm by hand; the reason is shown on the Arm button. Disarm and E-stop stay.
    void setManualArmBlocked(const QString &reason) { m_manualArmBlocked = reason; }
    // See SuitSessionHandle::setSimulatedScenario; false without a session.
    bool setSimulatedScenario(double handLoadKg, bool wearsMsam)
    {
        return m_handle && m_handle->setSimulatedScenario(handLoadKg, wearsMsam);
    }
    bool setSimulatedWorkerFollowsCues(bool on)
    {
        return m_handle && m_handle->setSimulatedWorkerFollowsCues(on);
    }
    bool cueSimulatedLift() { return m_handle && m_handle->cueSimulatedLift(); }
    SuitSessionHandle *handle() const { return m_handle.get(); } // null without a session
    QString manualArmBlocked() const { return m_manualArmBlocked; }

Q_SIGNALS:
    void sessionOpened(sare::runtime::SuitSession *session);
    void sessionClosing(sare::runtime::SuitSession *session); // still valid during the signal
    void sessionClosed();
    void connectionFailed(const QString &connection, const QString &reason);

private:
    SuitSessionFactory &m_factory;
    devices::LiveSignals &m_live;
    std::unique_ptr<SuitSessionHandle> m_handle;
    QString m_connection;
    control::ControllerSettings m_settings;
    QString m_manualArmBlocked;
};

} // namespace sare::ui
