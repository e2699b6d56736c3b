#pragma once
// The fault history that outlives a connection (docs/architecture.md, "Fault history"): each
// suit session the studio opens is a row, each fault it raised a row of that session, with
// when and by whom it was acknowledged. Rows are only added; a fault row changes once, when it
// is acknowledged (triggers refuse everything else), so a reconnect, a restart or another
// process never loses or rewrites what the operator saw.

#include <QDateTime>
#include <QList>
#include <QSqlDatabase>
#include <QString>
#include <optional>

namespace sare::storage {

struct FaultEntry {
    QDateTime whenUtc;
    double sessionTimeS = 0.0; // on the suit session's own clock
    QString code;              // control::toString(FaultCode), e.g. "sensor-silence"
    QString description;       // the sentence the operator saw
    double value = 0.0;        // the offending value and the limit, in the fault's unit
    double limit = 0.0;
};

struct StoredFault {
    qint64 id = 0;
    qint64 suitSessionId = 0;
    QString connection; // of its session, e.g. "socketcan:can0"
    QDateTime sessionOpenedUtc;
    FaultEntry fault;
    QDateTime acknowledgedUtc; // invalid while unacknowledged
    QString acknowledgedBy;
    bool acknowledged() const { return acknowledgedUtc.isValid(); }
};

class FaultLog {
public:
    // db: an open studio database of schema 7 or later, used from its own thread.
    explicit FaultLog(QSqlDatabase db) : m_db(std::move(db)) {}

    std::optional<qint64> openSession(const QString &connection, const QString &operatorName,
                                      const QDateTime &whenUtc, QString *error);
    bool closeSession(qint64 sessionId, const QDateTime &whenUtc, QString *error);
    std::optional<qint64> append(qint64 sessionId, const FaultEntry &fault, QString *error);
    // Every fault of the session not yet acknowledged: the operator's acknowledge clears the
    // latch, whatever raised it. Returns how many rows it marked.
    std::optional<int> acknowledgeAll(qint64 sessionId, const QDateTime &whenUtc, const QString &who,
                                      QString *error);
    // Newest first, at most `limit`, across every session.
    QList<StoredFault> recent(int limit, QString *error) const;

private:
    mutable QSqlDatabase m_db;
};

} // namespace sare::storage
