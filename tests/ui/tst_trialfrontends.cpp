// The two front ends of the one trial service (docs/trials.md) run the same trial: one protocol
// and one simulated worker (subject 1, seed 1) through `sare trial run --simulate --db` and
// through the Trials screen on a lockstep session of the studio's composition, the operator
// pressing Begin lifting as soon as the instructions show. Both studio databases then hold the
// same scenario runs, the same lifts (times in the recording, peak strain, validity and reason),
// the same exclusions and result; both recordings of each run hold the same strain and EMG,
// sample for sample. Any rule one front end adds or lacks (a tick, an arming, a late sample,
// the assistance noted) shows up here as a difference.

#include "../app/SareCli.h"
#include "TrialScreenRig.h"
#include "app/studio/StudioSuitSession.h"
#include "core/storage/StudioDatabase.h"
#include "core/storage/TrialStore.h"

#include <QJsonDocument>
#include <QSettings>
#include <QStandardPaths>

using namespace sare;
using namespace sare::testing;

namespace {

constexpr double kTickS = 0.02;   // the service's step in both front ends
constexpr double kSettleS = 0.5;  // the suit's time before the trial starts (SimulatedTrial)
constexpr double kLimitS = 400.0; // simulated; the short protocol needs about 70 s

struct StoredTrialView {
    QList<storage::StoredScenarioRun> runs;
    QJsonObject result;
    QString state;
};

StoredTrialView storedTrial(const QString &dbPath)
{
    StoredTrialView v;
    QString error;
    const auto db = storage::StudioDatabase::open(dbPath, &error);
    if (!db) {
        qWarning("%s: %s", qPrintable(dbPath), qPrintable(error));
        return v;
    }
    const storage::TrialStore store(*db);
    const QList<storage::StoredTrial> trials = store.trials(std::nullopt);
    if (trials.size() != 1)
        return v;
    v.state = storage::trialStateName(trials[0].state);
    v.runs = store.scenarioRuns(trials[0].id);
    const QList<storage::StoredResult> results = store.results(trials[0].sessionId);
    if (!results.isEmpty())
        v.result = QJsonDocument::fromJson(results.back().json).object();
    return v;
}

QString jsonText(const QJsonValue &v)
{
    return QString::fromUtf8(
        QJsonDocument(QJsonObject{{QStringLiteral("v"), v}}).toJson(QJsonDocument::Compact));
}

QString describe(const storage::StoredLift &l)
{
    return QStringLiteral("lift %1 [%2, %3] s peak %4 %% %5 %6")
        .arg(l.index)
        .arg(l.startS, 0, 'f', 6)
        .arg(l.endS, 0, 'f', 6)
        .arg(l.peakStrainPct, 0, 'f', 6)
        .arg(l.valid ? QStringLiteral("valid") : QStringLiteral("invalid"), l.invalidReason);
}

} // namespace

class TestTrialFrontEnds : public QObject {
    Q_OBJECT
    QTemporaryDir m_settings;
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase()
    {
        if (qEnvironmentVariableIsSet("SARE_KEEP_TEST_DIR"))
            m_dir.setAutoRemove(false);
        qInfo("files in %s", qPrintable(m_dir.path()));
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("SARE Studio Test"));
        QCoreApplication::setApplicationName(QStringLiteral("trialfrontends"));
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_settings.path());
    }

    void theScreenAndTheCommandLineStoreTheSameTrial()
    {
        // Three lifts per scenario at the worker's own pace (4.5 s), one rest, a short baseline.
        const QString protocol = writeProtocol(m_dir, QStringLiteral("short.json"),
                                               {{QStringLiteral("lifts_per_scenario"), 3},
                                                {QStringLiteral("cadence_s"), 5.0},
                                                {QStringLiteral("rest_s"), 2}});
        QVERIFY(!protocol.isEmpty());

        // The command line.
        const QString cliDb = m_dir.filePath(QStringLiteral("cli.sqlite"));
        const QString cliOut = m_dir.filePath(QStringLiteral("cli"));
        const test::CliRun cli = test::runSare({"trial", "run", "--simulate", "--subjects", "1", "--protocol",
                                                protocol, "--out", cliOut, "--db", cliDb, "--json"});
        QVERIFY2(cli.exitCode == 0, cli.err.constData());

        // The Trials screen, on the studio's composition of the same worker in lockstep.
        const QString screenDb = m_dir.filePath(QStringLiteral("screen.sqlite"));
        const QString screenOut = m_dir.filePath(QStringLiteral("screen"));
        {
            QString error;
            auto db = storage::StudioDatabase::open(screenDb, &error);
            QVERIFY2(db, qPrintable(error));
            devices::LiveSignals live;
            studio::StudioSessionFactory factory;
            composition::SimulatedWorker worker; // subject 1 of seed 1, as `--subjects 1`
            worker.lockstep = true;
            worker.followsCues = true;
            factory.setSimulatedWorker(worker);
            ui::SuitConnection connection(factory, live);
            ui::LiveHistory history(live);
            ui::MainWindow window;
            auto *screen = new ui::TrialScreen(connection, history, db.get());
            window.addScreen(ui::TrialScreen::screenId(), screen, QStringLiteral("Trials"));
            window.showScreen(ui::TrialScreen::screenId());
            window.resize(1280, 800);
            window.show();
            QVERIFY(connection.connectTo(QStringLiteral("sim")));
            auto *handle = dynamic_cast<studio::StudioSuitSession *>(connection.handle());
            QVERIFY(handle && handle->composed().lockstep());
            composition::ComposedSuitSession &composed = handle->composed();
            runtime::SuitSession &session = composed.session();
            composed.advance(kSettleS);
            session.pollEvents();
            history.drain();

            ui::LiveTrialDriver &driver = screen->driver();
            driver.setPacedByCaller(true);
            screen->setup().setProtocolFile(protocol);
            screen->setup().setSubject(QStringLiteral("S01"), 1);
            screen->setup().setOutputDir(screenOut);
            auto *start = window.findChild<QPushButton *>(QStringLiteral("trialStartButton"));
            QVERIFY(start && start->isEnabled());
            QTest::mouseClick(start, Qt::LeftButton);
            QVERIFY(driver.isRunning());
            double simulatedS = 0.0;
            while (driver.isRunning() && simulatedS < kLimitS) {
                composed.advance(kTickS);
                simulatedS += kTickS;
                session.pollEvents();
                history.drain();
                driver.tick();
                if (driver.isRunning() && driver.runner()->phase() == TrialPhase::Instructions &&
                    start->isEnabled())
                    QTest::mouseClick(start, Qt::LeftButton); // Begin lifting
                // The window repaints in the suit's lockstep barrier: an event loop run here, between
                // the service's step and the suit's, would let the session's wall-clock service timer
                // apply an arming one frame earlier than the command line does.
            }
            QVERIFY2(!driver.isRunning(), "the screen's trial did not end");
            QVERIFY(driver.runner()->record().finished);
            connection.disconnectSuit();
        }

        const StoredTrialView a = storedTrial(cliDb);
        const StoredTrialView b = storedTrial(screenDb);
        QCOMPARE(a.state, QStringLiteral("complete"));
        QCOMPARE(b.state, a.state);
        QCOMPARE(b.runs.size(), a.runs.size());
        QCOMPARE(a.runs.size(), 4);
        for (qsizetype i = 0; i < a.runs.size(); ++i) {
            const storage::StoredScenarioRun &x = a.runs[i];
            const storage::StoredScenarioRun &y = b.runs[i];
            QCOMPARE(y.recording, x.recording);
            QCOMPARE(y.scenario, x.scenario);
            QCOMPARE(y.attempt, x.attempt);
            QCOMPARE(y.state, x.state);
            QCOMPARE(y.validLifts, x.validLifts);
            QCOMPARE(y.note, x.note);
            QCOMPARE(y.lifts.size(), x.lifts.size());
            for (std::size_t k = 0; k < x.lifts.size(); ++k)
                QCOMPARE(describe(y.lifts[k]), describe(x.lifts[k]));

            // The same signal in both recordings, sample for sample.
            const QString file = x.recording + QStringLiteral(".edf");
            const storage::Recording rx = storage::RecordingReader().read(QDir(cliOut).filePath(file));
            const storage::Recording ry = storage::RecordingReader().read(QDir(screenOut).filePath(file));
            for (const char *name : {"Strain", "EMG 1", "Controller state"}) {
                const storage::Channel *cx = rx.findChannel(QLatin1String(name));
                const storage::Channel *cy = ry.findChannel(QLatin1String(name));
                QVERIFY2(cx && cy, name);
                QVERIFY2(cx->samples == cy->samples,
                         qPrintable(QStringLiteral("%1 %2: %3 and %4 samples differ")
                                        .arg(x.recording, QLatin1String(name))
                                        .arg(cx->samples.size())
                                        .arg(cy->samples.size())));
            }
        }
        // The result, exclusions included, as each database stored it.
        QVERIFY(!a.result.isEmpty());
        for (const char *key : {"subjects", "group", "exclusions"})
            QVERIFY2(a.result.value(QLatin1String(key)) == b.result.value(QLatin1String(key)),
                     qPrintable(QStringLiteral("%1 differs:\n%2\n%3")
                                    .arg(QLatin1String(key), jsonText(a.result.value(QLatin1String(key))),
                                         jsonText(b.result.value(QLatin1String(key))))));
    }
};

QTEST_MAIN(TestTrialFrontEnds)
#include "tst_trialfrontends.moc"
