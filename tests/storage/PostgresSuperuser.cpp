#include "tests/storage/PostgresSuperuser.h"

#include <QAtomicInt>
#include <QRegularExpression>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>

namespace sare::storage::test {

namespace {

void setError(QString *error, const QString &text)
{
    if (error)
        *error = text;
}

} // namespace

PostgresSuperuser::PostgresSuperuser(const QString &socketDir, int port, const QString &user)
    : m_socketDir(socketDir), m_port(port), m_user(user)
{
}

bool PostgresSuperuser::isPlainIdentifier(const QString &name)
{
    static const QRegularExpression plain(QStringLiteral("^[a-z_][a-z0-9_]{0,62}$"));
    return plain.match(name).hasMatch();
}

bool PostgresSuperuser::withConnection(const QString &database,
                                       const std::function<bool(QSqlDatabase &)> &work, QString *error) const
{
    // Connection names are process-wide: two servers' helpers must never share one.
    static QAtomicInt serial;
    const QString name = QStringLiteral("pgtest-superuser-%1").arg(serial.fetchAndAddRelaxed(1));
    bool ok = false;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), name);
        db.setHostName(m_socketDir);
        db.setPort(m_port);
        db.setUserName(m_user);
        db.setDatabaseName(database);
        if (!db.open())
            setError(error, QStringLiteral("cannot connect to database \"%1\" through %2/.s.PGSQL.%3: %4")
                                .arg(database, m_socketDir)
                                .arg(m_port)
                                .arg(db.lastError().text()));
        else
            ok = work(db);
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
    return ok;
}

bool PostgresSuperuser::createDatabase(const QString &database, QString *error) const
{
    if (!isPlainIdentifier(database)) {
        setError(error, QStringLiteral("database name \"%1\" is not a plain identifier "
                                       "(lower-case letters, digits, underscores; at most 63)")
                            .arg(database));
        return false;
    }
    return withConnection(
        QStringLiteral("postgres"),
        [&](QSqlDatabase &db) {
            QSqlQuery q(db);
            q.prepare(QStringLiteral("SELECT 1 FROM pg_database WHERE datname = ?"));
            q.addBindValue(database);
            if (q.exec() && q.next())
                return true;
            if (q.exec(QStringLiteral("CREATE DATABASE \"%1\"").arg(database)))
                return true;
            setError(error,
                     QStringLiteral("cannot create database \"%1\": %2").arg(database, q.lastError().text()));
            return false;
        },
        error);
}

int PostgresSuperuser::terminateConnections(const QString &database, QString *error) const
{
    int ended = -1;
    withConnection(
        QStringLiteral("postgres"),
        [&](QSqlDatabase &db) {
            QSqlQuery q(db);
            // With a timeout, pg_terminate_backend waits until the backend has exited: the
            // victim's next statement fails, it does not race the signal.
            q.prepare(QStringLiteral("SELECT count(*) FILTER (WHERE pg_terminate_backend(pid, 5000)) "
                                     "FROM pg_stat_activity WHERE datname = ? AND pid <> pg_backend_pid()"));
            q.addBindValue(database);
            if (!q.exec() || !q.next()) {
                setError(error, QStringLiteral("cannot end the connections to \"%1\": %2")
                                    .arg(database, q.lastError().text()));
                return false;
            }
            ended = q.value(0).toInt();
            return true;
        },
        error);
    return ended;
}

bool PostgresSuperuser::exec(const QString &database, const QString &sql, QString *error) const
{
    return withConnection(
        database,
        [&](QSqlDatabase &db) {
            QSqlQuery q(db);
            if (q.exec(sql))
                return true;
            setError(
                error,
                QStringLiteral("as superuser on \"%1\", %2: %3").arg(database, sql, q.lastError().text()));
            return false;
        },
        error);
}

} // namespace sare::storage::test
