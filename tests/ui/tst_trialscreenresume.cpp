// A trial interrupted on the Trials screen (here: the suit's session closed in
// the middle of its second scenario) is listed as interrupted the next time the
// screen is shown, and Resume continues it at that scenario with its stored
// protocol and subject, into a folder of its own: the database then holds one
// complete trial whose four scenarios each have a run that counts, and a result.
#include "TrialScreenRig.h"
#include "core/storage/StudioDatabase.h"
#include "core/storage/TrialStore.h"
#include "core/trialdb/TrialRegistration.h"
#include "ui/trial/InterruptedTrialsPanel.h"

#include <QComboBox>
#include <QLabel>
#include <QSettings>
#include <QStandardPaths>

using namespace sare;
using namespace sare::testing;
using storage::TrialState;

class TestTrialScreenResume : public QObject {
    Q_OBJECT
    QTemporaryDir m_settings;
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("SARE Studio Test"));
        QCoreApplication::setApplicationName(QStringLiteral("trialresume"));
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_settings.path());
    }

    void anInterruptedTrialIsResumedAtItsNextScenario()
    {
        QString error;
        auto db = storage::StudioDatabase::open(m_dir.filePath(QStringLiteral("resume.sqlite")), &error);
        QVERIFY2(db, qPrintable(error));
        Rig rig(db.get());
        QVERIFY(rig.open());
        const QString out = m_dir.filePath(QStringLiteral("trial"));
        rig.prepare(writeProtocol(m_dir, QStringLiteral("one-lift.json"), {{"lifts_per_scenario", 1}}),
                    QStringLiteral("R01"), out);
        ui::InterruptedTrialsPanel *panel = rig.screen->interruptedTrials();
        QVERIFY(panel && !panel->isVisible()); // nothing to resume yet
        QTest::mouseClick(rig.button("trialStartButton"), Qt::LeftButton);
        QVERIFY(rig.runUntil(
            [&] { return rig.phase() == TrialPhase::Lifting && rig.runner()->record().runs.size() == 2; },
            60000));
        rig.connection.disconnectSuit(); // safe stop in the second scenario
        QCOMPARE(rig.phase(), TrialPhase::Aborted);
        // The setup steps on to the next subject once a trial ends.
        QCOMPARE(rig.screen->setup().subject(), QStringLiteral("R02"));
        QCOMPARE(rig.screen->setup().subjectNumber(), 2);

        storage::TrialStore store(*db);
        QCOMPARE(store.trials(std::nullopt).front().state, TrialState::Interrupted);
        QTRY_VERIFY_WITH_TIMEOUT(panel->isVisible() && panel->trialCount() == 1, kTimeoutMs);
        auto *combo = panel->findChild<QComboBox *>(QStringLiteral("trialInterruptedCombo"));
        QVERIFY2(combo->currentText() == QStringLiteral("R01 no. 1 · 1/4 done · next loaded-unassisted"),
                 qPrintable(combo->currentText()));
        QVERIFY(rig.capture(QStringLiteral("trials-interrupted")));
        auto *resume = rig.button("trialResumeButton");
        QVERIFY(!resume->isEnabled()); // not connected

        QVERIFY(rig.open());
        QTRY_VERIFY_WITH_TIMEOUT(resume->isEnabled(), kTimeoutMs);
        QTest::mouseClick(resume, Qt::LeftButton);
        const QString message = rig.window.findChild<QLabel *>(QStringLiteral("trialMessage"))->text();
        QVERIFY2(rig.runner() && rig.runner()->scenarioPosition() == 1, qPrintable(message));
        QVERIFY2(message.contains(QStringLiteral("Resumed trial")), qPrintable(message));
        QVERIFY(!panel->isVisible()); // the trial goes on: nothing else to resume
        QCOMPARE(rig.runner()->record().subject, QStringLiteral("R01"));
        // The setup shows the subject that runs, not the next one it had stepped on to.
        QCOMPARE(rig.screen->setup().subject(), QStringLiteral("R01"));
        QCOMPARE(rig.screen->setup().subjectNumber(), 1);
        QVERIFY(rig.screen->driver().outputDir().startsWith(out + QStringLiteral("/resume-trial-")));
        QVERIFY(rig.runUntil([&] { return rig.phase() == TrialPhase::Finished; }, 90000));

        const QList<storage::StoredTrial> trials = store.trials(std::nullopt);
        QCOMPARE(trials.size(), 1); // the same trial, continued
        QCOMPARE(trials.front().state, TrialState::Complete);
        QCOMPARE(store.sessions().size(), 1);
        const std::vector<storage::StoredScenarioRun> counting = trialdb::countingRuns(store, trials.front());
        QCOMPARE(int(counting.size()), 4);
        QStringList scenarios;
        for (const storage::StoredScenarioRun &r : counting)
            scenarios << r.scenario;
        scenarios.sort();
        QCOMPARE(scenarios, (QStringList{"loaded-assisted", "loaded-unassisted", "unloaded-assisted",
                                         "unloaded-unassisted"}));
        // Built off the GUI thread, stored when it is ready.
        QTRY_COMPARE_WITH_TIMEOUT(store.results(trials.front().sessionId).size(), 1, 20000);
        QVERIFY(!panel->isVisible());
    }
};

QTEST_MAIN(TestTrialScreenResume)
#include "tst_trialscreenresume.moc"
