// sare report --db FILE --study NAME [--site S]... --out DIR (docs/reports.md, "Pooled reports"),
// the real binary on a real study file: two sites' own databases, each with a simulated trial of
// 2 subjects (`sare trial run --simulate --db`, different seeds), pushed with `sare db push` into
// one SQLite study database made by `sare db study --create`. Turin's database also holds a
// session that never got a result (registered, no trial run: inserted in its file here), which
// the push carries over and the report must list as skipped. The refusals are tested on rows
// written into the study file by hand: what a study database could hold, not what a push makes.
#include "SareCli.h"
#include "tests/trial/ShortProtocol.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QUuid>
#include <QtTest>

#include <cmath>

using sare::test::runSare;

namespace {

QByteArray readBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QJsonObject readJson(const QString &path)
{
    return QJsonDocument::fromJson(readBytes(path)).object();
}

QJsonObject efficiencyOf(const QJsonObject &result)
{
    return result["group"].toObject()["efficiency"].toObject();
}

// Runs SQL on the study file through a connection of its own, closed at the end.
bool execAll(const QString &file, const QStringList &statements, QString *error)
{
    const QString name = QUuid::createUuid().toString();
    bool ok = true;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        db.setDatabaseName(file);
        ok = db.open();
        QSqlQuery q(db);
        for (const QString &s : statements) {
            if (!ok)
                break;
            ok = q.exec(s);
            if (!ok)
                *error = s + QStringLiteral(": ") + q.lastError().text();
        }
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
    return ok;
}

QString sqlText(const QByteArray &json)
{
    return QStringLiteral("'") + QString::fromUtf8(json).replace(QLatin1Char('\''), QStringLiteral("''")) +
           QStringLiteral("'");
}

} // namespace

class TestPooledReportCli : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_db;
    QString m_protocol;

    QString path(const QString &name) const { return m_dir.filePath(name); }

    sare::test::CliRun report(const QStringList &extra, const QString &out)
    {
        return runSare(QStringList{"report", "--db", m_db, "--out", path(out)} + extra);
    }

    // A site's own database NAME.sqlite with one trial, its files in NAME-run.
    void trial(const QString &name, const QString &seed)
    {
        const auto r = runSare({"trial", "run", "--simulate", "--subjects", "2", "--seed", seed, "--protocol",
                                m_protocol, "--db", path(name + ".sqlite"), "--out", path(name + "-run")},
                               300000);
        QVERIFY2(r.exitCode == 0, r.err.constData());
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_db = path("study.sqlite");
        m_protocol = sare::test::writeShortProtocol(m_dir);
        trial("leeds", "1");
        trial("turin", "7");
        QString error;
        QVERIFY2(
            execAll(
                path("turin.sqlite"),
                {"INSERT INTO sessions (started_utc, operator_name, kind, protocol_name, protocol_json, "
                 "subjects, out_dir) SELECT started_utc, operator_name, kind, protocol_name, protocol_json, "
                 "subjects, out_dir FROM sessions WHERE id = 1"},
                &error),
            qPrintable(error));
        QDir().mkpath(path("store"));
        auto r = runSare({"db", "study", "--db", m_db, "--create", "LIFT", "--file-store", path("store")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        for (const QString &site : {QStringLiteral("Leeds"), QStringLiteral("Turin")}) {
            r = runSare(
                {"db", "push", "--db", path(site.toLower() + ".sqlite"), "--to", m_db, "--site", site});
            QVERIFY2(r.exitCode == 0, r.err.constData());
        }
    }

    void testOneSitePooledGivesThatSessionsNumbersExactly()
    {
        // The same session reported from the site's own database, as it was before the push.
        auto r = runSare({"report", "--db", path("leeds.sqlite"), "--session", "1", "--out", path("single")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        r = report({"--study", "LIFT", "--site", "Leeds", "--json"}, "leeds");
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject single = readJson(path("single/results.json"));
        const QJsonObject pooled = readJson(path("leeds/results.json"));
        QVERIFY(!efficiencyOf(single).isEmpty());
        // Every group number (mean, SD, CI, t-test, sample size), to the last bit.
        QCOMPARE(efficiencyOf(pooled), efficiencyOf(single));
        QCOMPARE(pooled["group"].toObject()["subjects"].toArray(), (QJsonArray{"Leeds/S01", "Leeds/S02"}));
        QCOMPARE(pooled["sites"].toArray().size(), 1);
        QCOMPARE(efficiencyOf(pooled["sites"].toArray()[0].toObject()), efficiencyOf(single));
        QCOMPARE(pooled["skipped_sessions"].toArray().size(), 0);
        QCOMPARE(QJsonDocument::fromJson(r.out).object()["study"].toString(), QStringLiteral("LIFT"));
    }

    void testBothSitesArePooledWithTheSiteColumnAndBreakdown()
    {
        const auto r = report({"--study", "LIFT"}, "all");
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject pooled = readJson(path("all/results.json"));
        const QJsonObject leeds = readJson(path("leeds-run/results.json"));
        const QJsonObject turin = readJson(path("turin-run/results.json"));
        QCOMPARE(pooled["group"].toObject()["subjects"].toArray(),
                 (QJsonArray{"Leeds/S01", "Leeds/S02", "Turin/S01", "Turin/S02"}));
        // The pooled mean E is the mean over the four subjects' E, as each trial computed them.
        for (const char *measure : {"peak_loaded", "peak_unloaded", "iemg_loaded", "iemg_unloaded"}) {
            double sum = 0.0;
            for (const QJsonObject &site : {leeds, turin})
                for (const QJsonValue s : site["subjects"].toArray())
                    sum += s["efficiency"][QLatin1String(measure)].toDouble();
            const double mean = efficiencyOf(pooled)[QLatin1String(measure)].toObject()["mean"].toDouble();
            QVERIFY2(std::fabs(mean - sum / 4.0) < 1e-15, measure);
            QCOMPARE(efficiencyOf(pooled)[QLatin1String(measure)].toObject()["n"].toInt(), 4);
        }
        const QJsonArray sites = pooled["sites"].toArray();
        QCOMPARE(sites.size(), 2);
        QCOMPARE(sites[1]["site"].toString(), QStringLiteral("Turin"));
        QCOMPARE(efficiencyOf(sites[0].toObject()), efficiencyOf(leeds));
        QCOMPARE(efficiencyOf(sites[1].toObject()), efficiencyOf(turin));
        const QJsonArray sessions = pooled["sessions"].toArray();
        QCOMPARE(sessions.size(), 2);
        // Global ids as the push gave them: the site database's id and the row's id there.
        QVERIFY2(sessions[1]["uid"].toString().endsWith("/sessions/1"),
                 qPrintable(sessions[1]["uid"].toString()));
        QVERIFY(sessions[0]["uid"].toString() != sessions[1]["uid"].toString());
        QCOMPARE(sessions[1]["site"].toString(), QStringLiteral("Turin"));
        // The session without a result is said, not dropped in silence.
        const QJsonArray skipped = pooled["skipped_sessions"].toArray();
        QCOMPARE(skipped.size(), 1);
        QCOMPARE(skipped[0]["session"].toInteger(), 3);
        QCOMPARE(skipped[0]["reason"].toString(), QStringLiteral("no result stored yet"));
        QVERIFY2(r.err.contains("skipped session 3 (site Turin"), r.err.constData());
        QVERIFY2(r.out.contains("Assist efficiency E per site") && r.out.contains("Turin (sessions 2, n 2)"),
                 r.out.constData());

        const QByteArray csv = readBytes(path("all/results.csv"));
        QVERIFY(csv.startsWith("site,level,subject,scenario,"));
        QVERIFY(csv.contains("\nTurin,lift,S01,unloaded-unassisted,1,1,peak,"));
        QVERIFY(csv.contains("\n,group,,,,,efficiency.peak_loaded,"));
        QVERIFY(csv.contains("\nLeeds,site,,,,,efficiency.iemg_unloaded,"));
        QVERIFY(readBytes(path("all/report.pdf")).startsWith("%PDF-"));

        // Again without --force: refused, the report kept.
        const auto again = report({"--study", "LIFT"}, "all");
        QCOMPARE(again.exitCode, 1);
        QVERIFY2(again.err.contains("report.pdf"), again.err.constData());
    }

    void testSiteFilterPoolsOnlyThoseSites()
    {
        const auto r = report({"--study", "LIFT", "--site", "Turin"}, "turin");
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject pooled = readJson(path("turin/results.json"));
        QCOMPARE(pooled["group"].toObject()["subjects"].toArray(), (QJsonArray{"Turin/S01", "Turin/S02"}));
        QCOMPARE(efficiencyOf(pooled), efficiencyOf(readJson(path("turin-run/results.json"))));
        QCOMPARE(pooled["skipped_sessions"].toArray().size(), 1);
    }

    void testUnknownSiteOrStudyIsExitOneInWords()
    {
        auto r = report({"--study", "LIFT", "--site", "Leeds", "--site", "Nowhere"}, "none");
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("no site called Nowhere") && r.err.contains("sites: Leeds, Turin"),
                 r.err.constData());
        r = report({"--study", "NOPE"}, "none");
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("no study called NOPE (it holds: LIFT)"), r.err.constData());
        r = runSare({"report", "--db", path("absent.sqlite"), "--study", "LIFT", "--out", path("none")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("absent.sqlite: no such database"), r.err.constData());
        QVERIFY(!QFileInfo::exists(path("none")));
        QVERIFY(!QFileInfo::exists(path("absent.sqlite")));
    }

    void testASiteWithNoResultIsExitOneNamingTheSkipped()
    {
        QString error;
        QVERIFY2(
            execAll(
                m_db,
                {"INSERT INTO sites (name, database_id, audit_key, first_push_utc) VALUES ('Oslo', "
                 "'33333333-3333-4333-8333-333333333333', printf('%064d', 3), '2026-12-24T12:00:00.000Z')",
                 "INSERT INTO sessions (started_utc, operator_name, kind, protocol_name, protocol_json, "
                 "subjects, out_dir, uid, site_id, study_id) SELECT started_utc, operator_name, kind, "
                 "protocol_name, protocol_json, subjects, out_dir, '33333333-3333-4333-8333-333333333333:1', "
                 "3, 1 FROM sessions WHERE id = 1"},
                &error),
            qPrintable(error));
        const auto r = report({"--study", "LIFT", "--site", "Oslo"}, "oslo");
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(
            r.err.contains("study LIFT (sites Oslo) has no session with a stored result") &&
                r.err.contains("session 4 (site Oslo, uid 33333333-3333-4333-8333-333333333333:1): no result "
                               "stored yet"),
            r.err.constData());
        QVERIFY(!QFileInfo::exists(path("oslo")));
        QVERIFY2(execAll(m_db, {"DELETE FROM sessions WHERE id = 4", "DELETE FROM sites WHERE name = 'Oslo'"},
                         &error),
                 qPrintable(error));
    }

    void testAnUnreadableStoredResultIsSkippedWithTheReason()
    {
        QString error;
        QVERIFY2(
            execAll(
                m_db,
                {"INSERT INTO sites (name, database_id, audit_key, first_push_utc) VALUES ('Graz', "
                 "'55555555-5555-4555-8555-555555555555', printf('%064d', 5), '2026-12-24T12:00:00.000Z')",
                 "INSERT INTO sessions (started_utc, operator_name, kind, protocol_name, protocol_json, "
                 "subjects, out_dir, uid, site_id, study_id) SELECT started_utc, operator_name, kind, "
                 "protocol_name, protocol_json, subjects, out_dir, 'graz:1', (SELECT id FROM sites WHERE "
                 "name = 'Graz'), 1 FROM sessions WHERE id = 1",
                 "INSERT INTO results (session_id, computed_utc, format_version, json, subjects) VALUES "
                 "((SELECT max(id) FROM sessions), '2026-12-24T12:00:00.000Z', 1, "
                 "'{\"format\": \"sare-trial-result\", \"version\": 1}', 2)"},
                &error),
            qPrintable(error));
        const auto r = report({"--study", "LIFT", "--site", "Graz", "--site", "Leeds", "--json"}, "graz");
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonArray skipped = readJson(path("graz/results.json"))["skipped_sessions"].toArray();
        QCOMPARE(skipped.size(), 1);
        QCOMPARE(skipped[0]["site"].toString(), QStringLiteral("Graz"));
        QVERIFY2(skipped[0]["reason"].toString().startsWith("its stored result cannot be read: "),
                 qPrintable(skipped[0]["reason"].toString()));
        QVERIFY2(r.err.contains("(site Graz, uid graz:1): its stored result cannot be read"),
                 r.err.constData());
        QCOMPARE(efficiencyOf(readJson(path("graz/results.json"))),
                 efficiencyOf(readJson(path("single/results.json"))));
        QVERIFY2(
            execAll(m_db,
                    {"DELETE FROM results WHERE session_id = (SELECT max(id) FROM sessions)",
                     "DELETE FROM sessions WHERE uid = 'graz:1'", "DELETE FROM sites WHERE name = 'Graz'"},
                    &error),
            qPrintable(error));
    }

    void testResultsAnalysedOtherwiseAreRefusedNamingTheSessions()
    {
        // A Bergen session whose stored result was analysed with a 20 Hz band-pass.
        QJsonObject result = readJson(path("leeds-run/results.json"));
        QJsonObject pipeline = result["pipeline"].toObject();
        pipeline["bandpass_low_hz"] = 20;
        result["pipeline"] = pipeline;
        QString error;
        QVERIFY2(
            execAll(
                m_db,
                {"INSERT INTO sites (name, database_id, audit_key, first_push_utc) VALUES ('Bergen', "
                 "'44444444-4444-4444-8444-444444444444', printf('%064d', 4), '2026-12-24T12:00:00.000Z')",
                 "INSERT INTO sessions (started_utc, operator_name, kind, protocol_name, protocol_json, "
                 "subjects, out_dir, uid, site_id, study_id) SELECT started_utc, operator_name, kind, "
                 "protocol_name, protocol_json, subjects, out_dir, '44444444-4444-4444-8444-444444444444:1', "
                 "(SELECT id FROM sites WHERE name = 'Bergen'), 1 FROM sessions WHERE id = 1",
                 "INSERT INTO results (session_id, computed_utc, format_version, json, subjects) VALUES "
                 "((SELECT max(id) FROM sessions), '2026-12-24T12:00:00.000Z', 1, " +
                     sqlText(QJsonDocument(result).toJson()) + ", 2)"},
                &error),
            qPrintable(error));
        const auto r = report({"--study", "LIFT", "--site", "Bergen", "--site", "Leeds"}, "mixed");
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("cannot pool session 1 (site Leeds) with session ") &&
                     r.err.contains(
                         " (site Bergen): analysed with other EMG pipeline settings (bandpass_low_hz 50 "
                         "against 20)"),
                 r.err.constData());
        QVERIFY(!QFileInfo::exists(path("mixed")));
        // Bergen alone is one analysis: it pools.
        QCOMPARE(report({"--study", "LIFT", "--site", "Bergen"}, "bergen").exitCode, 0);
    }

    void testUsageErrorsAreExitTwo()
    {
        QCOMPARE(runSare({"report", "--study", "LIFT", "--out", path("u")}).exitCode, 2);
        QCOMPARE(report({"--study", "LIFT", "--session", "1"}, "u").exitCode, 2);
        QCOMPARE(report({"--site", "Leeds", "--session", "1"}, "u").exitCode, 2);
        QCOMPARE(report({"--study", " "}, "u").exitCode, 2);
        QCOMPARE(report({"--study", "LIFT", "--site", ""}, "u").exitCode, 2);
        QCOMPARE(runSare({"report", "--db", m_db, "--study", "LIFT"}).exitCode, 2);
        QVERIFY(!QFileInfo::exists(path("u")));
    }
};

QTEST_GUILESS_MAIN(TestPooledReportCli)
#include "tst_pooledreportcli.moc"
