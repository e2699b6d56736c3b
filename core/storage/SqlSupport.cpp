#include "core/storage/SqlSupport.h"

#include "core/storage/SqlDialect.h"

#include <QSqlError>

namespace sare::storage::sql {

QString errorText(const QSqlQuery &q)
{
    const QSqlError e = q.lastError();
    // libpq ends its messages with a newline.
    const QString text = (e.databaseText().isEmpty() ? e.text() : e.databaseText()).trimmed();
    return text.isEmpty() ? QStringLiteral("unknown database error") : text;
}

bool exec(QSqlQuery &q, const QString &statement, QString *error)
{
    if (q.exec(statement))
        return true;
    if (error)
        *error = errorText(q);
    return false;
}

QString beginReadStatement(const QSqlDatabase &db)
{
    return dialectOf(db) == Dialect::Postgres ? QStringLiteral("BEGIN ISOLATION LEVEL REPEATABLE READ")
                                              : QStringLiteral("BEGIN");
}

bool execPrepared(QSqlQuery &q, QString *error)
{
    if (q.exec())
        return true;
    if (error)
        *error = errorText(q);
    return false;
}

ImmediateTransaction::~ImmediateTransaction()
{
    if (m_open) {
        QSqlQuery q(m_db);
        q.exec(QStringLiteral("ROLLBACK"));
    }
}

bool ImmediateTransaction::begin(QString *error)
{
    QSqlQuery q(m_db);
    if (dialectOf(m_db) == Dialect::Postgres) {
        // One writer at a time, as SQLite's write lock: a transaction-scoped advisory lock (held
        // until COMMIT or ROLLBACK, or until the server sees the connection gone), so two
        // processes never both read and then write on the strength of what they read.
        if (!exec(q, QStringLiteral("BEGIN"), error))
            return false;
        m_open = true;
        return exec(q, QStringLiteral("SELECT pg_advisory_xact_lock(%1)").arg(kStudioWriterLock), error);
    }
    // BEGIN IMMEDIATE waits up to the busy timeout for another writer.
    if (!exec(q, QStringLiteral("BEGIN IMMEDIATE"), error))
        return false;
    m_open = true;
    return true;
}

bool ImmediateTransaction::commit(QString *error)
{
    QSqlQuery q(m_db);
    if (!exec(q, QStringLiteral("COMMIT"), error))
        return false;
    m_open = false;
    return true;
}

} // namespace sare::storage::sql
