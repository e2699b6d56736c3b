#pragma once
// Holds a push inside a session's transaction (tst_studypush): a raw superuser connection with
// LOCK TABLE results held open; a push reaches that table last in each session, so it waits
// there with the session's other rows written, to be killed or cut off.

#include "tests/storage/PostgresTestServer.h"

#include <QElapsedTimer>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTest>
#include <QThread>

namespace push_rig {

using sare::storage::test::PostgresTestServer;

// A raw connection that holds `LOCK TABLE results` until it is closed: a push then waits
// inside its first session's transaction, with that session's other rows already written.
struct ResultsLock {
    QString name = QStringLiteral("results-lock");
    QSqlDatabase db;
    ResultsLock(const PostgresTestServer &server, const QString &database)
    {
        db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), name);
        db.setHostName(server.socketDir());
        db.setPort(server.port());
        db.setUserName(server.user());
        db.setDatabaseName(database);
        QVERIFY(db.open());
        QSqlQuery q(db);
        QVERIFY(q.exec(QStringLiteral("BEGIN")));
        QVERIFY(q.exec(QStringLiteral("LOCK TABLE results IN ACCESS EXCLUSIVE MODE")));
    }
    // Until a backend of the study waits on a lock (the push, inside its transaction).
    bool waitForWaiter(int timeoutMs = 60000)
    {
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < timeoutMs) {
            QSqlQuery q(db);
            // Inside a transaction the statistics views keep their first snapshot.
            q.exec(QStringLiteral("SELECT pg_stat_clear_snapshot()"));
            if (q.exec(
                    QStringLiteral("SELECT count(*) FROM pg_stat_activity WHERE wait_event_type = 'Lock'")) &&
                q.next() && q.value(0).toInt() > 0)
                return true;
            QThread::msleep(20);
        }
        return false;
    }
    // Ends the waiting backend's connection from the server's side, as a dropped network
    // would, while the lock still holds it inside its transaction.
    bool cutWaiters()
    {
        QSqlQuery q(db);
        return q.exec(QStringLiteral("SELECT count(pg_terminate_backend(pid)) FROM pg_stat_activity WHERE "
                                     "wait_event_type = 'Lock'")) &&
               q.next() && q.value(0).toInt() >= 1;
    }
    void release()
    {
        if (db.isOpen()) {
            QSqlQuery q(db);
            q.exec(QStringLiteral("ROLLBACK"));
            db.close();
        }
    }
    ~ResultsLock()
    {
        release();
        db = QSqlDatabase();
        QSqlDatabase::removeDatabase(name);
    }
};

} // namespace push_rig
