#pragma once
// A private PostgreSQL 15 server for one test (docs/building.md, "PostgreSQL tests"): its own
// cluster in a temporary folder under /tmp, reachable only through a Unix socket in that folder
// (no TCP port), so parallel ctest runs never share anything. The destructor stops the server and
// removes the folder; a test that dies takes its server with it (the postmaster gets SIGQUIT).
//
//     PostgresTestServer server;
//     if (!server.start(&error)) QFAIL(qPrintable(error));
//     const QString url = server.url(QStringLiteral("studydb"), &error);

#include "tests/storage/PostgresSuperuser.h"

#include <QDeadlineTimer>
#include <QList>
#include <QPair>
#include <QString>
#include <memory>

class QProcess;
class QTemporaryDir;

namespace sare::storage::test {

class PostgresTestServer {
public:
    PostgresTestServer();
    ~PostgresTestServer();
    PostgresTestServer(const PostgresTestServer &) = delete;
    PostgresTestServer &operator=(const PostgresTestServer &) = delete;

    // Debian's postgresql-15 binaries; tests skip only when initdb is not there.
    static QString binDir();
    static bool isInstalled();

    // A server setting (postgres -c NAME=VALUE) for the next start(), e.g. statement_timeout.
    void setSetting(const QString &name, const QString &value);

    // Makes the cluster (first call only) and starts the server; false with *error in words
    // (the server log's last lines when the server did not come up). Call it from a thread that
    // outlives the server: the server's parent-death signal follows the thread that started it.
    bool start(QString *error);
    // Immediate shutdown (what pg_ctl stop -m immediate sends); the data stay for a later start().
    void stop();
    bool isRunning() const;

    // postgresql://USER@/DATABASE?host=SOCKETDIR&port=PORT, the database created if absent;
    // empty with *error when the name is not a plain identifier or the server refuses.
    QString url(const QString &database, QString *error = nullptr);
    bool createDatabase(const QString &database, QString *error = nullptr);
    // pg_terminate_backend() of every backend on DATABASE, waiting until each has exited:
    // the number ended, or -1 with *error.
    int terminateConnections(const QString &database, QString *error = nullptr);
    // One statement as the cluster's superuser on its own connection (tamper tests).
    bool execAsSuperuser(const QString &database, const QString &sql, QString *error = nullptr);

    // What a raw QSqlDatabase("QPSQL") needs: setHostName(socketDir()), setPort(port()),
    // setUserName(user()), setDatabaseName(...); no password (trust on the socket only).
    QString socketDir() const;
    int port() const { return kPort; }
    QString user() const { return QString::fromLatin1(kSuperuser); }
    QString socketPath() const;
    QString dataDir() const;
    QString rootDir() const;
    qint64 postmasterPid() const;
    QString logPath() const;
    QString logTail(int lines = 10) const;

private:
    // Only names the socket file (.s.PGSQL.5432): the socket folder is private.
    static constexpr int kPort = 5432;
    static constexpr const char *kSuperuser = "sare_test";

    bool makeCluster(QString *error);
    bool runTool(const QString &tool, const QStringList &args, QString *error);
    bool waitUntilReady(const QDeadlineTimer &deadline, QString *error);
    bool launchPostmaster(QString *error);
    bool checkRunning(QString *error) const;
    PostgresSuperuser superuser() const;

    std::unique_ptr<QTemporaryDir> m_root;
    std::unique_ptr<QProcess> m_postmaster;
    QList<QPair<QString, QString>> m_settings;
    bool m_clusterMade = false;
};

} // namespace sare::storage::test
