// The studio database on a real PostgreSQL 15 server of the test's own (PostgresTestServer):
// the one schema and migration path, the records, the keyed audit trail and its tamper checks,
// a newer schema and another program's database refused, the writer lock between connections.
#include "core/storage/StudioDatabase.h"
#include "tests/storage/AuditTamperRig.h"
#include "tests/storage/PostgresTestServer.h"

#include <QElapsedTimer>
#include <QSqlQuery>
#include <QTest>
#include <QTimeZone>

#include <future>

using namespace sare::storage;
using sare::storage::test::PostgresTestServer;

class TestStudioDatabasePostgres : public QObject {
    Q_OBJECT

    PostgresTestServer m_server;

    QString url(const QString &db)
    {
        QString error;
        const QString u = m_server.url(db, &error);
        if (u.isEmpty())
            qFatal("%s", qPrintable(error));
        return u;
    }

private slots:
    void initTestCase()
    {
        if (!PostgresTestServer::isInstalled())
            QSKIP("postgresql-15 is not installed (scripts/setup-debian.sh installs it)");
        QString error;
        QVERIFY2(m_server.start(&error), qPrintable(error));
    }

    void emptyServerDatabaseGetsTheLatestSchema()
    {
        QString error;
        const QString u = url(QStringLiteral("fresh"));
        {
            const auto db = StudioDatabase::open(u, &error);
            QVERIFY2(db, qPrintable(error));
            QVERIFY(db->isServer());
            QCOMPARE(db->schemaVersion(), StudioDatabase::latestSchemaVersion());
            QVERIFY2(db->auditChainAtOpen().intact, qPrintable(db->auditChainAtOpen().message));
            QVERIFY(!db->path().contains(QLatin1String("password")));
        }
        // Opened again it is migrated no further, and a read-only open reads it but writes nothing.
        const auto again = StudioDatabase::open(u, &error);
        QVERIFY2(again, qPrintable(error));
        QCOMPARE(again->schemaVersion(), StudioDatabase::latestSchemaVersion());
        const auto reader = StudioDatabase::openReadOnly(u, &error);
        QVERIFY2(reader, qPrintable(error));
        WorkerRecord w;
        w.code = QStringLiteral("W-RO");
        w.heightM = 1.8;
        w.massKg = 80;
        w.createdUtc = QDateTime::currentDateTimeUtc();
        QVERIFY(!reader->addWorker(w, &error));
        QVERIFY2(error.contains(QLatin1String("read-only")), qPrintable(error));
    }

    void recordsRoundTripWithEveryDigit()
    {
        QString error;
        const auto db = StudioDatabase::open(url(QStringLiteral("records")), &error);
        QVERIFY2(db, qPrintable(error));
        WorkerRecord w;
        w.code = QStringLiteral("W-017");
        w.heightM = 0.1 + 0.2 + 1.5; // not a short decimal
        w.massKg = 67.3;
        w.createdUtc = QDateTime(QDate(2026, 12, 1), QTime(8, 30), QTimeZone::utc());
        w.notes = QStringLiteral("Grüße, ‘quotes’ and 'apostrophes'");
        const auto id = db->addWorker(w, &error);
        QVERIFY2(id, qPrintable(error));
        QVERIFY(!db->addWorker(w, &error)); // the code is taken
        const auto back = db->worker(*id);
        QVERIFY(back);
        QCOMPARE(back->code, w.code);
        QCOMPARE(back->heightM, w.heightM); // bit for bit
        QCOMPARE(back->massKg, w.massKg);
        QCOMPARE(back->notes, w.notes);
        ParameterSetRecord set;
        set.workerId = *id;
        set.name = QStringLiteral("fitted");
        set.savedUtc = w.createdUtc;
        set.savedBy = QStringLiteral("clinician");
        set.json = QByteArrayLiteral("{\"activation_kpa\": 255.5}");
        const auto setId = db->saveParameterSet(set, &error);
        QVERIFY2(setId, qPrintable(error));
        QCOMPARE(db->parameterSet(*setId)->json, set.json);
    }

    void auditTrailIsKeyedAndTamperShows()
    {
        QString error;
        const QString u = url(QStringLiteral("audit"));
        const auto db = StudioDatabase::open(u, &error);
        QVERIFY2(db, qPrintable(error));
        for (int i = 1; i <= 4; ++i)
            QVERIFY2(db->appendAudit(audit_rig::entry(i), &error), qPrintable(error));
        AuditChainCheck check = db->verifyAuditChain();
        QVERIFY2(check.intact, qPrintable(check.message));
        QCOMPARE(check.rowsChecked, 4);
        // The triggers hold for anyone but a superuser who disables them.
        QVERIFY(!m_server.execAsSuperuser(
            QStringLiteral("audit"), QStringLiteral("UPDATE audit_trail SET new_value = 1 WHERE seq = 2"),
            &error));
        QVERIFY2(error.contains(QLatin1String("append-only")), qPrintable(error));
        QVERIFY(!m_server.execAsSuperuser(QStringLiteral("audit"), QStringLiteral("DELETE FROM audit_head"),
                                          &error));
        QVERIFY2(m_server.execAsSuperuser(
                     QStringLiteral("audit"),
                     QStringLiteral("ALTER TABLE audit_trail DISABLE TRIGGER audit_trail_no_update;"
                                    " UPDATE audit_trail SET new_value = 1 WHERE seq = 2"),
                     &error),
                 qPrintable(error));
        check = db->verifyAuditChain();
        QVERIFY(!check.intact);
        QCOMPARE(check.firstBadSeq, qint64(2));
        QVERIFY2(check.message.contains(QLatin1String("Audit entry 2")), qPrintable(check.message));
        QVERIFY2(check.message.contains(QLatin1String("audit_trail_no_update")), qPrintable(check.message));
        QVERIFY(!db->appendAudit(audit_rig::entry(5), &error)); // a broken trail takes no entry
    }

    void replacedTriggerBreaksTheChain()
    {
        QString error;
        const auto db = StudioDatabase::open(url(QStringLiteral("trigger")), &error);
        QVERIFY2(db, qPrintable(error));
        QVERIFY(db->appendAudit(audit_rig::entry(1), &error));
        QVERIFY2(m_server.execAsSuperuser(
                     QStringLiteral("trigger"),
                     QStringLiteral(
                         "CREATE OR REPLACE FUNCTION audit_trail_no_delete_fn() RETURNS trigger LANGUAGE "
                         "plpgsql AS $$ BEGIN RETURN OLD; END $$"),
                     &error),
                 qPrintable(error));
        const AuditChainCheck check = db->verifyAuditChain();
        QVERIFY(!check.intact);
        QVERIFY2(check.message.contains(QLatin1String("audit_trail_no_delete")), qPrintable(check.message));
    }

    void newerSchemaIsRefusedInWords()
    {
        QString error;
        const QString u = url(QStringLiteral("newer"));
        QVERIFY2(StudioDatabase::open(u, &error), qPrintable(error));
        const int newer = StudioDatabase::latestSchemaVersion() + 1;
        QVERIFY2(m_server.execAsSuperuser(
                     QStringLiteral("newer"),
                     QStringLiteral("INSERT INTO schema_version VALUES (%1, '2027-01-01', 'from a "
                                    "newer program')")
                         .arg(newer),
                     &error),
                 qPrintable(error));
        for (const bool readOnly : {false, true}) {
            const auto db =
                readOnly ? StudioDatabase::openReadOnly(u, &error) : StudioDatabase::open(u, &error);
            QVERIFY(!db);
            QVERIFY2(error.contains(QStringLiteral("schema version %1, newer").arg(newer)),
                     qPrintable(error));
        }
    }

    void anotherProgramsDatabaseIsLeftAlone()
    {
        QString error;
        const QString u = url(QStringLiteral("foreign"));
        QVERIFY(m_server.execAsSuperuser(
            QStringLiteral("foreign"), QStringLiteral("CREATE TABLE customers (id int, name text)"), &error));
        QVERIFY(!StudioDatabase::open(u, &error));
        QVERIFY2(error.contains(QLatin1String("another program's tables (customers)")), qPrintable(error));
        // Nothing was created there.
        QVERIFY(!m_server.execAsSuperuser(QStringLiteral("foreign"),
                                          QStringLiteral("SELECT 1 FROM schema_version"), &error));
    }

    void unreachableServerSaysSoQuickly()
    {
        QString error;
        QElapsedTimer t;
        t.start();
        QVERIFY(!StudioDatabase::open(
            QStringLiteral("postgresql://nobody@/nothing?host=/nonexistent-sare-dir"), &error));
        QVERIFY2(error.contains(QLatin1String("/nonexistent-sare-dir")), qPrintable(error));
        QVERIFY(t.elapsed() < 15000);
    }

    // The advisory writer lock keeps two writers from chaining onto the same head.
    void twoWritersAppendWithoutBreakingTheChain()
    {
        const QString u = url(QStringLiteral("writers"));
        QString error;
        QVERIFY2(StudioDatabase::open(u, &error), qPrintable(error));
        const auto writer = [u](int first) {
            QString why;
            const auto db = StudioDatabase::open(u, &why);
            if (!db)
                return why;
            for (int i = 0; i < 15; ++i)
                if (!db->appendAudit(audit_rig::entry(first + i), &why))
                    return why;
            return QString();
        };
        std::future<QString> a = std::async(std::launch::async, writer, 0);
        std::future<QString> b = std::async(std::launch::async, writer, 100);
        QCOMPARE(a.get(), QString());
        QCOMPARE(b.get(), QString());
        const auto db = StudioDatabase::open(u, &error);
        const AuditChainCheck check = db->verifyAuditChain();
        QVERIFY2(check.intact, qPrintable(check.message));
        QCOMPARE(check.rowsChecked, 30);
    }
};

QTEST_GUILESS_MAIN(TestStudioDatabasePostgres)
#include "tst_studiodatabasepostgres.moc"
