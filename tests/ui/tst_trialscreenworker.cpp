// One thread from worker to trial on the studio's own composition (docs/trials.md, "One thread"):
// the Trials screen offers the stored worker and their parameter sets (newest first), refuses to
// start while the controller holds other values, and "Load on Thresholds…" stages the set on
// the Thresholds screen; once it is applied (audited), the trial row names the worker, the set,
// the audit trail's head and the operator, and the setup steps on to the next subject.

#include "StoredWorkerFixture.h"
#include "TrialScreenRig.h"
#include "app/studio/StudioWorkstation.h"
#include "core/storage/TrialStore.h"
#include "ui/screens/ParameterEditor.h"
#include "ui/screens/ThresholdsScreen.h"
#include "ui/trial/TrialSubjectPicker.h"

#include <QComboBox>
#include <QLabel>
#include <QSettings>
#include <QStandardPaths>

using namespace sare;
using namespace sare::testing;

class TestTrialScreenWorker : public QObject {
    Q_OBJECT
    QTemporaryDir m_settings;
    QTemporaryDir m_dir;

    static QString message(studio::StudioWorkstation &ws)
    {
        return ws.window().findChild<QLabel *>(QStringLiteral("trialMessage"))->text();
    }

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("SARE Studio Test"));
        QCoreApplication::setApplicationName(QStringLiteral("trialworker"));
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_settings.path());
    }

    void aWorkersTrialRunsOnlyWithTheirSetAppliedAndNamesIt()
    {
        QString error;
        auto db = storage::StudioDatabase::open(m_dir.filePath(QStringLiteral("worker.sqlite")), &error);
        QVERIFY2(db, qPrintable(error));
        const StoredWorker stored = storeFittedWorker(*db);
        studio::StudioWorkstation ws(db.get(), {QStringLiteral("tester"), control::ParameterRole::Clinician});
        ws.factory().setSimulatedLiftPeriodS(kLiftPeriodS);
        ws.window().resize(1280, 800);
        ws.window().show();
        ws.window().showScreen(ui::TrialScreen::screenId());
        QVERIFY(ws.connection().connectTo(QStringLiteral("sim")));
        QTRY_VERIFY_WITH_TIMEOUT(ws.connection().session()->status().statistics.online(devices::NodeId::Sks),
                                 kTimeoutMs);

        ui::TrialScreen &screen = *ws.trialScreen();
        ui::TrialSetupPanel &setup = screen.setup();
        setup.setProtocolFile(writeProtocol(m_dir, QStringLiteral("short.json"), {}));
        setup.setOutputDir(m_dir.filePath(QStringLiteral("trial")));
        setup.setSubject(QStringLiteral("S01"), 1);
        auto *workers = ws.window().findChild<QComboBox *>(QStringLiteral("trialWorkerCombo"));
        auto *sets = ws.window().findChild<QComboBox *>(QStringLiteral("trialParameterSetCombo"));
        QCOMPARE(workers->count(), 2); // anonymous and W-7
        QVERIFY2(
            workers->itemText(1).startsWith(QStringLiteral("W-7 · 1.78 m · 75.0 kg · fitted 2026-12-15")),
            qPrintable(workers->itemText(1)));
        workers->setCurrentIndex(1);
        QCOMPARE(setup.subject(), QStringLiteral("W-7")); // the worker's code names the recordings
        QCOMPARE(setup.subjectPicker().parameterSetId(), std::optional<qint64>(stored.newerSet));
        QVERIFY(sets->itemText(0).startsWith(QStringLiteral("fitted"))); // newest first
        QVERIFY(sets->itemText(1).startsWith(QStringLiteral("first try")));

        // The controller holds the defaults: refused, with what differs and the way to fix it.
        QTest::mouseClick(ws.window().findChild<QPushButton *>(QStringLiteral("trialStartButton")),
                          Qt::LeftButton);
        QVERIFY(!screen.driver().runner());
        QVERIFY2(message(ws).contains(QStringLiteral("does not hold parameter set %1").arg(stored.newerSet)),
                 qPrintable(message(ws)));
        auto *mismatch = ws.window().findChild<QLabel *>(QStringLiteral("trialSetMismatch"));
        QVERIFY(mismatch->isVisible());
        QVERIFY2(mismatch->text().contains(QStringLiteral("3 values differ")), qPrintable(mismatch->text()));
        QVERIFY(mismatch->text().contains(QStringLiteral("follow_gain_mm_per_pct")));
        storage::TrialStore store(*db);
        QVERIFY(store.trials(std::nullopt).isEmpty());
        QVERIFY(
            ui::captureWidgetToPng(&ws.window(), QCoreApplication::applicationDirPath() +
                                                     QStringLiteral("/screenshots/trials-set-refused.png"))
                .isEmpty());

        auto *load = ws.window().findChild<QPushButton *>(QStringLiteral("trialLoadSetButton"));
        QVERIFY(load->isVisible());
        QTest::mouseClick(load, Qt::LeftButton);
        QCOMPARE(ws.window().currentScreenId(), QStringLiteral("thresholds"));
        ui::ThresholdsScreen &thresholds = *ws.thresholdsScreen();
        QCOMPARE(thresholds.editor().changes().diff().size(), kFittedValues.size());
        QVERIFY2(thresholds.apply(&error), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(!thresholds.isWaitingForController(), kTimeoutMs);
        QCOMPARE(db->auditTrail().size(), kFittedValues.size());

        ws.window().showScreen(ui::TrialScreen::screenId());
        QCOMPARE(setup.subjectPicker().parameterSetId(), std::optional<qint64>(stored.newerSet));
        QTest::mouseClick(ws.window().findChild<QPushButton *>(QStringLiteral("trialStartButton")),
                          Qt::LeftButton);
        QVERIFY2(screen.driver().runner() && screen.driver().isRunning(), qPrintable(message(ws)));
        QVERIFY(!mismatch->isVisible());
        const QList<storage::StoredTrial> trials = store.trials(std::nullopt);
        QCOMPARE(trials.size(), 1);
        QCOMPARE(trials[0].subject, QStringLiteral("W-7"));
        QCOMPARE(trials[0].workerId, std::optional<qint64>(stored.workerId));
        QCOMPARE(trials[0].parameterSetId, std::optional<qint64>(stored.newerSet));
        QCOMPARE(trials[0].auditSeq, std::optional<qint64>(db->auditTrail().last().seq));
        QCOMPARE(trials[0].operatorName, QStringLiteral("tester"));

        QVERIFY(screen.driver().abort(QStringLiteral("test over"), &error));
        QTRY_COMPARE_WITH_TIMEOUT(setup.subjectNumber(), 2, kTimeoutMs); // the next subject
        QCOMPARE(setup.subject(), QStringLiteral("W-7"));                // a worker's code is not stepped on

        // An anonymous subject still runs, with nothing of a worker stored.
        workers->setCurrentIndex(0);
        setup.setSubject(QStringLiteral("S07"), 3);
        setup.setOutputDir(m_dir.filePath(QStringLiteral("anonymous")));
        QTest::mouseClick(ws.window().findChild<QPushButton *>(QStringLiteral("trialStartButton")),
                          Qt::LeftButton);
        QVERIFY2(screen.driver().isRunning(), qPrintable(message(ws)));
        const storage::StoredTrial anonymous = store.trials(std::nullopt).last();
        QCOMPARE(anonymous.subject, QStringLiteral("S07"));
        QVERIFY(!anonymous.workerId && !anonymous.parameterSetId);
        QVERIFY(screen.driver().abort(QStringLiteral("test over"), &error));
        QTRY_COMPARE_WITH_TIMEOUT(setup.subject(), QStringLiteral("S08"), kTimeoutMs);
        QCOMPARE(setup.subjectNumber(), 4);
        ws.connection().disconnectSuit();
    }
};

QTEST_MAIN(TestTrialScreenWorker)
#include "tst_trialscreenworker.moc"
