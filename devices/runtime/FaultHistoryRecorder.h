#pragma once
// Keeps a suit session's faults in the studio database as they happen (docs/architecture.md,
// "Fault history"): a row for the session when it is attached, one per fault it raises, and
// the acknowledgement (when, by whom) when the latch is cleared. The screens read the stored
// history, so it survives a reconnect, a restart, and shows what another process saw.
//
// A database failure never touches the suit: the recorder says so (lastError, changed) and
// the session's own in-memory list still has every fault.

#include "core/control/ControllerState.h"

#include <QObject>
#include <QString>
#include <memory>

namespace sare::storage {
class FaultLog;
class StudioDatabase;
} // namespace sare::storage

namespace sare::runtime {

class SuitSession;
struct SessionFault;

class FaultHistoryRecorder : public QObject {
    Q_OBJECT
public:
    // operatorName: who acknowledges in this process (the studio's operator).
    FaultHistoryRecorder(storage::StudioDatabase &database, QString operatorName, QObject *parent = nullptr);
    ~FaultHistoryRecorder() override;

    // Starts the stored session of this suit session (its connection string, as shown).
    void attach(SuitSession &session, const QString &connection);
    // Closes the stored session; the session may be going away.
    void detach();

    qint64 storedSessionId() const { return m_sessionId; }
    storage::StudioDatabase &database() { return m_database; }
    const QString &lastError() const { return m_error; }

Q_SIGNALS:
    void changed(); // a row was added or acknowledged, or writing one failed (lastError)

private:
    void onFault(const SessionFault &fault);
    void onState(control::ControllerState state);
    void fail(const QString &what, const QString &error);

    storage::StudioDatabase &m_database;
    std::unique_ptr<storage::FaultLog> m_log;
    QString m_operator;
    SuitSession *m_session = nullptr;
    qint64 m_sessionId = 0;
    bool m_latched = false;
    QString m_error;
    QList<QMetaObject::Connection> m_connections;
};

} // namespace sare::runtime
