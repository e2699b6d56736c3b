// A Trials-screen trial on the simulated suit is registered in the studio
// database as `sare trial run --db` registers it (docs/trials.md): one
// session, the subject's trial, its four scenario runs with their lifts, every
// file with its size and SHA-256; an aborted trial is stored as aborted, a
// safe stop as interrupted with its reason, and a database that fails stops
// the trial safely with the reason in the window. The Reports screen lists
// the stored session and opens it.

#include "TrialScreenRig.h"
#include "core/storage/RecordingReader.h"
#include "core/storage/StudioDatabase.h"
#include "core/storage/TrialStore.h"
#include "core/trialdb/ExternalEmg.h"
#include "core/trialdb/TrialDatabaseLink.h"
#include "ui/plot/TimePlotStack.h"
#include "ui/report/StoredRunEmgPanel.h"
#include "ui/report/StoredSessionPicker.h"
#include "ui/screens/ReportsScreen.h"
#include "ui/trial/EmgAttachDialog.h"
#include "ui/trial/TrialLivePlot.h"

#include <QCryptographicHash>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QSettings>
#include <QSignalSpy>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>

using namespace sare;
using namespace sare::testing;
using storage::ScenarioRunState;
using storage::TrialState;

namespace {
QString sha256Of(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    QCryptographicHash hash(QCryptographicHash::Sha256);
    hash.addData(&f);
    return QString::fromLatin1(hash.result().toHex());
}

// Every file of the trial is complete: its size and hash are those of the file on disk.
bool filesMatchDisk(const storage::TrialStore &store, qint64 trialId, int expected)
{
    const QList<storage::StoredFile> files = store.files(trialId);
    if (files.size() != expected) {
        qWarning("%lld files, %d wanted", qlonglong(files.size()), expected);
        return false;
    }
    for (const storage::StoredFile &f : files) {
        if (!f.sizeBytes || *f.sizeBytes != QFileInfo(f.path).size() || *f.sizeBytes == 0 ||
            f.sha256 != sha256Of(f.path)) {
            qWarning("%s: stored %lld bytes %s", qPrintable(f.path), qlonglong(f.sizeBytes.value_or(-1)),
                     qPrintable(f.sha256));
            return false;
        }
    }
    return true;
}

QString screenshotPath(const QString &name)
{
    const QString dir = QCoreApplication::applicationDirPath() + QStringLiteral("/screenshots");
    QDir().mkpath(dir);
    return dir + QLatin1Char('/') + name + QStringLiteral(".png");
}

// The Reports screen builds a stored session's result off the GUI thread: waits for its answer.
bool openStored(ui::ReportsScreen &reports, qint64 sessionId)
{
    QSignalSpy opened(&reports, &ui::ReportsScreen::storedSessionOpened);
    if (!reports.openStoredSession(sessionId))
        return false;
    if (opened.isEmpty() && !opened.wait(20000))
        return false;
    return opened.last().at(1).toBool();
}

QString messageText(Rig &rig)
{
    return rig.window.findChild<QLabel *>(QStringLiteral("trialMessage"))->text();
}
} // namespace

class TestTrialScreenDb : public QObject {
    Q_OBJECT
    QTemporaryDir m_settings;
    QTemporaryDir m_dir;
    std::unique_ptr<storage::StudioDatabase> m_db;

    // A fresh database per test, declared before the rig so it outlives the screen.
    storage::StudioDatabase &freshDatabase(const QString &name)
    {
        QString error;
        m_db = storage::StudioDatabase::open(m_dir.filePath(name), &error);
        if (!m_db)
            qFatal("cannot open the test database: %s", qPrintable(error));
        return *m_db;
    }

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("SARE Studio Test"));
        QCoreApplication::setApplicationName(QStringLiteral("trialsdb"));
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_settings.path());
    }

    void aCompleteTrialIsRegisteredAsTheCommandLineRegistersIt()
    {
        storage::StudioDatabase &db = freshDatabase(QStringLiteral("complete.sqlite"));
        Rig rig(&db);
        rig.screen->setOperatorName(QStringLiteral("tester"));
        QVERIFY(rig.open());
        const QString out = m_dir.filePath(QStringLiteral("complete"));
        const QString protocol = writeProtocol(m_dir, QStringLiteral("short.json"), {});
        rig.prepare(protocol, QStringLiteral("D01"), out);
        QTest::mouseClick(rig.button("trialStartButton"), Qt::LeftButton);
        QVERIFY2(rig.runner(), qPrintable(messageText(rig)));
        QVERIFY(messageText(rig).contains(QStringLiteral("studio database")));
        // The live view beside the cues while the subject lifts with assistance.
        QVERIFY(rig.runUntil(
            [&] {
                return rig.phase() == TrialPhase::Lifting && rig.runner()->validLifts() == 1 &&
                       trial::isAssisted(*rig.runner()->currentScenario());
            },
            60000));
        QVERIFY(rig.screen->livePlot().plot().pointCount(rig.screen->livePlot().strainSeries()) > 0);
        QVERIFY(rig.capture(QStringLiteral("trials-db-lifting"), {QSize(1280, 800), QSize(1024, 700)}));
        QVERIFY(rig.runUntil([&] { return rig.phase() == TrialPhase::Finished; }, 60000));

        storage::TrialStore store(db);
        const QList<storage::TrialSessionRecord> sessions = store.sessions();
        QCOMPARE(sessions.size(), 1);
        const storage::TrialSessionRecord &session = sessions.front();
        QCOMPARE(session.kind, QStringLiteral("simulated"));
        QCOMPARE(session.operatorName, QStringLiteral("tester"));
        QCOMPARE(session.protocolName, QStringLiteral("short test protocol"));
        QFile protocolFile(protocol);
        QVERIFY(protocolFile.open(QIODevice::ReadOnly));
        QCOMPARE(session.protocolJson, protocolFile.readAll());
        QCOMPARE(session.outDir, QFileInfo(out).absoluteFilePath());

        const QList<storage::StoredTrial> trials = store.trials(session.id);
        QCOMPARE(trials.size(), 1);
        const storage::StoredTrial &trial = trials.front();
        QCOMPARE(trial.state, TrialState::Complete);
        QCOMPARE(trial.subject, QStringLiteral("D01"));
        QCOMPARE(trial.order.size(), 4);
        QVERIFY(trial.endedUtc.has_value());

        const QList<storage::StoredScenarioRun> runs = store.scenarioRuns(trial.id);
        QCOMPARE(runs.size(), 4);
        const trial::TrialRecord &record = rig.runner()->record();
        for (int i = 0; i < 4; ++i) {
            const storage::StoredScenarioRun &run = runs[i];
            QCOMPARE(run.state, ScenarioRunState::Done);
            QCOMPARE(run.position, i);
            QCOMPARE(run.scenario, trial.order[i]);
            QCOMPARE(run.recording, record.runs[std::size_t(i)].recordingName);
            QCOMPARE(run.validLifts, 2);
            QCOMPARE(run.lifts.size(), record.runs[std::size_t(i)].lifts.size());
            for (const storage::StoredLift &lift : run.lifts)
                QVERIFY2(lift.startS >= 0.0 && lift.endS > lift.startS,
                         qPrintable(QStringLiteral("%1 lift %2").arg(run.recording).arg(lift.index)));
        }
        QVERIFY(filesMatchDisk(store, trial.id, 5)); // the baseline and the four runs
        const QList<storage::StoredFile> files = store.files(trial.id);
        QCOMPARE(std::count_if(files.begin(), files.end(),
                               [](const storage::StoredFile &f) { return !f.scenarioRunId; }),
                 1); // the baseline belongs to no scenario run

        // The simulated suit records EMG: the screen stores the session's result, built off the GUI thread.
        QTRY_COMPARE_WITH_TIMEOUT(store.results(session.id).size(), 1, 20000);
        const QList<storage::StoredResult> results = store.results(session.id);
        QCOMPARE(results.size(), 1);
        QCOMPARE(results.front().subjects, 1);
        QVERIFY(results.front().peakLoaded && results.front().iemgUnloaded); // the simulated worker's EMG
        qInfo("GUI trial on the simulated suit, E %%: peak loaded %.1f, unloaded %.1f; iEMG loaded %.1f, "
              "unloaded %.1f",
              100 * *results.front().peakLoaded, 100 * *results.front().peakUnloaded,
              100 * *results.front().iemgLoaded, 100 * *results.front().iemgUnloaded);
        // The worker wears the MSAM for the assisted scenarios only, as `sare trial run` simulates
        // them: the iEMG drops when assisted (two lifts a scenario: a loose bound).
        QVERIFY(*results.front().iemgLoaded > 0.03 && *results.front().iemgUnloaded > 0.03);
        QVERIFY2(messageText(rig).contains(QStringLiteral("result")), qPrintable(messageText(rig)));

        // The Reports screen lists the session and builds its result from the recordings.
        ui::ReportsScreen reports;
        reports.setDatabase(&db);
        QCOMPARE(reports.sessionPicker()->sessionCount(), 1);
        QVERIFY2(openStored(reports, session.id), qPrintable(reports.lastError()));
        QCOMPARE(int(reports.result()->subjects.size()), 1);
        QCOMPARE(reports.result()->subjects.front().subject, QStringLiteral("D01"));
        reports.resize(1280, 800);
        reports.show();
        QTest::qWait(100);
        QVERIFY(
            ui::captureWidgetToPng(&reports, screenshotPath(QStringLiteral("reports-db-session-1280x800")))
                .isEmpty());

        // The opened session's runs, each with where its EMG comes from; Attach EMG… opens the dialog.
        ui::StoredRunEmgPanel *emg = reports.runEmgPanel();
        QCOMPARE(emg->runCount(), 4);
        auto *source = emg->findChild<QLabel *>(QStringLiteral("reportsRunEmgSource"));
        QCOMPARE(source->text(), QStringLiteral("EMG: the suit's EMG 1"));
        bool dialogSeen = false;
        QTimer::singleShot(0, &reports, [&] {
            if (auto *d = qobject_cast<ui::EmgAttachDialog *>(QApplication::activeModalWidget())) {
                dialogSeen = true;
                d->reject();
            }
        });
        QTest::mouseClick(emg->findChild<QPushButton *>(QStringLiteral("reportsAttachEmgButton")),
                          Qt::LeftButton);
        QVERIFY(dialogSeen);
        // A lab file attached to a run (here its own EMG 1 as a CSV): the reopened report measures it.
        const storage::StoredScenarioRun run = store.scenarioRuns(trial.id).front();
        const storage::Recording suit =
            storage::RecordingReader().read(trialdb::suitRecordingOf(store, run)->path);
        const storage::Channel &emg1 = *suit.findChannel(QStringLiteral("EMG 1"));
        const QString lab = m_dir.filePath(QStringLiteral("lab.csv"));
        {
            QFile f(lab);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("time_s,LES (mV)\n");
            for (std::size_t i = 0; i < emg1.samples.size(); ++i)
                f.write(QByteArray::number(double(i) / emg1.sampleRateHz, 'g', 12) + ',' +
                        QByteArray::number(emg1.samples[i], 'g', 17) + '\n');
        }
        QString why;
        QVERIFY2(trialdb::attachExternalEmg(
                     store, run, {lab, QStringLiteral("LES"), emg1.startOffsetS, QStringLiteral("offset")},
                     QStringLiteral("Operator A"), &why),
                 qPrintable(why));
        QVERIFY2(openStored(reports, session.id), qPrintable(reports.lastError()));
        emg->setCurrentRun(run.id);
        QVERIFY2(source->text().startsWith(QStringLiteral("EMG: lab.csv, channel LES")),
                 qPrintable(source->text()));
        const auto &scenarios = reports.result()->subjects.front().scenarios;
        QVERIFY(std::any_of(scenarios.begin(), scenarios.end(), [](const report::ScenarioResult &r) {
            return r.channel == QStringLiteral("LES (lab.csv)");
        }));
        // A recording gone from disk: the result stored at the trial's end is shown, and said so.
        QVERIFY(QFile::remove(store.files(trial.id).back().path));
        QVERIFY2(openStored(reports, session.id), qPrintable(reports.lastError()));
        QVERIFY(reports.findChild<QLabel *>(QStringLiteral("reportsSourceLabel"))
                    ->text()
                    .contains(QStringLiteral("as stored")));
    }

    void anAbortedTrialIsStoredAsAbortedAndTheNextSubjectJoinsItsSession()
    {
        storage::StudioDatabase &db = freshDatabase(QStringLiteral("aborted.sqlite"));
        Rig rig(&db);
        QVERIFY(rig.open());
        const QString protocol =
            writeProtocol(m_dir, QStringLiteral("nobaseline.json"), {{QStringLiteral("baseline_s"), 0}});
        const QString out = m_dir.filePath(QStringLiteral("aborted"));
        rig.prepare(protocol, QStringLiteral("D02"), out);
        QTest::mouseClick(rig.button("trialStartButton"), Qt::LeftButton);
        // A lift marked invalid in the rest, after its run's file closed, is stored again.
        QVERIFY(rig.runUntil([&] { return rig.phase() == TrialPhase::Rest; }, 20000));
        answerNextDialog([](QWidget *w) {
            if (auto *input = qobject_cast<QInputDialog *>(w)) {
                input->setTextValue(QStringLiteral("knees bent"));
                input->accept();
            }
        });
        QTest::keyClick(&rig.window, Qt::Key_I);
        QTRY_VERIFY_WITH_TIMEOUT(!rig.runner()->record().runs.front().lifts.back().valid, kTimeoutMs);
        QVERIFY(rig.runUntil(
            [&] { return rig.phase() == TrialPhase::Lifting && rig.runner()->validLifts() == 1; }, 20000));
        answerNextDialog([](QWidget *w) {
            if (auto *box = qobject_cast<QMessageBox *>(w))
                box->button(QMessageBox::Abort)->click();
        });
        QTest::mouseClick(rig.button("trialAbortButton"), Qt::LeftButton);
        QCOMPARE(rig.phase(), TrialPhase::Aborted);

        const storage::TrialStore store(db);
        QList<storage::StoredTrial> trials = store.trials(std::nullopt);
        QCOMPARE(trials.size(), 1);
        QCOMPARE(trials.front().state, TrialState::Aborted);
        QCOMPARE(trials.front().note, QStringLiteral("aborted by the operator"));
        const QList<storage::StoredScenarioRun> runs = store.scenarioRuns(trials.front().id);
        QCOMPARE(runs.size(), 2);
        QCOMPARE(runs[0].state, ScenarioRunState::Done);
        QCOMPARE(runs[0].validLifts, 1);
        QVERIFY(!runs[0].lifts.back().valid);
        QCOMPARE(runs[0].lifts.back().invalidReason, QStringLiteral("knees bent"));
        QCOMPARE(runs[1].state, ScenarioRunState::Interrupted);
        QCOMPARE(runs[1].validLifts, 1);
        QVERIFY(filesMatchDisk(store, trials.front().id, 2));

        // The next subject of the sitting (same protocol, directory and suit) joins the session.
        rig.prepare(protocol, QStringLiteral("D05"), out);
        QTest::mouseClick(rig.button("trialStartButton"), Qt::LeftButton);
        QVERIFY2(rig.phase() != TrialPhase::Aborted &&
                     rig.runner()->record().subject == QStringLiteral("D05"),
                 qPrintable(messageText(rig)));
        rig.connection.disconnectSuit();
        QCOMPARE(store.sessions().size(), 1);
        trials = store.trials(std::nullopt);
        QCOMPARE(trials.size(), 2);
        QCOMPARE(trials.back().subject, QStringLiteral("D05"));
        QCOMPARE(trials.back().sessionId, trials.front().sessionId);
        QCOMPARE(trials.back().state, TrialState::Interrupted);
    }

    void aSafeStopMarksTheTrialInterruptedWithTheReason()
    {
        storage::StudioDatabase &db = freshDatabase(QStringLiteral("interrupted.sqlite"));
        Rig rig(&db);
        QVERIFY(rig.open());
        rig.prepare(writeProtocol(m_dir, QStringLiteral("short.json"), {}), QStringLiteral("D03"),
                    m_dir.filePath(QStringLiteral("interrupted")));
        QTest::mouseClick(rig.button("trialStartButton"), Qt::LeftButton);
        QTest::qWait(1200);
        QCOMPARE(rig.phase(), TrialPhase::Baseline);
        rig.connection.disconnectSuit();
        QCOMPARE(rig.phase(), TrialPhase::Aborted);

        const storage::TrialStore store(db);
        const QList<storage::StoredTrial> trials = store.trials(std::nullopt);
        QCOMPARE(trials.size(), 1);
        QCOMPARE(trials.front().state, TrialState::Interrupted);
        QVERIFY2(trials.front().note.contains(QStringLiteral("session closed")),
                 qPrintable(trials.front().note));
        QVERIFY(store.scenarioRuns(trials.front().id).isEmpty());
        QVERIFY(filesMatchDisk(store, trials.front().id, 1)); // the baseline, as far as it went
    }

    void aDatabaseThatFailsStopsTheTrialSafely()
    {
        storage::StudioDatabase &db = freshDatabase(QStringLiteral("failing.sqlite"));
        // The database refuses the first scenario run, as a full disk or a broken file would.
        QSqlQuery refuse(db.connection());
        QVERIFY2(refuse.exec(QStringLiteral("CREATE TEMP TRIGGER refuse_runs BEFORE INSERT ON scenario_runs "
                                            "BEGIN SELECT RAISE(ABORT, 'disk I/O error (test)'); END")),
                 qPrintable(refuse.lastError().text()));
        Rig rig(&db);
        QVERIFY(rig.open());
        const QString out = m_dir.filePath(QStringLiteral("failing"));
        rig.prepare(writeProtocol(m_dir, QStringLiteral("short.json"), {}), QStringLiteral("D04"), out);
        QTest::mouseClick(rig.button("trialStartButton"), Qt::LeftButton);
        QVERIFY(rig.runUntil([&] { return rig.phase() == TrialPhase::Aborted; }, 20000));
        QVERIFY2(rig.runner()->record().abortReason.contains(QStringLiteral("disk I/O error (test)")),
                 qPrintable(rig.runner()->record().abortReason));
        QVERIFY2(messageText(rig).contains(QStringLiteral("stopped safely")) &&
                     messageText(rig).contains(QStringLiteral("studio database")),
                 qPrintable(messageText(rig)));
        QVERIFY(!rig.connection.session()->status().recording);
        QVERIFY(!rig.connection.isAssistActive());
        // The run the database could not take was never recorded; the baseline before it is kept.
        QVERIFY(!QFile::exists(QDir(out).filePath(QStringLiteral("D04-unloaded-unassisted-1.edf"))));
        QVERIFY(QFile::exists(QDir(out).filePath(QStringLiteral("D04-baseline.edf"))));

        const storage::TrialStore store(db);
        const QList<storage::StoredTrial> trials = store.trials(std::nullopt);
        QCOMPARE(trials.size(), 1);
        QCOMPARE(trials.front().state, TrialState::Interrupted);
        QVERIFY2(trials.front().note.contains(QStringLiteral("disk I/O error (test)")),
                 qPrintable(trials.front().note));
        QVERIFY(filesMatchDisk(store, trials.front().id, 1));
    }

    void aDatabaseThatRefusesTheFirstFileRecordsNothing()
    {
        storage::StudioDatabase &db = freshDatabase(QStringLiteral("nofiles.sqlite"));
        QSqlQuery refuse(db.connection());
        QVERIFY2(refuse.exec(QStringLiteral("CREATE TEMP TRIGGER refuse_files BEFORE INSERT ON files "
                                            "BEGIN SELECT RAISE(ABORT, 'read-only (test)'); END")),
                 qPrintable(refuse.lastError().text()));
        Rig rig(&db);
        QVERIFY(rig.open());
        const QString out = m_dir.filePath(QStringLiteral("nofiles"));
        rig.prepare(writeProtocol(m_dir, QStringLiteral("short.json"), {}), QStringLiteral("D06"), out);
        QTest::mouseClick(rig.button("trialStartButton"), Qt::LeftButton);
        QCOMPARE(rig.phase(), TrialPhase::Aborted);
        QVERIFY2(messageText(rig).contains(QStringLiteral("read-only (test)")), qPrintable(messageText(rig)));
        QVERIFY(!rig.connection.session()->status().recording);
        QVERIFY(!QFile::exists(QDir(out).filePath(QStringLiteral("D06-baseline.edf"))));
        const QList<storage::StoredTrial> trials = storage::TrialStore(db).trials(std::nullopt);
        QCOMPARE(trials.size(), 1);
        QCOMPARE(trials.front().state, TrialState::Interrupted);
    }
};

QTEST_MAIN(TestTrialScreenDb)
#include "tst_trialscreendb.moc"
