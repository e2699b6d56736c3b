// The Trials screen runs a protocol on the simulated suit (issue 11): the
// runner's actions reach the session (assisted scenarios armed, unassisted
// disarmed), lifts are counted from the simulated worker's strain, each run is
// an EDF+ file with the runner's annotations, pause freezes the timers and
// disarms, a lift is marked invalid with a reason, abort keeps the files, and a
// fault or a closed session stops the trial safely.

#include "TrialScreenRig.h"
#include "ui/trial/TrialCuePanel.h"

#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QTableWidget>
#include <cmath>
#include <map>

using namespace sare;
using namespace sare::testing;
using trial::TrialPhase;

class TestTrialScreen : public QObject {
    Q_OBJECT
    QTemporaryDir m_settings;

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("SARE Studio Test"));
        QCoreApplication::setApplicationName(QStringLiteral("trials"));
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_settings.path());
    }

    void aBadProtocolFileIsRefusedWithTheField()
    {
        QTemporaryDir dir;
        Rig rig;
        QVERIFY(rig.open());
        const QString bad =
            writeProtocol(dir, QStringLiteral("bad.json"), {{QStringLiteral("lifts_per_scenario"), 0}});
        rig.prepare(bad, QStringLiteral("B01"), dir.filePath(QStringLiteral("out")));
        auto *error = rig.window.findChild<QLabel *>(QStringLiteral("trialSetupError"));
        QVERIFY(error->isVisible());
        QVERIFY2(error->text().contains(QStringLiteral("lifts_per_scenario")), qPrintable(error->text()));
        QVERIFY2(error->text().contains(QStringLiteral("bad.json")), qPrintable(error->text()));
        QTest::mouseClick(rig.button("trialStartButton"), Qt::LeftButton);
        QVERIFY(rig.runner() == nullptr); // nothing started
        QVERIFY(!QDir(dir.filePath(QStringLiteral("out"))).exists());
        QVERIFY(rig.capture(QStringLiteral("trials-bad-protocol")));

        // A subject code that could be a name with spaces, or a path, is refused too.
        rig.prepare(writeProtocol(dir, QStringLiteral("good.json"), {}), QStringLiteral("../x y"),
                    dir.filePath(QStringLiteral("out")));
        QVERIFY(!error->isVisible());
        QTest::mouseClick(rig.button("trialStartButton"), Qt::LeftButton);
        QVERIFY(rig.runner() == nullptr);
        QVERIFY(error->text().contains(QStringLiteral("subject")));
    }

    void runsTheFourScenariosWithAssistanceFollowingThem()
    {
        QTemporaryDir dir;
        Rig rig;
        QVERIFY(rig.open());
        const QString out = dir.filePath(QStringLiteral("recordings"));
        rig.prepare(writeProtocol(dir, QStringLiteral("short.json"), {}), QStringLiteral("T01"), out);
        QVERIFY(rig.capture(QStringLiteral("trials-prepare")));

        // Which scenario each counted lift belonged to, and whether the suit could assist then.
        // Whether the suit assisted as each lift was counted; a lift the runner itself found
        // lifted in the wrong state (arming refused while bent after Resume) is invalid and left out.
        std::map<std::pair<trial::TrialScenario, int>, bool> liftAssist;
        QObject::connect(&rig.screen->driver(), &ui::LiveTrialDriver::trialEvent, &rig.window,
                         [&](const trial::TrialEvent &e) {
                             if (e.kind == trial::TrialEventKind::LiftCounted)
                                 liftAssist[{*e.scenario, e.lift}] = rig.connection.isAssistActive();
                             else if (e.kind == trial::TrialEventKind::LiftInvalidated)
                                 liftAssist.erase({*e.scenario, e.lift});
                         });
        QTest::mouseClick(rig.button("trialStartButton"), Qt::LeftButton);
        QCOMPARE(rig.phase(), TrialPhase::Baseline);
        QVERIFY(rig.connection.session()->status().recording);
        // The protocol arms the suit; the strip's Arm is off by hand while the trial runs.
        QPushButton *arm = rig.button("armButton");
        QTRY_VERIFY_WITH_TIMEOUT(!arm->isEnabled(), kTimeoutMs);
        QVERIFY2(arm->toolTip().contains(QStringLiteral("a trial is running")), qPrintable(arm->toolTip()));

        // Pause in the first rest: the timer stands still; Space pauses and resumes.
        QVERIFY(rig.runUntil([&] { return rig.phase() == TrialPhase::Rest; }, 20000));
        auto *liftCount = rig.window.findChild<QLabel *>(QStringLiteral("trialLiftCount"));
        QTest::keyClick(&rig.window, Qt::Key_Space);
        QVERIFY(rig.runner()->paused());
        const double remaining = rig.runner()->remainingS();
        QTest::qWait(600);
        QCOMPARE(rig.runner()->remainingS(), remaining);
        QCOMPARE(rig.window.findChild<QLabel *>(QStringLiteral("trialPhase"))->text(),
                 QStringLiteral("Paused"));
        QVERIFY(rig.button("trialPauseButton")->text().startsWith(QStringLiteral("Resume")));
        QTest::keyClick(&rig.window, Qt::Key_Space);
        QVERIFY(!rig.runner()->paused());

        // Loaded, unassisted: the live count and the cue pulse.
        const int pulsesBefore = rig.screen->cue().pulses();
        QVERIFY(rig.runUntil(
            [&] { return rig.phase() == TrialPhase::Lifting && rig.runner()->validLifts() == 1; }, 20000));
        QCOMPARE(liftCount->text(), QStringLiteral("lift 2 of 2"));
        QVERIFY(rig.screen->cue().pulses() > pulsesBefore);
        QVERIFY(rig.capture(QStringLiteral("trials-lifting")));

        // Unloaded, assisted: pause disarms during lifting, resume arms again.
        QVERIFY(rig.runUntil(
            [&] {
                return rig.phase() == TrialPhase::Lifting && rig.runner()->currentScenario() &&
                       trial::isAssisted(*rig.runner()->currentScenario());
            },
            30000));
        QTRY_VERIFY2_WITH_TIMEOUT(rig.connection.isAssistActive(),
                                  qPrintable(rig.runner()->record().abortReason), kTimeoutMs);
        QTest::mouseClick(rig.button("trialPauseButton"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!rig.connection.isAssistActive(), kTimeoutMs);
        QTest::mouseClick(rig.button("trialPauseButton"), Qt::LeftButton);
        QTRY_VERIFY2_WITH_TIMEOUT(rig.connection.isAssistActive(),
                                  qPrintable(rig.runner()->record().abortReason), kTimeoutMs);

        QVERIFY(rig.runUntil([&] { return rig.phase() == TrialPhase::Finished; }, 40000));
        QVERIFY(!rig.connection.session()->status().recording);
        QTRY_VERIFY_WITH_TIMEOUT(!rig.connection.isAssistActive(), kTimeoutMs); // disarmed after the last run
        QTRY_VERIFY_WITH_TIMEOUT(arm->isEnabled(), kTimeoutMs);                 // by hand again
        QVERIFY(rig.capture(QStringLiteral("trials-finished")));

        // Every lift of an assisted scenario was lifted with the suit armed, every other without.
        QCOMPARE(int(liftAssist.size()), 8);
        for (const auto &[lift, active] : liftAssist)
            QVERIFY2(active == trial::isAssisted(lift.first),
                     qPrintable(
                         QStringLiteral("%1 lift %2").arg(trial::scenarioName(lift.first)).arg(lift.second)));

        const trial::TrialRecord &record = rig.runner()->record();
        QCOMPARE(int(record.runs.size()), 4);
        auto *runs = rig.window.findChild<QTableWidget *>(QStringLiteral("trialRuns"));
        QCOMPARE(runs->rowCount(), 5); // the baseline and four runs
        QVERIFY(annotations(QDir(out).filePath(QStringLiteral("T01-baseline.edf")))
                    .contains(QStringLiteral("baseline end")));
        for (std::size_t i = 0; i < record.runs.size(); ++i) {
            const trial::ScenarioRun &run = record.runs[i];
            QCOMPARE(run.outcome, trial::RunOutcome::Completed);
            QCOMPARE(run.validLifts(), 2);
            const QString name = QStringLiteral("T01-%1-1").arg(trial::scenarioName(run.scenario));
            QCOMPARE(run.recordingName, name);
            const QString path = QDir(out).filePath(name + QStringLiteral(".edf"));
            QVERIFY2(QFile::exists(path), qPrintable(path));
            const QStringList texts = annotations(path);
            for (const QString &want :
                 {QStringLiteral("start %1 run 1").arg(trial::scenarioName(run.scenario)),
                  QStringLiteral("lift 1"), QStringLiteral("lift 2"),
                  QStringLiteral("end %1 run 1").arg(trial::scenarioName(run.scenario))})
                QVERIFY2(texts.contains(want), qPrintable(name + QStringLiteral(": ") + texts.join('|')));
            // The runner's lift marks are instants at the counted lift's end, inside the recording;
            // the simulated suit's own "sim lift N" annotations (its ground truth) span the movement.
            const storage::Recording rec = storage::RecordingReader().read(path);
            for (const trial::CountedLift &lift : run.lifts) {
                const double endInFileS = lift.endS - run.recordingStartS;
                QVERIFY2(std::any_of(rec.events.begin(), rec.events.end(),
                                     [&](const storage::Event &e) {
                                         return e.text == QStringLiteral("lift %1").arg(lift.index) &&
                                                e.durationS == 0.0 && std::abs(e.timeS - endInFileS) < 0.5;
                                     }),
                         qPrintable(QStringLiteral("%1: no runner mark for lift %2 near %3 s")
                                        .arg(name)
                                        .arg(lift.index)
                                        .arg(endInFileS)));
            }
            QCOMPARE(runs->item(int(i) + 1, 2)->text(), QStringLiteral("completed"));
            QCOMPARE(runs->item(int(i) + 1, 4)->text(), name + QStringLiteral(".edf"));
            const storage::Recording r = storage::RecordingReader().read(path);
            const storage::Channel *strain = r.findChannel(QStringLiteral("Strain"));
            // Every second of the run is in the file (EDF+ keeps whole 1 s records).
            const double runS = run.recordingEndS - run.recordingStartS;
            QVERIFY2(
                strain && strain->durationS() > runS - 1.0,
                qPrintable(QStringLiteral("%1 s of %2 s").arg(strain ? strain->durationS() : -1).arg(runS)));
        }
        // The setup steps on to the next subject once the trial ends.
        QCOMPARE(rig.screen->setup().subject(), QStringLiteral("T02"));
        QCOMPARE(rig.screen->setup().subjectNumber(), 2);
        // A second trial of the same subject into the same directory would overwrite: refused.
        rig.screen->setup().setSubject(QStringLiteral("T01"), 1);
        QTest::mouseClick(rig.button("trialStartButton"), Qt::LeftButton);
        QCOMPARE(rig.phase(), TrialPhase::Finished);
        QVERIFY(rig.window.findChild<QLabel *>(QStringLiteral("trialMessage"))
                    ->text()
                    .contains(QStringLiteral("T01")));
    }

    void aLiftMarkedInvalidIsCuedAgainAndAbortKeepsTheRecordings()
    {
        QTemporaryDir dir;
        Rig rig;
        QVERIFY(rig.open());
        const QString out = dir.filePath(QStringLiteral("recordings"));
        rig.prepare(writeProtocol(dir, QStringLiteral("short.json"), {{QStringLiteral("baseline_s"), 0}}),
                    QStringLiteral("A01"), out);
        QTest::mouseClick(rig.button("trialStartButton"), Qt::LeftButton);
        QVERIFY(rig.runUntil(
            [&] { return rig.phase() == TrialPhase::Lifting && rig.runner()->validLifts() == 1; }, 20000));
        // I, with a reason: lift 1 stays in the record, excluded; one more lift is wanted.
        answerNextDialog([](QWidget *w) {
            auto *input = qobject_cast<QInputDialog *>(w);
            if (input) {
                input->setTextValue(QStringLiteral("knees bent"));
                input->accept();
            }
        });
        QTest::keyClick(&rig.window, Qt::Key_I);
        QTRY_VERIFY_WITH_TIMEOUT(!rig.runner()->record().runs.back().lifts[0].valid, kTimeoutMs);
        QCOMPARE(rig.runner()->record().runs.back().lifts[0].invalidReason, QStringLiteral("knees bent"));
        QCOMPARE(rig.runner()->validLifts(), 0);
        QVERIFY(rig.runUntil([&] { return rig.runner()->validLifts() == 1; }, 10000));
        QCOMPARE(rig.phase(), TrialPhase::Lifting);

        // Repeat, with a reason: the run is kept as repeated and a second run of the scenario follows.
        answerNextDialog([](QWidget *w) {
            if (auto *input = qobject_cast<QInputDialog *>(w)) {
                input->setTextValue(QStringLiteral("subject coughed"));
                input->accept();
            }
        });
        QTest::mouseClick(rig.button("trialRepeatButton"), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(rig.phase(), TrialPhase::Instructions, kTimeoutMs);
        QCOMPARE(rig.runner()->record().runs.back().outcome, trial::RunOutcome::Repeated);
        QVERIFY(!rig.connection.session()->status().recording);
        QVERIFY(rig.runUntil([&] { return rig.phase() == TrialPhase::Lifting; }, 5000));
        QCOMPARE(rig.runner()->record().runs.back().attempt, 2);

        // Abort asks first: Cancel changes nothing, Abort stops and keeps the files.
        answerNextDialog([](QWidget *w) {
            if (auto *box = qobject_cast<QMessageBox *>(w))
                box->button(QMessageBox::Cancel)->click();
        });
        QTest::mouseClick(rig.button("trialAbortButton"), Qt::LeftButton);
        QCOMPARE(rig.phase(), TrialPhase::Lifting);
        answerNextDialog([](QWidget *w) {
            if (auto *box = qobject_cast<QMessageBox *>(w))
                box->button(QMessageBox::Abort)->click();
        });
        QTest::mouseClick(rig.button("trialAbortButton"), Qt::LeftButton);
        QCOMPARE(rig.phase(), TrialPhase::Aborted);
        QVERIFY(!rig.connection.session()->status().recording);
        QVERIFY(!rig.connection.isAssistActive());
        QVERIFY(!rig.button("trialAbortButton")->isEnabled());
        QVERIFY(rig.capture(QStringLiteral("trials-aborted")));
        QVERIFY(!QFile::exists(QDir(out).filePath(QStringLiteral("A01-baseline.edf")))); // none wanted
        const QStringList first =
            annotations(QDir(out).filePath(QStringLiteral("A01-unloaded-unassisted-1.edf")));
        QVERIFY2(first.contains(QStringLiteral("lift 1 invalid: knees bent")), qPrintable(first.join('|')));
        QVERIFY2(
            std::any_of(first.begin(), first.end(),
                        [](const QString &t) { return t.startsWith(QStringLiteral("repeated unloaded")); }),
            qPrintable(first.join('|')));
        const QStringList second =
            annotations(QDir(out).filePath(QStringLiteral("A01-unloaded-unassisted-2.edf")));
        QVERIFY2(std::any_of(second.begin(), second.end(),
                             [](const QString &t) {
                                 return t.startsWith(QStringLiteral("aborted unloaded-unassisted run 2"));
                             }),
                 qPrintable(second.join('|')));
        QCOMPARE(rig.runner()->record().runs.back().outcome, trial::RunOutcome::Aborted);
        auto *runs = rig.window.findChild<QTableWidget *>(QStringLiteral("trialRuns"));
        QCOMPARE(runs->rowCount(), 2);
        QCOMPARE(runs->item(0, 2)->text(), QStringLiteral("repeated"));
        QCOMPARE(runs->item(0, 2)->toolTip(), QStringLiteral("subject coughed"));
        QCOMPARE(runs->item(0, 3)->text(), QStringLiteral("1 + 1 invalid"));
        QCOMPARE(runs->item(1, 2)->text(), QStringLiteral("aborted"));
    }

    void aFaultMidScenarioStopsTheTrialSafely()
    {
        QTemporaryDir dir;
        Rig rig;
        QVERIFY(rig.open());
        const QString out = dir.filePath(QStringLiteral("recordings"));
        rig.prepare(
            writeProtocol(dir, QStringLiteral("assisted.json"),
                          {{QStringLiteral("scenarios"), QJsonArray{QStringLiteral("unloaded-assisted")}},
                           {QStringLiteral("baseline_s"), 0},
                           {QStringLiteral("lifts_per_scenario"), 5}}),
            QStringLiteral("F01"), out);
        QTest::mouseClick(rig.button("trialStartButton"), Qt::LeftButton);
        QVERIFY(rig.runUntil([&] { return rig.phase() == TrialPhase::Lifting; }, 10000));
        QTRY_VERIFY2_WITH_TIMEOUT(rig.connection.isAssistActive(),
                                  qPrintable(rig.runner()->record().abortReason), kTimeoutMs);
        // The emergency stop latches a fault (the safety strip's button, Esc).
        rig.connection.emergencyStop();
        QTRY_COMPARE_WITH_TIMEOUT(rig.phase(), TrialPhase::Aborted, kTimeoutMs);
        QVERIFY2(rig.runner()->record().abortReason.contains(QStringLiteral("e-stop")),
                 qPrintable(rig.runner()->record().abortReason));
        QVERIFY(!rig.connection.session()->status().recording);
        QVERIFY(!rig.connection.isAssistActive());
        QVERIFY(rig.window.findChild<QLabel *>(QStringLiteral("trialMessage"))
                    ->text()
                    .contains(QStringLiteral("stopped safely")));
        QVERIFY(rig.capture(QStringLiteral("trials-fault")));
        const QStringList texts =
            annotations(QDir(out).filePath(QStringLiteral("F01-unloaded-assisted-1.edf")));
        QVERIFY2(texts.contains(QStringLiteral("start unloaded-assisted run 1")),
                 qPrintable(texts.join('|')));
    }

    void aClosedSessionStopsTheTrialAndKeepsTheBaseline()
    {
        QTemporaryDir dir;
        Rig rig;
        QVERIFY(rig.open());
        const QString out = dir.filePath(QStringLiteral("recordings"));
        rig.prepare(writeProtocol(dir, QStringLiteral("short.json"), {}), QStringLiteral("C01"), out);
        QTest::mouseClick(rig.button("trialStartButton"), Qt::LeftButton);
        QTest::qWait(1200);
        QCOMPARE(rig.phase(), TrialPhase::Baseline);
        rig.connection.disconnectSuit();
        QCOMPARE(rig.phase(), TrialPhase::Aborted);
        QVERIFY(!rig.button("trialStartButton")->isEnabled()); // nothing to start on
        const storage::Recording r =
            storage::RecordingReader().read(QDir(out).filePath(QStringLiteral("C01-baseline.edf")));
        QVERIFY(r.findChannel(QStringLiteral("Strain")));
    }
};

QTEST_MAIN(TestTrialScreen)
#include "tst_trialscreen.moc"
