// The operator's day as one workflow (issue 18, docs/trials.md "The operator's day"), on the
// whole workstation over a studio database file and a simulated suit in lockstep: connect, fit a
// new worker to the end, apply the suggested thresholds and keep them as the worker's parameter
// set, run the four-scenario trial with that set, mark a lift invalid while the trial runs on,
// try to quit mid-trial, and read the report. Each new state is captured at 1024×640 and
// 1600×1000 (the build tree's screenshots/operator-day-*.png).

#include "OperatorDayRig.h"
#include "TrialScreenRig.h"
#include "core/fitting/FittingProcedure.h"
#include "core/storage/TrialStore.h"
#include "ui/screens/FittingScreen.h"
#include "ui/screens/ParameterEditor.h"
#include "ui/screens/ReportsScreen.h"
#include "ui/screens/ThresholdsScreen.h"
#include "ui/trial/TrialSubjectPicker.h"

#include <QAction>
#include <QComboBox>
#include <QInputDialog>
#include <QMessageBox>
#include <QProcess>
#include <QSignalSpy>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QTableWidget>

using namespace sare;
using namespace sare::testing;
using fitting::FittingStep;

namespace {
bool shoot(StudioTestRig &rig, const QString &name)
{
    bool ok = true;
    for (const QSize size : {QSize(1024, 640), QSize(1600, 1000)}) {
        rig.window.resize(size);
        QCoreApplication::processEvents();
        ok = ok && rig.window.size() == size &&
             ui::captureWidgetToPng(
                 &rig.window,
                 screenshotPath(
                     QStringLiteral("operator-day-%1-%2x%3").arg(name).arg(size.width()).arg(size.height())))
                 .isEmpty();
    }
    return ok;
}
} // namespace

class TestOperatorDay : public QObject {
    Q_OBJECT
    QTemporaryDir m_settings;
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase()
    {
        usePrivateSettings(m_settings);
        if (qEnvironmentVariableIsSet("SARE_KEEP_TEST_DIR"))
            m_dir.setAutoRemove(false);
        qInfo("files in %s", qPrintable(m_dir.path()));
    }

    void theWholeDayOnTheSimulatedSuit()
    {
        OperatorDayRig day;
        const control::Actor anna{QStringLiteral("anna"), control::ParameterRole::Clinician};
        QVERIFY(day.open(m_dir.filePath(QStringLiteral("studio.sqlite")), anna));
        StudioTestRig &rig = *day.studio;
        rig.window.resize(1600, 1000);
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        QVERIFY(day.connect());
        day.advance(1.0);
        QVERIFY(rig.workstation.history().latestTimeS() > 1.0); // the sensor's samples arrive

        // Fitting: a new worker, donned, still for the baseline, three stoops, the cubic.
        rig.window.showScreen(ui::FittingScreen::screenId());
        ui::FittingScreen *fittingScreen = rig.workstation.fittingScreen();
        day.find<QLineEdit>("fittingWorkerCode")->setText(QStringLiteral("W-017"));
        day.find<QDoubleSpinBox>("fittingWorkerHeight")->setValue(1.78);
        day.find<QDoubleSpinBox>("fittingWorkerMass")->setValue(81.0);
        QVERIFY(day.click("fittingAddWorker"));
        for (int i = 0;; ++i) {
            auto *box = day.find<QCheckBox>(qPrintable(QStringLiteral("fittingCheck%1").arg(i)));
            if (!box)
                break;
            box->setChecked(true);
        }
        QVERIFY(day.click("fittingDonned"));
        day.advance(5.0); // a lift under way when told to stand ends first, as the operator sees
        QVERIFY(day.click("fittingCaptureBaseline"));
        const auto procedure = [&] { return fittingScreen->procedure(); };
        QVERIFY2(day.advanceUntil(
                     [&] {
                         return procedure()->step() != FittingStep::Baseline ||
                                !procedure()->capturingBaseline();
                     },
                     15.0),
                 qPrintable(fittingScreen->refusalText()));
        QVERIFY2(procedure()->step() == FittingStep::Flexion, qPrintable(fittingScreen->refusalText()));
        QVERIFY(procedure()->baseline()->sdKpa < 1.5);
        QVERIFY(day.click("fittingStartFlexion"));
        QVERIFY(day.advanceUntil([&] { return !procedure()->capturingFlexion(); }, 60.0));
        QVERIFY2(procedure()->step() == FittingStep::Review, qPrintable(fittingScreen->refusalText()));
        QCOMPARE(procedure()->stoops()->deepStoops(), 3);
        const double rSquared = procedure()->calibration().rSquared();
        QVERIFY2(rSquared >= 0.98, qPrintable(QString::number(rSquared)));
        QVERIFY(shoot(rig, QStringLiteral("fitting-review")));
        day.find<QLineEdit>("fittingOperator")->setText(anna.name);
        QVERIFY(day.click("fittingSave"));
        QCOMPARE(procedure()->step(), FittingStep::Saved);
        qInfo("fitted W-017 at %.1f s of suit time: R² %.4f", day.simulatedS, rSquared);
        // The fitting went into the database with the worker's parameter set.
        storage::StudioDatabase &db = *day.database;
        const qint64 workerId = procedure()->worker().id;
        const QList<storage::ParameterSetRecord> sets = db.parameterSets(workerId);
        QCOMPARE(sets.size(), 1);
        const qint64 setId = sets.first().id;
        QVERIFY2(
            day.find<QLabel>("fittingStatus")->text().contains(QStringLiteral("parameter set %1").arg(setId)),
            qPrintable(day.find<QLabel>("fittingStatus")->text()));
        QVERIFY(shoot(rig, QStringLiteral("fitting-saved")));

        // Trials: the fitted worker and their set are offered; the controller does not hold the
        // set yet, so the start is refused and Load on Thresholds stages it for review.
        rig.window.showScreen(ui::TrialScreen::screenId());
        ui::TrialScreen &trials = *rig.workstation.trialScreen();
        ui::TrialSetupPanel &setup = trials.setup();
        // Four lifts per scenario at the worker's pace, the paper's order and rests shortened.
        setup.setProtocolFile(writeProtocol(m_dir, QStringLiteral("day.json"),
                                            {{QStringLiteral("lifts_per_scenario"), 4},
                                             {QStringLiteral("cadence_s"), 5.0},
                                             {QStringLiteral("rest_s"), 3}}));
        setup.setOutputDir(m_dir.filePath(QStringLiteral("trial")));
        auto *workers = day.find<QComboBox>("trialWorkerCombo");
        const int w017 = workers->findText(QStringLiteral("W-017"), Qt::MatchStartsWith);
        QVERIFY(w017 > 0);
        workers->setCurrentIndex(w017);
        QCOMPARE(setup.subject(), QStringLiteral("W-017"));
        QCOMPARE(setup.subjectPicker().parameterSetId(), std::optional<qint64>(setId));
        QVERIFY(day.click("trialStartButton"));
        QVERIFY(!trials.driver().runner());
        QVERIFY(day.find<QLabel>("trialSetMismatch")->isVisible());
        QVERIFY(shoot(rig, QStringLiteral("trials-set-refused")));
        QVERIFY(day.click("trialLoadSetButton"));
        QCOMPARE(rig.window.currentScreenId(), QStringLiteral("thresholds"));
        ui::ThresholdsScreen &thresholds = *rig.workstation.thresholdsScreen();
        QVERIFY(!thresholds.editor().changes().diff().isEmpty());
        // The set's other values are what the controller holds: none of them is refused for the
        // clinician's role (the engineer's values come along unchanged).
        for (const QLabel *label : thresholds.findChildren<QLabel *>())
            QVERIFY2(!label->text().contains(QStringLiteral("but not these values")),
                     qPrintable(label->text()));
        QVERIFY(shoot(rig, QStringLiteral("thresholds-set-staged")));
        QString error;
        QVERIFY2(thresholds.apply(&error), qPrintable(error));
        QVERIFY(day.advanceUntil([&] { return !thresholds.isWaitingForController(); }, 2.0));
        const qint64 auditHead = db.auditTrail().isEmpty() ? 0 : db.auditTrail().last().seq;
        QVERIFY(auditHead > 0); // the applied values are in the audit trail

        // The trial with that set, lockstep: Begin lifting whenever the screen asks for it.
        rig.window.showScreen(ui::TrialScreen::screenId());
        ui::LiveTrialDriver &driver = trials.driver();
        driver.setPacedByCaller(true);
        day.trialDriver = &driver;
        QVERIFY(day.click("trialStartButton"));
        QVERIFY2(driver.isRunning(), qPrintable(day.find<QLabel>("trialMessage")->text()));
        auto *start = day.find<QPushButton>("trialStartButton");
        const auto operatorStep = [&] {
            if (driver.isRunning() && driver.runner()->phase() == TrialPhase::Instructions &&
                start->isEnabled() && !trials.openQuestion())
                start->click(); // Begin lifting
        };
        const auto runsLifts = [&](int run, int lifts) {
            const auto &runs = driver.runner()->record().runs;
            return int(runs.size()) > run && int(runs[std::size_t(run)].lifts.size()) >= lifts;
        };
        QVERIFY(day.advanceUntil(
            [&] {
                operatorStep();
                return runsLifts(1, 2) || !driver.isRunning();
            },
            300.0));
        QVERIFY(driver.isRunning());
        QVERIFY(shoot(rig, QStringLiteral("trial-running")));

        // Mark lift invalid: the dialog names lift 2 of run 2 and holds it while the trial goes on.
        QVERIFY(day.click("trialInvalidButton"));
        auto *dialog = qobject_cast<QInputDialog *>(trials.openQuestion());
        QVERIFY(dialog);
        QVERIFY2(dialog->labelText().contains(QStringLiteral("lift 2 (")), qPrintable(dialog->labelText()));
        QVERIFY(shoot(rig, QStringLiteral("trial-invalid-dialog")));
        QVERIFY(ui::captureWidgetToPng(dialog, screenshotPath(QStringLiteral("operator-day-invalid-dialog")))
                    .isEmpty());
        QVERIFY(day.advanceUntil([&] { return runsLifts(1, 4) || !driver.isRunning(); }, 60.0));
        dialog->setTextValue(QStringLiteral("worker twisted"));
        dialog->accept();
        QCoreApplication::processEvents();
        {
            const trial::ScenarioRun &run = driver.runner()->record().runs[1];
            QVERIFY2(!run.lifts[1].valid, "the lift the dialog named");
            QCOMPARE(run.lifts[1].invalidReason, QStringLiteral("worker twisted"));
            QVERIFY2(run.lifts[3].valid, "the last lift, counted while the dialog was open");
        }

        // Quitting mid-trial asks, unarmed or not; Cancel keeps the trial running.
        QVERIFY(day.advanceUntil(
            [&] {
                operatorStep();
                return runsLifts(2, 1) || !driver.isRunning();
            },
            120.0));
        // File ▸ Quit (Ctrl+Q, its key, is pressed in tst_mainwindowbusyquestion).
        rig.window.findChild<QAction *>(QStringLiteral("actionQuit"))->trigger();
        QCoreApplication::processEvents();
        auto *question = day.find<QMessageBox>("busyQuestion");
        QVERIFY(question && question->isVisible());
        QVERIFY2(question->text().startsWith(QStringLiteral("A trial is running (scenario 3 of 4, lift ")),
                 qPrintable(question->text()));
        QVERIFY(rig.window.isVisible());
        QVERIFY(shoot(rig, QStringLiteral("trial-quit-question")));
        QVERIFY(ui::captureWidgetToPng(question, screenshotPath(QStringLiteral("operator-day-quit-question")))
                    .isEmpty());
        question->button(QMessageBox::Cancel)->click();
        QCoreApplication::processEvents();
        QVERIFY(driver.isRunning());
        QVERIFY(rig.window.isVisible());

        QVERIFY(day.advanceUntil(
            [&] {
                operatorStep();
                return !driver.isRunning();
            },
            400.0));
        QVERIFY(driver.runner()->record().finished);
        QVERIFY(!day.find<QPushButton>("trialInvalidButton")->isEnabled()); // read-only now
        QVERIFY(shoot(rig, QStringLiteral("trial-finished")));
        qInfo("trial finished at %.1f s of suit time", day.simulatedS);

        // The database holds what the operator meant: the worker, the set, the operator, the lift.
        const storage::TrialStore store(db);
        const QList<storage::StoredTrial> stored = store.trials(std::nullopt);
        QCOMPARE(stored.size(), 1);
        QCOMPARE(stored[0].workerId, std::optional<qint64>(workerId));
        QCOMPARE(stored[0].parameterSetId, std::optional<qint64>(setId));
        QCOMPARE(stored[0].auditSeq, std::optional<qint64>(auditHead));
        QCOMPARE(stored[0].operatorName, anna.name);
        const QList<storage::StoredScenarioRun> runs = store.scenarioRuns(stored[0].id);
        QVERIFY(runs.size() >= 4);
        QVERIFY(!runs[1].lifts[1].valid);
        QVERIFY(runs[1].lifts[3].valid);

        // The report: the stored session opened on Reports, its PDF naming worker, set, operator.
        rig.window.showScreen(ui::ReportsScreen::screenId());
        ui::ReportsScreen &reports = *rig.workstation.reportsScreen();
        QSignalSpy opened(&reports, &ui::ReportsScreen::storedSessionOpened);
        QVERIFY(day.advanceUntil([&] { return !store.results(stored[0].sessionId).isEmpty(); }, 5.0) ||
                QTest::qWaitFor([&] { return !store.results(stored[0].sessionId).isEmpty(); }, 20000));
        QVERIFY(reports.openStoredSession(stored[0].sessionId));
        QVERIFY(opened.wait(30000));
        QVERIFY2(opened.last().at(1).toBool(), qPrintable(reports.lastError()));
        QVERIFY(shoot(rig, QStringLiteral("reports")));
        const QString pdf = m_dir.filePath(QStringLiteral("day.pdf"));
        QCOMPARE(reports.exportPdf(pdf), QString());
        QProcess text;
        text.start(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")});
        if (!text.waitForFinished(20000) || text.exitCode() != 0)
            QSKIP("pdftotext (poppler-utils) is not installed: the PDF's title block is not read back");
        // The PDF's font sets "fi" as one ligature glyph, which pdftotext gives back as U+FB01.
        const QString page =
            QString::fromUtf8(text.readAllStandardOutput()).replace(QChar(0xFB01), QStringLiteral("fi"));
        for (const QString &needed : {QStringLiteral("W-017"), QStringLiteral("anna"), sets.first().name})
            QVERIFY2(page.contains(needed),
                     qPrintable(needed + QStringLiteral(" missing in:\n") + page.left(1500)));
        rig.connection.disconnectSuit();
    }
};

QTEST_MAIN(TestOperatorDay)
#include "tst_operatorday.moc"
