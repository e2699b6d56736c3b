#include "core/storage/FaultLog.h"

#include "core/storage/SqlSupport.h"

#include <QCoreApplication>
#include <QSqlQuery>
#include <QSysInfo>
#include <QVariant>

namespace sare::storage {

namespace {
QString utc(const QDateTime &t)
{
    return t.toUTC().toString(Qt::ISODateWithMs);
}
QDateTime fromUtc(const QVariant &v)
{
    if (v.isNull())
        return {};
    QDateTime t = QDateTime::fromString(v.toString(), Qt::ISODateWithMs);
    t.setTimeSpec(Qt::UTC);
    return t;
}
} // namespace

std::optional<qint64> FaultLog::openSession(const QString &connection, const QString &operatorName,
                                            const QDateTime &whenUtc, QString *error)
{
    QSqlQuery q(m_db);
    q.prepare(QStringLiteral("INSERT INTO suit_sessions (connection, operator_name, host, pid, opened_utc) "
                             "VALUES (?, ?, ?, ?, ?)"));
    q.addBindValue(connection);
    q.addBindValue(operatorName);
    q.addBindValue(QSysInfo::machineHostName());
    q.addBindValue(qint64(QCoreApplication::applicationPid()));
    q.addBindValue(utc(whenUtc));
    if (!sql::execPrepared(q, error))
        return std::nullopt;
    return q.lastInsertId().toLongLong();
}

bool FaultLog::closeSession(qint64 sessionId, const QDateTime &whenUtc, QString *error)
{
    QSqlQuery q(m_db);
    q.prepare(QStringLiteral("UPDATE suit_sessions SET closed_utc = ? WHERE id = ? AND closed_utc IS NULL"));
    q.addBindValue(utc(whenUtc));
    q.addBindValue(sessionId);
    return sql::execPrepared(q, error);
}

std::optional<qint64> FaultLog::append(qint64 sessionId, const FaultEntry &f, QString *error)
{
    QSqlQuery q(m_db);
    q.prepare(QStringLiteral("INSERT INTO faults (suit_session_id, when_utc, session_time_s, code, "
                             "description, value, limit_value) VALUES (?, ?, ?, ?, ?, ?, ?)"));
    q.addBindValue(sessionId);
    q.addBindValue(utc(f.whenUtc));
    q.addBindValue(f.sessionTimeS);
    q.addBindValue(f.code);
    q.addBindValue(f.description);
    q.addBindValue(f.value);
    q.addBindValue(f.limit);
    if (!sql::execPrepared(q, error))
        return std::nullopt;
    return q.lastInsertId().toLongLong();
}

std::optional<int> FaultLog::acknowledgeAll(qint64 sessionId, const QDateTime &whenUtc, const QString &who,
                                            QString *error)
{
    QSqlQuery q(m_db);
    q.prepare(QStringLiteral("UPDATE faults SET acknowledged_utc = ?, acknowledged_by = ? "
                             "WHERE suit_session_id = ? AND acknowledged_utc IS NULL"));
    q.addBindValue(utc(whenUtc));
    q.addBindValue(who.trimmed().isEmpty() ? QStringLiteral("unknown") : who);
    q.addBindValue(sessionId);
    if (!sql::execPrepared(q, error))
        return std::nullopt;
    return q.numRowsAffected();
}

QList<StoredFault> FaultLog::recent(int limit, QString *error) const
{
    QList<StoredFault> out;
    QSqlQuery q(m_db);
    q.prepare(QStringLiteral("SELECT f.id, f.suit_session_id, s.connection, s.opened_utc, f.when_utc, "
                             "f.session_time_s, f.code, f.description, f.value, f.limit_value, "
                             "f.acknowledged_utc, f.acknowledged_by FROM faults f "
                             "JOIN suit_sessions s ON s.id = f.suit_session_id ORDER BY f.id DESC LIMIT ?"));
    q.addBindValue(limit);
    if (!sql::execPrepared(q, error))
        return out;
    while (q.next()) {
        StoredFault s;
        s.id = q.value(0).toLongLong();
        s.suitSessionId = q.value(1).toLongLong();
        s.connection = q.value(2).toString();
        s.sessionOpenedUtc = fromUtc(q.value(3));
        s.fault.whenUtc = fromUtc(q.value(4));
        s.fault.sessionTimeS = q.value(5).toDouble();
        s.fault.code = q.value(6).toString();
        s.fault.description = q.value(7).toString();
        s.fault.value = q.value(8).toDouble();
        s.fault.limit = q.value(9).toDouble();
        s.acknowledgedUtc = fromUtc(q.value(10));
        s.acknowledgedBy = q.value(11).toString();
        out.append(s);
    }
    return out;
}

} // namespace sare::storage
