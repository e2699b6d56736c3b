// The private PostgreSQL 15 server every PostgreSQL test starts (issue 22): reached through
// QPSQL with its accessors, exact doubles, independent of a second server, connections cut on
// demand, nothing left behind by stop() or by a test that dies.

#include "tests/storage/PostgresTestServer.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QScopeGuard>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTest>
#include <QUrl>
#include <QUrlQuery>

#include <bit>
#include <chrono>
#include <csignal>
#include <thread>
#include <unistd.h>

using sare::storage::test::PostgresTestServer;

namespace {

// A raw QPSQL connection from the server's accessors, as a test of the lead's code would open one.
QSqlDatabase openRaw(const PostgresTestServer &server, const QString &database, const QString &name)
{
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), name);
    db.setHostName(server.socketDir());
    db.setPort(server.port());
    db.setUserName(server.user());
    db.setDatabaseName(database);
    db.open();
    return db;
}

QVariant scalar(QSqlDatabase &db, const QString &sql)
{
    QSqlQuery q(db);
    if (!q.exec(sql) || !q.next())
        return QVariant();
    return q.value(0);
}

// Gone or a zombie (PID 1 of a container may never reap a reparented child).
bool processGone(qint64 pid)
{
    if (::kill(pid_t(pid), 0) != 0)
        return true;
    QFile stat(QStringLiteral("/proc/%1/stat").arg(pid));
    if (!stat.open(QIODevice::ReadOnly))
        return true;
    const QByteArray line = stat.readAll();
    const qsizetype close = line.lastIndexOf(')');
    return close > 0 && line.mid(close + 2, 1) == "Z";
}

} // namespace

class TestPostgresTestServer : public QObject {
    Q_OBJECT

private slots:
    void initTestCase()
    {
        if (!PostgresTestServer::isInstalled())
            QSKIP(qPrintable(PostgresTestServer::binDir() +
                             QStringLiteral("/initdb is missing: install "
                                            "postgresql-15 (scripts/setup-debian.sh)")));
    }

    void testStartsPostgres15ReachableThroughQpsql()
    {
        QElapsedTimer timer;
        timer.start();
        auto server = std::make_unique<PostgresTestServer>();
        QString error;
        QVERIFY2(server->start(&error), qPrintable(error));
        const qint64 startMs = timer.restart();
        QVERIFY(QFileInfo::exists(server->socketPath()));
        QVERIFY(server->socketPath().size() < 108);
        {
            QVERIFY2(server->createDatabase(QStringLiteral("studydb"), &error), qPrintable(error));
            QSqlDatabase db = openRaw(*server, QStringLiteral("studydb"), QStringLiteral("raw-version"));
            QVERIFY2(db.isOpen(), qPrintable(db.lastError().text()));
            QVERIFY2(scalar(db, QStringLiteral("SELECT version()")).toString().startsWith("PostgreSQL 15."),
                     qPrintable(scalar(db, QStringLiteral("SELECT version()")).toString()));
            // No TCP listener at all: the socket is the only way in.
            QCOMPARE(scalar(db, QStringLiteral("SHOW listen_addresses")).toString(), QString());
            QCOMPARE(scalar(db, QStringLiteral("SHOW max_connections")).toString(), QStringLiteral("40"));
            QCOMPARE(scalar(db, QStringLiteral("SELECT current_user")).toString(),
                     QStringLiteral("sare_test"));
            QCOMPARE(scalar(db, QStringLiteral("SELECT pg_encoding_to_char(encoding) FROM pg_database "
                                               "WHERE datname = 'studydb'"))
                         .toString(),
                     QStringLiteral("UTF8"));
        }
        QSqlDatabase::removeDatabase(QStringLiteral("raw-version"));
        // Root (CI) runs the server as an unprivileged account; others as themselves.
        const uint owner = QFileInfo(QStringLiteral("/proc/%1").arg(server->postmasterPid())).ownerId();
        if (::geteuid() == 0)
            QVERIFY(owner != 0);
        else
            QCOMPARE(owner, uint(::geteuid()));
        const QString root = server->rootDir();
        timer.restart();
        server.reset();
        const qint64 stopMs = timer.elapsed();
        QVERIFY2(!QFileInfo::exists(root), qPrintable(root));
        qInfo("PostgresTestServer: start() %lld ms (initdb + postgres ready), stop and remove %lld ms",
              startMs, stopMs);
    }

    void testUrlIsTheLibpqSocketForm()
    {
        PostgresTestServer server;
        QString error;
        QVERIFY2(server.start(&error), qPrintable(error));
        const QString url = server.url(QStringLiteral("studydb"), &error);
        QCOMPARE(url,
                 QStringLiteral("postgresql://sare_test@/studydb?host=%1&port=5432").arg(server.socketDir()));
        const QUrl parsed(url);
        QCOMPARE(parsed.scheme(), QStringLiteral("postgresql"));
        QCOMPARE(parsed.userName(), QStringLiteral("sare_test"));
        QCOMPARE(parsed.path(), QStringLiteral("/studydb"));
        QCOMPARE(QUrlQuery(parsed).queryItemValue(QStringLiteral("host")), server.socketDir());
        // A second call finds the database instead of failing to create it again.
        QCOMPARE(server.url(QStringLiteral("studydb"), &error), url);
    }

    void testDoubleComesBackBitIdentical()
    {
        PostgresTestServer server;
        QString error;
        QVERIFY2(server.start(&error), qPrintable(error));
        QVERIFY2(server.createDatabase(QStringLiteral("studydb"), &error), qPrintable(error));
        const double value = 0.1 + 0.2; // 0.30000000000000004: one bit off 0.3
        {
            QSqlDatabase db = openRaw(server, QStringLiteral("studydb"), QStringLiteral("raw-double"));
            QVERIFY2(db.isOpen(), qPrintable(db.lastError().text()));
            QSqlQuery q(db);
            QVERIFY2(
                q.exec(QStringLiteral("CREATE TABLE samples (id integer PRIMARY KEY, v double precision)")),
                qPrintable(q.lastError().text()));
            QVERIFY(q.prepare(QStringLiteral("INSERT INTO samples (id, v) VALUES (?, ?)")));
            q.addBindValue(1);
            q.addBindValue(value);
            QVERIFY2(q.exec(), qPrintable(q.lastError().text()));
            QVERIFY2(q.exec(QStringLiteral("SELECT v FROM samples WHERE id = 1")) && q.next(),
                     qPrintable(q.lastError().text()));
            QCOMPARE(std::bit_cast<quint64>(q.value(0).toDouble()), std::bit_cast<quint64>(value));
            QVERIFY(q.value(0).toDouble() != 0.3);
        }
        QSqlDatabase::removeDatabase(QStringLiteral("raw-double"));
    }

    void testTwoServersAtOnceAreIndependent()
    {
        PostgresTestServer first;
        PostgresTestServer second;
        QString error;
        QVERIFY2(first.start(&error), qPrintable(error));
        QVERIFY2(second.start(&error), qPrintable(error));
        QVERIFY(first.socketDir() != second.socketDir());
        QVERIFY(first.postmasterPid() != second.postmasterPid());
        QVERIFY2(first.execAsSuperuser(QStringLiteral("postgres"),
                                       QStringLiteral("CREATE TABLE only_first (x int)"), &error),
                 qPrintable(error));
        QVERIFY2(second.execAsSuperuser(QStringLiteral("postgres"), QStringLiteral("SELECT 1"), &error),
                 qPrintable(error));
        QVERIFY(!second.execAsSuperuser(QStringLiteral("postgres"),
                                        QStringLiteral("SELECT * FROM only_first"), &error));
        QVERIFY2(error.contains(QStringLiteral("only_first")), qPrintable(error));
        first.stop();
        QVERIFY2(second.execAsSuperuser(QStringLiteral("postgres"), QStringLiteral("SELECT 1"), &error),
                 qPrintable(error));
    }

    void testTerminateConnectionsCutsTheOtherConnection()
    {
        PostgresTestServer server;
        QString error;
        QVERIFY2(server.start(&error), qPrintable(error));
        QVERIFY(!server.url(QStringLiteral("studydb"), &error).isEmpty());
        {
            QSqlDatabase db = openRaw(server, QStringLiteral("studydb"), QStringLiteral("raw-cut"));
            QVERIFY2(db.isOpen(), qPrintable(db.lastError().text()));
            QSqlQuery q(db);
            QVERIFY2(q.exec(QStringLiteral("SELECT 1")), qPrintable(q.lastError().text()));
            QCOMPARE(server.terminateConnections(QStringLiteral("studydb"), &error), 1);
            QVERIFY(!q.exec(QStringLiteral("SELECT 1")));
            // Nothing left to end the second time.
            QCOMPARE(server.terminateConnections(QStringLiteral("studydb"), &error), 0);
        }
        QSqlDatabase::removeDatabase(QStringLiteral("raw-cut"));
    }

    void testStopRemovesTheSocketAndStartKeepsTheData()
    {
        PostgresTestServer server;
        QString error;
        QVERIFY2(server.start(&error), qPrintable(error));
        QVERIFY2(server.execAsSuperuser(QStringLiteral("postgres"),
                                        QStringLiteral("CREATE TABLE kept AS SELECT 42 AS answer"), &error),
                 qPrintable(error));
        const qint64 pid = server.postmasterPid();
        server.stop();
        QVERIFY(!server.isRunning());
        QVERIFY(!QFileInfo::exists(server.socketPath()));
        QVERIFY(!QFileInfo::exists(server.dataDir() + QStringLiteral("/postmaster.pid")));
        QVERIFY(processGone(pid));
        QVERIFY(!server.execAsSuperuser(QStringLiteral("postgres"), QStringLiteral("SELECT 1"), &error));
        QVERIFY2(error.contains(QStringLiteral("not running")), qPrintable(error));
        // The same cluster again, after an immediate shutdown (crash recovery from the WAL).
        QVERIFY2(server.start(&error), qPrintable(error));
        QVERIFY2(server.execAsSuperuser(QStringLiteral("postgres"),
                                        QStringLiteral("DO $$ BEGIN IF (SELECT answer FROM kept) <> 42 "
                                                       "THEN RAISE 'lost'; END IF; END $$"),
                                        &error),
                 qPrintable(error));
    }

    void testStartAfterAKilledPostmasterIsNotConfused()
    {
        PostgresTestServer server;
        QString error;
        QVERIFY2(server.start(&error), qPrintable(error));
        qint64 backend = 0;
        {
            QSqlDatabase db = openRaw(server, QStringLiteral("postgres"), QStringLiteral("raw-stale"));
            QVERIFY2(db.isOpen(), qPrintable(db.lastError().text()));
            backend = scalar(db, QStringLiteral("SELECT pg_backend_pid()")).toLongLong();
        }
        QSqlDatabase::removeDatabase(QStringLiteral("raw-stale"));
        QVERIFY(backend > 0);
        // An old backend that outlives its postmaster for a while keeps the old shared memory
        // attached: the new postgres refuses to start until it has gone.
        const qint64 killed = server.postmasterPid();
        QCOMPARE(::kill(pid_t(backend), SIGSTOP), 0);
        ::kill(pid_t(killed), SIGKILL); // leaves postmaster.pid and the socket behind
        QTRY_VERIFY(!server.isRunning());
        QVERIFY(QFileInfo::exists(server.dataDir() + QStringLiteral("/postmaster.pid")));
        std::thread resume([backend] {
            std::this_thread::sleep_for(std::chrono::milliseconds(1500));
            ::kill(pid_t(backend), SIGCONT);
        });
        QElapsedTimer timer;
        timer.start();
        const bool started = server.start(&error);
        resume.join();
        QVERIFY2(started, qPrintable(error));
        QVERIFY(timer.elapsed() >= 1000);
        qInfo("restart after SIGKILL, an old backend stopped for 1.5 s: %lld ms", timer.elapsed());
        QVERIFY(server.postmasterPid() != killed);
        QVERIFY2(server.execAsSuperuser(QStringLiteral("postgres"), QStringLiteral("SELECT 1"), &error),
                 qPrintable(error));
    }

    void testBadDatabaseNameIsRefusedInWords()
    {
        PostgresTestServer server;
        QString error;
        QVERIFY2(server.start(&error), qPrintable(error));
        QVERIFY(server.url(QStringLiteral("study\"; DROP DATABASE postgres; --"), &error).isEmpty());
        QVERIFY2(error.contains(QStringLiteral("not a plain identifier")), qPrintable(error));
        QVERIFY(server.url(QString(), &error).isEmpty());
        QVERIFY(server.url(QStringLiteral("StudyDB"), &error).isEmpty());
        QVERIFY(server.execAsSuperuser(QStringLiteral("postgres"), QStringLiteral("SELECT 1"), &error));
    }

    void testFailingStatementIsReportedWithTheServersWords()
    {
        PostgresTestServer server;
        QString error;
        QVERIFY2(server.start(&error), qPrintable(error));
        QVERIFY(!server.execAsSuperuser(QStringLiteral("postgres"), QStringLiteral("SELEC 1"), &error));
        QVERIFY2(error.contains(QStringLiteral("SELEC 1")) && error.contains(QStringLiteral("syntax error")),
                 qPrintable(error));
        QVERIFY(!server.execAsSuperuser(QStringLiteral("nosuchdb"), QStringLiteral("SELECT 1"), &error));
        QVERIFY2(error.contains(QStringLiteral("nosuchdb")), qPrintable(error));
    }

    void testServerThatCannotStartReportsTheLogTail()
    {
        PostgresTestServer server;
        server.setSetting(QStringLiteral("shared_buffers"), QStringLiteral("plenty"));
        QString error;
        QVERIFY(!server.start(&error));
        QVERIFY2(error.contains(QStringLiteral("shared_buffers")) && error.contains(QStringLiteral("exited")),
                 qPrintable(error));
        QVERIFY(!server.isRunning());
        QVERIFY(!QFileInfo::exists(server.socketPath()));
    }

    void testServerDiesWithAKilledTest()
    {
        QProcess child;
        child.start(QStringLiteral(PGSERVER_CHILD_PATH), {});
        QVERIFY2(child.waitForStarted(), qPrintable(child.errorString()));
        QVERIFY2(child.waitForReadyRead(60000), child.readAllStandardError().constData());
        const QStringList fields = QString::fromLocal8Bit(child.readLine()).trimmed().split(u' ');
        QCOMPARE(fields.size(), 4);
        const qint64 postmaster = fields[1].toLongLong();
        const QString root = fields[3];
        QVERIFY(root.startsWith(QStringLiteral("/tmp/sare-pg-")));
        // Whatever the verdict, nothing of the child's stays behind.
        const auto cleanup = qScopeGuard([&] {
            if (!processGone(postmaster))
                ::kill(pid_t(postmaster), SIGQUIT);
            for (int i = 0; i < 1000 && !processGone(postmaster); ++i)
                QTest::qWait(10);
            QDir(root).removeRecursively();
        });
        QVERIFY(!processGone(postmaster));
        ::kill(pid_t(child.processId()), SIGKILL);
        QVERIFY(child.waitForFinished());
        QTRY_VERIFY_WITH_TIMEOUT(processGone(postmaster), 15000);
        // An immediate shutdown: the socket is gone; the killed test's folder is ours to remove.
        QTRY_VERIFY_WITH_TIMEOUT(!QFileInfo::exists(root + QStringLiteral("/s/.s.PGSQL.5432")), 5000);
    }
};

QTEST_GUILESS_MAIN(TestPostgresTestServer)
#include "tst_postgrestestserver.moc"
