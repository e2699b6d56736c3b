// `sare db push` to a study on a real PostgreSQL 15 server of the test's own (docs/multisite.md):
// two sites at once, pushing again, a push killed halfway and the connection cut during one
// (each repeated to exactly one copy), the audit chain tampered, reordered or cut back (refused,
// first bad entry named, nothing stored), a newer schema, a session still running, a worker code
// two sites share, and the same report from a site's file and from the server.
#include "tests/study/ResultsLock.h"
#include "tests/study/StudyPushRig.h"

#include <QCryptographicHash>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QProcess>
#include <QTest>
#include <QThread>

#include <csignal>

using namespace push_rig;
using sare::storage::test::PostgresTestServer;

class TestStudyPush : public QObject {
    Q_OBJECT

    PostgresTestServer m_server;
    QTemporaryDir m_dir;
    QString m_study; // the study database's URL

    QString site(const QString &name) const { return m_dir.filePath(name + QStringLiteral(".sqlite")); }

    QString newStudyDatabase(const QString &name)
    {
        QString error;
        const QString url = m_server.url(name, &error);
        if (url.isEmpty())
            qFatal("%s", qPrintable(error));
        const QString store = m_dir.filePath(name + QStringLiteral("-files"));
        QDir().mkpath(store);
        const auto made = runSare({QStringLiteral("db"), QStringLiteral("study"), QStringLiteral("--db"), url,
                                   QStringLiteral("--create"), QStringLiteral("SARE multi-site"),
                                   QStringLiteral("--file-store"), store});
        if (made.exitCode != 0)
            qFatal("%s", made.err.constData());
        return url;
    }

    QProcess *startPush(const QString &sitePath, const QString &siteName)
    {
        auto *p = new QProcess(this);
        p->start(QStringLiteral(SARE_CLI_PATH),
                 {QStringLiteral("db"), QStringLiteral("push"), QStringLiteral("--db"), sitePath,
                  QStringLiteral("--to"), m_study, QStringLiteral("--site"), siteName,
                  QStringLiteral("--json")});
        return p;
    }

private slots:
    void initTestCase()
    {
        if (!PostgresTestServer::isInstalled())
            QSKIP("postgresql-15 is not installed (scripts/setup-debian.sh installs it)");
        QString error;
        QVERIFY2(m_server.start(&error), qPrintable(error));
        m_study = newStudyDatabase(QStringLiteral("study"));
        QVERIFY2(makeSite(m_dir, QStringLiteral("plant-a"), 2, 3, &error, 11), qPrintable(error));
        QVERIFY2(makeSite(m_dir, QStringLiteral("plant-b"), 1, 2, &error, 21), qPrintable(error));
    }

    void twoSitesPushAtOnce()
    {
        QProcess *a = startPush(site(QStringLiteral("plant-a")), QStringLiteral("plant-a"));
        QProcess *b = startPush(site(QStringLiteral("plant-b")), QStringLiteral("plant-b"));
        for (QProcess *p : {a, b}) {
            QVERIFY(p->waitForFinished(120000));
            QVERIFY2(p->exitCode() == 0, p->readAllStandardError().constData());
            const QJsonObject o = QJsonDocument::fromJson(p->readAllStandardOutput()).object();
            QCOMPARE(o[QStringLiteral("sessions_skipped")].toInt(), 0);
            QVERIFY(o[QStringLiteral("files_copied")].toInt() > 0);
        }
        QCOMPARE(count(m_study, QStringLiteral("SELECT count(*) FROM sessions")), qint64(3));
        QCOMPARE(count(m_study, QStringLiteral("SELECT count(*) FROM sites")), qint64(2));
        QCOMPARE(count(m_study, QStringLiteral("SELECT count(*) FROM site_audit_trail")), qint64(5));
        QCOMPARE(
            count(m_study,
                  QStringLiteral("SELECT count(*) FROM sessions WHERE study_id IS NULL OR site_id IS NULL")),
            qint64(0));
        // Each pushed file is in the store under its hash, with those bytes.
        QString error;
        const auto db = sare::storage::StudioDatabase::openReadOnly(m_study, &error);
        QSqlQuery q(db->connection());
        QVERIFY(q.exec(QStringLiteral("SELECT path, sha256 FROM files")));
        int files = 0;
        while (q.next()) {
            ++files;
            const QString path = q.value(0).toString();
            QVERIFY2(path.contains(q.value(1).toString()), qPrintable(path));
            QFile f(path);
            QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(path));
            QCOMPARE(QString::fromLatin1(
                         QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex()),
                     q.value(1).toString());
        }
        QVERIFY(files >= 15);
        QString which;
        QVERIFY2(oneCopyOfEach(m_study, &which), qPrintable(which));
        const auto verify = runSare({QStringLiteral("db"), QStringLiteral("verify"), QStringLiteral("--db"),
                                     m_study, QStringLiteral("--json")});
        QVERIFY2(verify.exitCode == 0, verify.err.constData());
        QCOMPARE(json(verify)[QStringLiteral("sites")].toArray().size(), 2);
    }

    void pushingAgainStoresNothingNew()
    {
        const qint64 rows = count(m_study, QStringLiteral("SELECT count(*) FROM scenario_runs"));
        const auto again = push(site(QStringLiteral("plant-a")), m_study);
        QVERIFY2(again.exitCode == 0, again.err.constData());
        const QJsonObject o = json(again);
        QCOMPARE(o[QStringLiteral("site")].toString(), QStringLiteral("plant-a"));
        QCOMPARE(o[QStringLiteral("sessions_pushed")].toInt(), 0);
        QCOMPARE(o[QStringLiteral("sessions_unchanged")].toInt(), 2);
        QCOMPARE(o[QStringLiteral("files_copied")].toInt(), 0);
        QCOMPARE(o[QStringLiteral("audit_entries_new")].toInt(), 0);
        QCOMPARE(count(m_study, QStringLiteral("SELECT count(*) FROM scenario_runs")), rows);
        // A site keeps the name of its first push.
        const auto renamed = push(site(QStringLiteral("plant-a")), m_study, QStringLiteral("plant-z"));
        QCOMPARE(renamed.exitCode, 1);
        QVERIFY2(renamed.err.contains("first pushed as site plant-a"), renamed.err.constData());
    }

    void sameReportFromTheSiteFileAndTheServer()
    {
        const qint64 serverSession =
            count(m_study, QStringLiteral(
                               "SELECT s.id FROM sessions s JOIN sites t ON t.id = s.site_id WHERE t.name = "
                               "'plant-b'"));
        const QString fromSite = m_dir.filePath(QStringLiteral("report-site"));
        const QString fromServer = m_dir.filePath(QStringLiteral("report-server"));
        const auto a =
            runSare({QStringLiteral("report"), QStringLiteral("--db"), site(QStringLiteral("plant-b")),
                     QStringLiteral("--session"), QStringLiteral("1"), QStringLiteral("--out"), fromSite});
        const auto b =
            runSare({QStringLiteral("report"), QStringLiteral("--db"), m_study, QStringLiteral("--session"),
                     QString::number(serverSession), QStringLiteral("--out"), fromServer});
        QVERIFY2(a.exitCode == 0, a.err.constData());
        QVERIFY2(b.exitCode == 0, b.err.constData());
        const auto bytes = [](const QString &path) {
            QFile f(path);
            f.open(QIODevice::ReadOnly);
            return f.readAll();
        };
        QCOMPARE(bytes(fromServer + QStringLiteral("/results.csv")),
                 bytes(fromSite + QStringLiteral("/results.csv")));
        QJsonObject site =
            QJsonDocument::fromJson(bytes(fromSite + QStringLiteral("/results.json"))).object();
        QJsonObject server =
            QJsonDocument::fromJson(bytes(fromServer + QStringLiteral("/results.json"))).object();
        // The result was made at the site; the report names the database it was read from.
        for (QJsonObject *o : {&site, &server})
            o->remove(QStringLiteral("audit_head"));
        QVERIFY(!site.isEmpty());
        QCOMPARE(server, site);
    }

    void pushKilledHalfwayThenRepeated()
    {
        QString error;
        QVERIFY2(makeSite(m_dir, QStringLiteral("plant-c"), 3, 1, &error, 31), qPrintable(error));
        {
            ResultsLock lock(m_server, QStringLiteral("study"));
            QProcess *p = startPush(site(QStringLiteral("plant-c")), QStringLiteral("plant-c"));
            QVERIFY(lock.waitForWaiter());
            ::kill(pid_t(p->processId()), SIGKILL);
            QVERIFY(p->waitForFinished());
        }
        // The session it was writing rolled back with its connection: no part of it is there.
        const QString ofC = QStringLiteral("(SELECT id FROM sites WHERE name = 'plant-c')");
        QCOMPARE(count(m_study, QStringLiteral("SELECT count(*) FROM sessions WHERE site_id = %1").arg(ofC)),
                 qint64(0));
        QCOMPARE(count(m_study, QStringLiteral("SELECT count(*) FROM trials WHERE site_id = %1").arg(ofC)),
                 qint64(0));
        QCOMPARE(
            count(m_study, QStringLiteral("SELECT count(*) FROM scenario_runs WHERE site_id = %1").arg(ofC)),
            qint64(0));
        const auto again = push(site(QStringLiteral("plant-c")), m_study);
        QVERIFY2(again.exitCode == 0, again.err.constData());
        QCOMPARE(json(again)[QStringLiteral("sessions_pushed")].toInt(), 3);
        QCOMPARE(count(m_study, QStringLiteral("SELECT count(*) FROM sessions WHERE site_id = %1").arg(ofC)),
                 qint64(3));
        QString which;
        QVERIFY2(oneCopyOfEach(m_study, &which), qPrintable(which));
    }

    void connectionCutDuringPushThenRepeated()
    {
        QString error;
        QVERIFY2(makeSite(m_dir, QStringLiteral("plant-d"), 2, 1, &error, 41), qPrintable(error));
        {
            ResultsLock lock(m_server, QStringLiteral("study"));
            QProcess *p = startPush(site(QStringLiteral("plant-d")), QStringLiteral("plant-d"));
            QVERIFY(lock.waitForWaiter());
            QVERIFY(lock.cutWaiters());
            QVERIFY(p->waitForFinished(60000));
            QCOMPARE(p->exitCode(), 1);
            const QByteArray err = p->readAllStandardError();
            qInfo().noquote() << err.trimmed();
            QVERIFY2(err.contains("session 1 was not stored") && err.contains("push again"), err.constData());
        }
        const QString ofD = QStringLiteral("(SELECT id FROM sites WHERE name = 'plant-d')");
        QCOMPARE(count(m_study, QStringLiteral("SELECT count(*) FROM sessions WHERE site_id = %1").arg(ofD)),
                 qint64(0));
        const auto again = push(site(QStringLiteral("plant-d")), m_study);
        QVERIFY2(again.exitCode == 0, again.err.constData());
        QCOMPARE(json(again)[QStringLiteral("sessions_pushed")].toInt(), 2);
        QString which;
        QVERIFY2(oneCopyOfEach(m_study, &which), qPrintable(which));
    }

    void tamperedChainIsRefusedAndNothingStored_data()
    {
        QTest::addColumn<QString>("how");
        QTest::addColumn<bool>("pushedBefore");
        QTest::addColumn<qint64>("firstBad");
        QTest::addColumn<QString>("words");
        QTest::newRow("entry edited in the file")
            << QStringLiteral("edit") << false << qint64(2) << QStringLiteral("Audit entry 2");
        QTest::newRow("entries 2 and 3 swapped")
            << QStringLiteral("swap") << false << qint64(2) << QStringLiteral("Audit entry 2");
        QTest::newRow("rewritten with the key after a push")
            << QStringLiteral("rewrite") << true << qint64(2) << QStringLiteral("audit entry 2");
        QTest::newRow("cut back with the key after a push")
            << QStringLiteral("truncate") << true << qint64(4) << QStringLiteral("cut back");
    }
    void tamperedChainIsRefusedAndNothingStored()
    {
        QFETCH(QString, how);
        QFETCH(bool, pushedBefore);
        QFETCH(qint64, firstBad);
        QFETCH(QString, words);
        QString error;
        const QString name = QStringLiteral("tamper-%1").arg(how);
        QVERIFY2(makeSite(m_dir, name, 1, 4, &error, 51), qPrintable(error));
        const QString path = site(name);
        if (pushedBefore) {
            const auto first = push(path, m_study, name);
            QVERIFY2(first.exitCode == 0, first.err.constData());
        }
        if (how == QLatin1String("edit")) {
            QVERIFY2(
                audit_rig::rawSql(path,
                                  {QStringLiteral("DROP TRIGGER audit_trail_no_update"),
                                   QStringLiteral("UPDATE audit_trail SET new_value = 250 WHERE seq = 2"),
                                   audit_rig::triggerSql(QStringLiteral("audit_trail_no_update"))},
                                  &error),
                qPrintable(error));
        } else if (how == QLatin1String("swap")) {
            QVERIFY2(
                audit_rig::rawSql(
                    path,
                    {QStringLiteral("DROP TRIGGER audit_trail_no_update"),
                     QStringLiteral("UPDATE audit_trail SET seq = -seq WHERE seq IN (2, 3)"),
                     QStringLiteral(
                         "UPDATE audit_trail SET seq = CASE seq WHEN -2 THEN 3 ELSE 2 END WHERE seq < 0"),
                     audit_rig::triggerSql(QStringLiteral("audit_trail_no_update"))},
                    &error),
                qPrintable(error));
        } else if (how == QLatin1String("rewrite")) {
            QVERIFY2(rewriteWithKey(
                         path, 2, 4, [](sare::storage::AuditRecord &r) { r.newValue += 10.0; }, &error),
                     qPrintable(error));
        } else {
            QVERIFY2(rewriteWithKey(
                         path, 4, 3, [](sare::storage::AuditRecord &) {}, &error),
                     qPrintable(error));
        }
        const QStringList tables{QStringLiteral("sites"),    QStringLiteral("site_audit_trail"),
                                 QStringLiteral("sessions"), QStringLiteral("workers"),
                                 QStringLiteral("pushes"),   QStringLiteral("files")};
        QList<qint64> before;
        for (const QString &t : tables)
            before << count(m_study, QStringLiteral("SELECT count(*) FROM %1").arg(t));
        const auto refused = push(path, m_study, name);
        qInfo().noquote() << refused.err.trimmed(); // the words the table in docs/multisite.md quotes
        QCOMPARE(refused.exitCode, 1);
        QVERIFY2(refused.err.contains(words.toUtf8()) && refused.err.contains("nothing was pushed"),
                 refused.err.constData());
        QCOMPARE(qint64(json(refused)[QStringLiteral("first_bad_audit_seq")].toDouble()), firstBad);
        for (int i = 0; i < tables.size(); ++i)
            QCOMPARE(count(m_study, QStringLiteral("SELECT count(*) FROM %1").arg(tables[i])), before[i]);
        // What the server holds of the site is still intact.
        const auto verify =
            runSare({QStringLiteral("db"), QStringLiteral("verify"), QStringLiteral("--db"), m_study});
        QVERIFY2(verify.exitCode == 0, verify.out.constData());
    }

    void newerSchemaOnTheServerIsRefused()
    {
        const QString url = newStudyDatabase(QStringLiteral("newer"));
        QString error;
        QVERIFY(m_server.execAsSuperuser(
            QStringLiteral("newer"),
            QStringLiteral("INSERT INTO schema_version VALUES (%1, '2027-01-01', 'later')")
                .arg(sare::storage::StudioDatabase::latestSchemaVersion() + 1),
            &error));
        const auto refused = push(site(QStringLiteral("plant-b")), url, QStringLiteral("plant-b"));
        QCOMPARE(refused.exitCode, 1);
        QVERIFY2(refused.err.contains("newer than the"), refused.err.constData());
        // Nothing was stored: with the newer row gone, the database holds no site.
        QVERIFY(m_server.execAsSuperuser(QStringLiteral("newer"),
                                         QStringLiteral("DELETE FROM schema_version WHERE version > %1")
                                             .arg(sare::storage::StudioDatabase::latestSchemaVersion()),
                                         &error));
        QCOMPARE(count(url, QStringLiteral("SELECT count(*) FROM sites")), qint64(0));
    }

    void runningSessionIsLeftForLater()
    {
        QString error;
        QVERIFY2(makeSite(m_dir, QStringLiteral("plant-e"), 1, 0, &error, 61), qPrintable(error));
        QVERIFY(audit_rig::rawSql(site(QStringLiteral("plant-e")),
                                  {QStringLiteral("UPDATE trials SET state = 'running', ended_utc = NULL")},
                                  &error));
        const auto run = push(site(QStringLiteral("plant-e")), m_study, QStringLiteral("plant-e"));
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QCOMPARE(json(run)[QStringLiteral("sessions_skipped")].toInt(), 1);
        QVERIFY(json(run)[QStringLiteral("skipped")].toArray().first().toString().contains(
            QLatin1String("still running")));
    }

    void workerCodeOfAnotherSiteIsRefused()
    {
        QString error;
        for (const char *name : {"fit-g", "fit-h"}) {
            const auto fit =
                runSare({QStringLiteral("fit"), QStringLiteral("--simulate"), QStringLiteral("--worker"),
                         QStringLiteral("W-001"), QStringLiteral("--height"), QStringLiteral("1.8"),
                         QStringLiteral("--mass"), QStringLiteral("75"), QStringLiteral("--db"),
                         site(QString::fromLatin1(name))});
            QVERIFY2(fit.exitCode == 0, fit.err.constData());
        }
        QVERIFY2(push(site(QStringLiteral("fit-g")), m_study, QStringLiteral("fit-g")).exitCode == 0,
                 "first site");
        const auto clash = push(site(QStringLiteral("fit-h")), m_study, QStringLiteral("fit-h"));
        QCOMPARE(clash.exitCode, 1);
        QVERIFY2(clash.err.contains("worker code W-001 is already the study's worker of site fit-g"),
                 clash.err.constData());
        QCOMPARE(count(m_study, QStringLiteral("SELECT count(*) FROM sites WHERE name = 'fit-h'")),
                 qint64(0));
    }
};

QTEST_GUILESS_MAIN(TestStudyPush)
#include "tst_studypush.moc"
