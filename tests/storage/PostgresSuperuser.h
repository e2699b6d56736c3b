#pragma once
// Statements as a test cluster's superuser, each on a connection of its own over the cluster's
// Unix socket (docs/building.md, "PostgreSQL tests"): databases made on demand, backends ended,
// tamper statements run. PostgresTestServer's url(), terminateConnections() and
// execAsSuperuser() are these.

#include <QString>
#include <functional>

class QSqlDatabase;

namespace sare::storage::test {

class PostgresSuperuser {
public:
    PostgresSuperuser(const QString &socketDir, int port, const QString &user);

    // Lower-case letters, digits and underscores, at most 63: no quoting questions.
    static bool isPlainIdentifier(const QString &name);

    bool createDatabase(const QString &database, QString *error) const;
    int terminateConnections(const QString &database, QString *error) const;
    bool exec(const QString &database, const QString &sql, QString *error) const;

private:
    bool withConnection(const QString &database, const std::function<bool(QSqlDatabase &)> &work,
                        QString *error) const;

    QString m_socketDir;
    int m_port;
    QString m_user;
};

} // namespace sare::storage::test
