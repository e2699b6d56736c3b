// The pooled study report from a PostgreSQL server and from an SQLite study file gives the same
// numbers (docs/reports.md, "Pooled reports"; issue 22, point 5): two sites' own databases, each
// with a simulated trial of 2 subjects (`sare trial run --simulate --db`), pushed with `sare db
// push` into a study on a private PostgreSQL 15 server of the test's own and into a study file;
// `sare report --db URL --study` and `--db FILE --study` then write the same results.json and
// results.csv, byte for byte, with and without --site.
#include "tests/app/SareCli.h"
#include "tests/storage/PostgresTestServer.h"
#include "tests/trial/ShortProtocol.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

using sare::storage::test::PostgresTestServer;
using sare::test::runSare;

namespace {

QByteArray readBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestStudyReportServer : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    PostgresTestServer m_server;
    QString m_url;
    QString m_file;

    QString path(const QString &name) const { return m_dir.filePath(name); }

    // A study called LIFT on `db`, both sites pushed to it.
    void makeStudy(const QString &db, const QString &store)
    {
        QDir().mkpath(path(store));
        auto r = runSare({"db", "study", "--db", db, "--create", "LIFT", "--file-store", path(store)});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        for (const QString &site : {QStringLiteral("Leeds"), QStringLiteral("Turin")}) {
            r = runSare({"db", "push", "--db", path(site.toLower() + ".sqlite"), "--to", db, "--site", site});
            QVERIFY2(r.exitCode == 0, r.err.constData());
        }
    }

    void compareReports(const QStringList &sites, const QString &name)
    {
        QStringList siteArgs;
        for (const QString &s : sites)
            siteArgs << "--site" << s;
        const auto server =
            runSare(QStringList{"report", "--db", m_url, "--study", "LIFT", "--out", path(name + "-server")} +
                    siteArgs);
        QVERIFY2(server.exitCode == 0, server.err.constData());
        const auto file =
            runSare(QStringList{"report", "--db", m_file, "--study", "LIFT", "--out", path(name + "-file")} +
                    siteArgs);
        QVERIFY2(file.exitCode == 0, file.err.constData());
        const QByteArray json = readBytes(path(name + "-server/results.json"));
        QVERIFY(!json.isEmpty());
        QCOMPARE(json, readBytes(path(name + "-file/results.json")));
        QCOMPARE(readBytes(path(name + "-server/results.csv")), readBytes(path(name + "-file/results.csv")));
        const QJsonObject o = QJsonDocument::fromJson(json).object();
        QCOMPARE(o["sites"].toArray().size(), sites.isEmpty() ? 2 : int(sites.size()));
        QVERIFY(readBytes(path(name + "-server/report.pdf")).startsWith("%PDF-"));
    }

private slots:
    void initTestCase()
    {
        if (!PostgresTestServer::isInstalled())
            QSKIP("postgresql-15 is not installed (scripts/setup-debian.sh installs it)");
        QVERIFY(m_dir.isValid());
        QString error;
        QVERIFY2(m_server.start(&error), qPrintable(error));
        m_url = m_server.url(QStringLiteral("study"), &error);
        QVERIFY2(!m_url.isEmpty(), qPrintable(error));
        m_file = path("study.sqlite");
        const QString protocol = sare::test::writeShortProtocol(m_dir);
        for (const auto &[site, seed] : {std::pair{"leeds", "3"}, std::pair{"turin", "9"}}) {
            const QString name = QString::fromLatin1(site);
            const auto r =
                runSare({"trial", "run", "--simulate", "--subjects", "2", "--seed", seed, "--protocol",
                         protocol, "--db", path(name + ".sqlite"), "--out", path(name + "-run")},
                        300000);
            QVERIFY2(r.exitCode == 0, r.err.constData());
        }
        makeStudy(m_url, "server-files");
        makeStudy(m_file, "file-files");
    }

    void testServerAndFileGiveTheSameReport() { compareReports({}, "all"); }

    void testServerAndFileGiveTheSameReportForOneSite() { compareReports({"Turin"}, "turin"); }

    void testAnUnknownSiteOnTheServerIsExitOne()
    {
        const auto r =
            runSare({"report", "--db", m_url, "--study", "LIFT", "--site", "Oslo", "--out", path("oslo")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("no site called Oslo has pushed to this database (sites: Leeds, Turin)"),
                 r.err.constData());
        QVERIFY(!QFileInfo::exists(path("oslo")));
    }
};

QTEST_GUILESS_MAIN(TestStudyReportServer)
#include "tst_studyreportserver.moc"
