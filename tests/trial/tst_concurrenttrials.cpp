// Two `sare trial run --db` on one studio database at once (an operator with
// two terminals, or CI): both finish, each registers its own session, trial,
// runs and files, and the database stays intact. It once failed 1 run in 4
// with "database is locked" (a read that pinned a WAL snapshot before a write).
#include "../app/SareCli.h"

#include "core/storage/StudioDatabase.h"
#include "core/storage/TrialStore.h"

#include "tests/trial/ShortProtocol.h"
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QtTest>

namespace {

QString writeProtocol(const QTemporaryDir &dir)
{
    sare::test::ShortProtocol p;
    p.liftsPerScenario = 2;
    p.restS = 2;
    p.baselineS = 1;
    return sare::test::writeShortProtocol(dir, p);
}

} // namespace

class TestConcurrentTrials : public QObject {
    Q_OBJECT

private slots:
    void twoTrialsOnOneDatabaseAtOnce()
    {
        QTemporaryDir tmp;
        const QString db = tmp.filePath("studio.sqlite");
        const QString protocol = writeProtocol(tmp);
        constexpr int kRounds = 3; // the old failure showed in 1 of 4 pairs
        for (int round = 0; round < kRounds; ++round) {
            std::vector<std::unique_ptr<QProcess>> runs;
            for (int i = 0; i < 2; ++i) {
                auto p = std::make_unique<QProcess>();
                p->start(QStringLiteral(SARE_CLI_PATH),
                         {"trial", "run", "--simulate", "--subjects", QStringLiteral("%1-%1").arg(i + 1),
                          "--out", tmp.filePath(QStringLiteral("r%1-%2").arg(round).arg(i)), "--protocol",
                          protocol, "--db", db});
                runs.push_back(std::move(p));
            }
            for (auto &p : runs) {
                QVERIFY(p->waitForFinished(120000));
                // stderr without Qt's XDG_RUNTIME_DIR notice, so the failure's reason shows.
                const QByteArray err = p->readAllStandardError();
                QVERIFY2(p->exitStatus() == QProcess::NormalExit && p->exitCode() == 0,
                         err.mid(err.indexOf('\n') + 1).right(2000).constData());
            }
        }
        QString error;
        auto studio = sare::storage::StudioDatabase::open(db, &error);
        QVERIFY2(studio, qPrintable(error));
        QSqlQuery q(studio->connection());
        QVERIFY(q.exec("PRAGMA integrity_check") && q.next());
        QCOMPARE(q.value(0).toString(), QStringLiteral("ok"));
        QVERIFY(q.exec("PRAGMA foreign_key_check"));
        QVERIFY(!q.next());
        const sare::storage::TrialStore store(*studio);
        QCOMPARE(store.sessions().size(), 2 * kRounds);
        for (const auto &s : store.sessions()) {
            const auto trials = store.trials(s.id);
            QCOMPARE(trials.size(), 1);
            QCOMPARE(trials[0].state, sare::storage::TrialState::Complete);
            QCOMPARE(store.scenarioRuns(trials[0].id).size(), 4);
            const auto files = store.files(trials[0].id);
            QCOMPARE(files.size(), 5);
            for (const auto &f : files)
                QCOMPARE(f.sha256.size(), 64);
            QCOMPARE(store.results(s.id).size(), 1);
        }
    }
};

QTEST_GUILESS_MAIN(TestConcurrentTrials)
#include "tst_concurrenttrials.moc"
