// The stored fault history: sessions and their faults in a studio database file, acknowledged
// once, and refused every other change (a deleted or edited fault, a second acknowledgement).

#include "core/storage/FaultLog.h"
#include "core/storage/StudioDatabase.h"

#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>

using namespace sare::storage;

class TestFaultLog : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

    std::unique_ptr<StudioDatabase> openFresh(const QString &name)
    {
        QString error;
        auto db = StudioDatabase::open(m_dir.filePath(name), &error);
        if (!db)
            qWarning("%s", qPrintable(error));
        return db;
    }

    static FaultEntry entry(const QString &code, double atS)
    {
        return FaultEntry{QDateTime::currentDateTimeUtc(), atS,   code,
                          QStringLiteral("what happened"), 412.0, 200.0};
    }

private Q_SLOTS:
    void storesFaultsOfEachSessionNewestFirst()
    {
        auto db = openFresh(QStringLiteral("a.sqlite"));
        QVERIFY(db);
        FaultLog log(db->connection());
        QString error;
        const auto first = log.openSession(QStringLiteral("sim"), QStringLiteral("anna"),
                                           QDateTime::currentDateTimeUtc(), &error);
        QVERIFY2(first, qPrintable(error));
        QVERIFY(log.append(*first, entry(QStringLiteral("sensor-silence"), 1.5), &error));
        QVERIFY(log.closeSession(*first, QDateTime::currentDateTimeUtc(), &error));
        const auto second = log.openSession(QStringLiteral("socketcan:can0"), QStringLiteral("ben"),
                                            QDateTime::currentDateTimeUtc(), &error);
        QVERIFY(second && *second != *first);
        QVERIFY(log.append(*second, entry(QStringLiteral("e-stop"), 0.25), &error));

        const QList<StoredFault> faults = log.recent(10, &error);
        QCOMPARE(faults.size(), 2);
        QCOMPARE(faults[0].fault.code, QStringLiteral("e-stop"));
        QCOMPARE(faults[0].connection, QStringLiteral("socketcan:can0"));
        QCOMPARE(faults[1].fault.code, QStringLiteral("sensor-silence"));
        QCOMPARE(faults[1].fault.sessionTimeS, 1.5);
        QCOMPARE(faults[1].fault.value, 412.0);
        QCOMPARE(faults[1].fault.limit, 200.0);
        QVERIFY(!faults[0].acknowledged());
        QCOMPARE(log.recent(1, &error).size(), 1);
    }

    void acknowledgesOnceAndOnlyThatSession()
    {
        auto db = openFresh(QStringLiteral("b.sqlite"));
        QVERIFY(db);
        FaultLog log(db->connection());
        QString error;
        const qint64 a = *log.openSession(QStringLiteral("sim"), QStringLiteral("anna"),
                                          QDateTime::currentDateTimeUtc(), &error);
        const qint64 b = *log.openSession(QStringLiteral("sim:2"), QStringLiteral("anna"),
                                          QDateTime::currentDateTimeUtc(), &error);
        QVERIFY(log.append(a, entry(QStringLiteral("e-stop"), 1.0), &error));
        QVERIFY(log.append(a, entry(QStringLiteral("over-thrust"), 2.0), &error));
        QVERIFY(log.append(b, entry(QStringLiteral("e-stop"), 1.0), &error));
        const QDateTime when = QDateTime::currentDateTimeUtc();
        QCOMPARE(log.acknowledgeAll(a, when, QStringLiteral("anna"), &error), std::optional<int>(2));
        // Nothing left to acknowledge: the first acknowledgement stands.
        QCOMPARE(log.acknowledgeAll(a, when.addSecs(60), QStringLiteral("ben"), &error),
                 std::optional<int>(0));
        const QList<StoredFault> faults = log.recent(10, &error);
        QVERIFY(!faults[0].acknowledged()); // session b's
        QCOMPARE(faults[1].acknowledgedBy, QStringLiteral("anna"));
        QCOMPARE(faults[2].acknowledgedUtc.toMSecsSinceEpoch(), when.toMSecsSinceEpoch());
    }

    void refusesEditsAndDeletions()
    {
        auto db = openFresh(QStringLiteral("c.sqlite"));
        QVERIFY(db);
        FaultLog log(db->connection());
        QString error;
        const qint64 s = *log.openSession(QStringLiteral("sim"), QStringLiteral("anna"),
                                          QDateTime::currentDateTimeUtc(), &error);
        QVERIFY(log.append(s, entry(QStringLiteral("e-stop"), 1.0), &error));
        QSqlQuery q(db->connection());
        QVERIFY(!q.exec(QStringLiteral("DELETE FROM faults")));
        QVERIFY(q.lastError().text().contains(QStringLiteral("append-only")));
        QVERIFY(!q.exec(QStringLiteral("UPDATE faults SET value = 1")));
        QVERIFY(q.lastError().text().contains(QStringLiteral("acknowledged once")));
        QVERIFY(log.acknowledgeAll(s, QDateTime::currentDateTimeUtc(), QStringLiteral("anna"), &error));
        QVERIFY(!q.exec(QStringLiteral("UPDATE faults SET acknowledged_by = 'mallory'")));
        // Half an acknowledgement is refused by the table itself.
        QVERIFY(log.append(s, entry(QStringLiteral("e-stop"), 2.0), &error));
        QVERIFY(!q.exec(QStringLiteral("UPDATE faults SET acknowledged_utc = '2026-01-01T00:00:00Z' "
                                       "WHERE acknowledged_utc IS NULL")));
        QCOMPARE(log.recent(10, &error)[1].acknowledgedBy, QStringLiteral("anna"));
    }

    void aFaultOfNoSessionIsRefused()
    {
        auto db = openFresh(QStringLiteral("d.sqlite"));
        QVERIFY(db);
        FaultLog log(db->connection());
        QString error;
        QVERIFY(!log.append(4711, entry(QStringLiteral("e-stop"), 1.0), &error));
        QVERIFY(!error.isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestFaultLog)
#include "tst_faultlog.moc"
