// Every command that takes --db FILE takes a postgresql:// URL too (docs/multisite.md): a worker
// fitted, a trial run and listed, its report made and the audit trail verified, all on a private
// PostgreSQL 15 server of the test's own; a URL with a password is refused without echoing it.
#include "tests/app/SareCli.h"
#include "tests/storage/PostgresTestServer.h"
#include "tests/trial/ShortProtocol.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using sare::storage::test::PostgresTestServer;
using sare::test::runSare;

class TestServerDatabaseCli : public QObject {
    Q_OBJECT

    PostgresTestServer m_server;
    QTemporaryDir m_dir;
    QString m_url;

private slots:
    void initTestCase()
    {
        if (!PostgresTestServer::isInstalled())
            QSKIP("postgresql-15 is not installed (scripts/setup-debian.sh installs it)");
        QString error;
        QVERIFY2(m_server.start(&error), qPrintable(error));
        m_url = m_server.url(QStringLiteral("studio"), &error);
        QVERIFY2(!m_url.isEmpty(), qPrintable(error));
    }

    void fitTrialListReportVerifyOnTheServer()
    {
        const auto fit = runSare({"fit", "--simulate", "--worker", "W-901", "--height", "1.76", "--mass",
                                  "71", "--db", m_url, "--json"});
        QVERIFY2(fit.exitCode == 0, fit.err.constData());
        const QString out = m_dir.filePath(QStringLiteral("trial"));
        const auto trial =
            runSare({"trial", "run", "--simulate", "--subjects", "1", "--worker", "W-901", "--protocol",
                     sare::test::writeShortProtocol(m_dir), "--db", m_url, "--out", out});
        QVERIFY2(trial.exitCode == 0, trial.err.constData());
        const auto list = runSare({"trial", "list", "--db", m_url, "--json"});
        QVERIFY2(list.exitCode == 0, list.err.constData());
        const QJsonArray sessions = QJsonDocument::fromJson(list.out).object().value("sessions").toArray();
        QCOMPARE(sessions.size(), 1);
        const auto report =
            runSare({"report", "--db", m_url, "--session", "1", "--out", m_dir.filePath("report"), "--json"});
        QVERIFY2(report.exitCode == 0, report.err.constData());
        QVERIFY(QFile::exists(m_dir.filePath("report/report.pdf")));
        QVERIFY(QJsonDocument::fromJson(report.out)
                    .object()
                    .value("input")
                    .toString()
                    .startsWith("postgresql://"));
        const auto verify = runSare({"db", "verify", "--db", m_url});
        QVERIFY2(verify.exitCode == 0, verify.out.constData());
    }

    void urlWithPasswordIsRefusedUnrepeated()
    {
        QString url = m_url;
        url.replace(QStringLiteral("sare_test@"), QStringLiteral("sare_test:Hunter2pw@"));
        for (const QStringList &args :
             {QStringList{"trial", "list", "--db", url}, QStringList{"db", "verify", "--db", url},
              QStringList{"report", "--db", url, "--session", "1", "--out", m_dir.filePath("x")}}) {
            const auto r = runSare(args);
            QVERIFY2(r.exitCode == 1, r.err.constData());
            QVERIFY2(r.err.contains("pgpass"), r.err.constData());
            QVERIFY(!r.err.contains("Hunter2pw") && !r.out.contains("Hunter2pw"));
        }
    }
};

QTEST_GUILESS_MAIN(TestServerDatabaseCli)
#include "tst_serverdatabasecli.moc"
