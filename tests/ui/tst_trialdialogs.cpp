// The Trials screen's questions (TrialDialogs.cpp) on a lockstep session of the studio's
// composition: a "Mark lift invalid" dialog opened at lift 2 holds lift 2 while the trial counts
// two more lifts behind it, and OK excludes lift 2 (in the runner and in the studio database),
// not the newest lift; a repeat asked in one scenario run and answered in the next repeats
// nothing; a finished trial is read-only on the screen. And a baseline during which the worker
// moved is refused on the screen with the Fitting screen's words and recorded again.

#include "TrialScreenRig.h"
#include "app/studio/StudioSuitSession.h"
#include "core/storage/StudioDatabase.h"
#include "core/storage/TrialStore.h"

#include <QInputDialog>
#include <QLabel>
#include <QSettings>
#include <QStandardPaths>

using namespace sare;
using namespace sare::testing;

namespace {
constexpr double kTickS = 0.02;
constexpr double kLimitS = 300.0; // simulated; the protocol needs about 70 s
} // namespace

class TestTrialDialogs : public QObject {
    Q_OBJECT
    QTemporaryDir m_settings;
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("SARE Studio Test"));
        QCoreApplication::setApplicationName(QStringLiteral("trialdialogs"));
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_settings.path());
    }

    void aDialogActsOnWhatItNamedWhenItOpenedAndAFinishedTrialIsReadOnly()
    {
        const QString protocol =
            writeProtocol(m_dir, QStringLiteral("held.json"),
                          {{QStringLiteral("scenarios"), QJsonArray{QStringLiteral("unloaded-unassisted"),
                                                                    QStringLiteral("loaded-unassisted")}},
                           {QStringLiteral("lifts_per_scenario"), 5},
                           {QStringLiteral("cadence_s"), 5.0}});
        QVERIFY(!protocol.isEmpty());
        QString error;
        auto db = storage::StudioDatabase::open(m_dir.filePath(QStringLiteral("held.sqlite")), &error);
        QVERIFY2(db, qPrintable(error));
        devices::LiveSignals live;
        studio::StudioSessionFactory factory;
        composition::SimulatedWorker worker;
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
        composed.advance(0.5);
        session.pollEvents();
        history.drain();

        ui::LiveTrialDriver &driver = screen->driver();
        driver.setPacedByCaller(true);
        screen->setup().setProtocolFile(protocol);
        screen->setup().setSubject(QStringLiteral("H01"), 1);
        screen->setup().setOutputDir(m_dir.filePath(QStringLiteral("held")));
        auto *start = window.findChild<QPushButton *>(QStringLiteral("trialStartButton"));
        auto *invalid = window.findChild<QPushButton *>(QStringLiteral("trialInvalidButton"));
        auto *repeat = window.findChild<QPushButton *>(QStringLiteral("trialRepeatButton"));
        QTest::mouseClick(start, Qt::LeftButton);
        QVERIFY(driver.isRunning());
        double simulatedS = 0.0;
        // The suit and the trial one step on; Begin lifting pressed (through the screen: a click
        // would not reach a window behind an open dialog) whenever the runner waits for it.
        const auto runUntil = [&](const std::function<bool()> &done) {
            while (driver.isRunning() && !done() && simulatedS < kLimitS) {
                composed.advance(kTickS);
                simulatedS += kTickS;
                session.pollEvents();
                history.drain();
                driver.tick();
                if (driver.isRunning() && driver.runner()->phase() == TrialPhase::Instructions &&
                    !driver.runner()->paused() && !driver.waitingForArm())
                    screen->primaryAction();
            }
            return done();
        };
        const auto &runs = [&]() -> const std::vector<trial::ScenarioRun> & {
            return driver.runner()->record().runs;
        };

        // Lift 2 counted: the dialog opens naming it, with its time and place in the run.
        QVERIFY(runUntil([&] {
            return driver.runner()->phase() == TrialPhase::Lifting && driver.runner()->validLifts() == 2;
        }));
        QVERIFY(invalid->isEnabled());
        screen->markLastLiftInvalid();
        auto *dialog = qobject_cast<QInputDialog *>(screen->openQuestion());
        QVERIFY(dialog && dialog->isVisible());
        QVERIFY2(dialog->labelText().contains(QStringLiteral("Mark lift 2 (")) &&
                     dialog->labelText().contains(QStringLiteral(" s into unloaded-unassisted)")),
                 qPrintable(dialog->labelText()));
        QVERIFY(
            dialog->labelText().contains(QStringLiteral("Esc is the E-stop; cancel with Cancel (Alt+C)")));
        QCOMPARE(dialog->cancelButtonText(), QStringLiteral("&Cancel"));
        QVERIFY(!invalid->isEnabled() && !repeat->isEnabled()); // one question at a time
        // The trial runs on behind the dialog: two more lifts are counted.
        QVERIFY(runUntil([&] { return driver.runner()->validLifts() == 4; }));
        QCOMPARE(runs().size(), std::size_t(1));
        dialog->setTextValue(QStringLiteral("knees bent"));
        dialog->accept();
        QVERIFY(!runs()[0].lifts[1].valid);
        QCOMPARE(runs()[0].lifts[1].invalidReason, QStringLiteral("knees bent"));
        QVERIFY(runs()[0].lifts[3].valid);          // the newest lift, which a "last lift" would have taken
        QCOMPARE(driver.runner()->validLifts(), 3); // one more is cued
        QVERIFY(!screen->openQuestion());

        // A repeat asked in run 1 and answered once run 2 is lifting repeats nothing.
        QVERIFY(repeat->isEnabled());
        screen->repeatScenario();
        dialog = qobject_cast<QInputDialog *>(screen->openQuestion());
        QVERIFY(dialog && dialog->labelText().contains(QStringLiteral("Repeat unloaded-unassisted run 1?")));
        QVERIFY(
            runUntil([&] { return driver.runner()->phase() == TrialPhase::Lifting && runs().size() == 2; }));
        dialog->accept();
        QCOMPARE(runs().size(), std::size_t(2));
        QCOMPARE(runs()[0].outcome, trial::RunOutcome::Completed);
        QCOMPARE(runs()[1].outcome, trial::RunOutcome::InProgress);
        auto *message = window.findChild<QLabel *>(QStringLiteral("trialMessage"));
        QVERIFY2(message->text().contains(QStringLiteral("moved on")), qPrintable(message->text()));

        QVERIFY(runUntil([&] { return !driver.isRunning(); }));
        QVERIFY(driver.runner()->record().finished);

        // The database holds lift 2 of the first run excluded, with the operator's reason.
        storage::TrialStore store(*db);
        const QList<storage::StoredTrial> trials = store.trials(std::nullopt);
        QCOMPARE(trials.size(), 1);
        const QList<storage::StoredScenarioRun> stored = store.scenarioRuns(trials[0].id);
        QCOMPARE(stored.size(), 2);
        QVERIFY(!stored[0].lifts[1].valid);
        QCOMPARE(stored[0].lifts[1].invalidReason, QStringLiteral("knees bent"));
        for (std::size_t i = 0; i < stored[0].lifts.size(); ++i)
            QVERIFY2(i == 1 || stored[0].lifts[i].valid, qPrintable(QString::number(i + 1)));
        QCOMPARE(stored[0].validLifts, 5);

        // Finished: read-only here (lifts of a finished trial are excluded on the Reports screen).
        QVERIFY(!invalid->isEnabled() && !repeat->isEnabled());
        screen->markLastLiftInvalid();
        QVERIFY(!screen->openQuestion());
        QVERIFY(!driver.markLiftInvalid({0, 1}, QStringLiteral("late"), &error));
        QVERIFY2(error.contains(QStringLiteral("Reports screen")), qPrintable(error));
        QCOMPARE(store.scenarioRuns(trials[0].id)[0].validLifts, 5);
        driver.waitForResult();
        connection.disconnectSuit();
    }

    // The trial's baseline is judged as the Fitting screen's is: a worker who stoops during it is
    // refused with the Fitting screen's words on the screen, and the baseline is recorded again.
    void aBaselineThatMovesIsRefusedOnTheScreenAndRecordedAgain()
    {
        Rig rig;
        QVERIFY(rig.open());
        rig.prepare(
            writeProtocol(m_dir, QStringLiteral("baseline.json"), {{QStringLiteral("baseline_s"), 5}}),
            QStringLiteral("B01"), m_dir.filePath(QStringLiteral("baseline")));
        QTest::mouseClick(rig.button("trialStartButton"), Qt::LeftButton);
        QCOMPARE(rig.phase(), TrialPhase::Baseline);
        // The simulated worker lifts at its own pace (every 3.6 s) instead of standing still.
        QVERIFY(rig.connection.setSimulatedWorkerFollowsCues(false));
        QVERIFY(rig.runUntil([&] { return rig.runner()->baselineAttempt() == 2; }, 15000));
        auto *message = rig.window.findChild<QLabel *>(QStringLiteral("trialMessage"));
        QVERIFY2(message->text().startsWith(
                     QStringLiteral("Baseline refused, recording it again: The worker was not still")),
                 qPrintable(message->text()));
        QCOMPARE(rig.phase(), TrialPhase::Baseline);
        // Standing still, the next one is accepted and the scenarios begin.
        QVERIFY(rig.connection.setSimulatedWorkerFollowsCues(true));
        QVERIFY(rig.runUntil([&] { return rig.phase() != TrialPhase::Baseline; }, 20000));
        QCOMPARE(rig.phase(), TrialPhase::Instructions);
        const QStringList marks = annotations(
            QDir(m_dir.filePath(QStringLiteral("baseline"))).filePath(QStringLiteral("B01-baseline.edf")));
        QVERIFY2(marks.contains(QStringLiteral("baseline start, attempt 2")) &&
                     marks.contains(QStringLiteral("baseline end")),
                 qPrintable(marks.join('|')));
        QVERIFY(std::any_of(marks.begin(), marks.end(), [](const QString &m) {
            return m.startsWith(QStringLiteral("baseline refused"));
        }));
    }
};

QTEST_MAIN(TestTrialDialogs)
#include "tst_trialdialogs.moc"
