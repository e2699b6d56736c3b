// The Reports screen's What-if tab (issue 21; docs/reports.md "What-if preview") over recordings the
// real `sare` wrote: a `sare simulate` recording stored as a session's run is replayed with the
// trial's parameter set from the database, its lifts shown as the replay engine cuts them, and an
// activation pressure typed lower activates later in every lift, where the engine puts it; a value
// that is not a number, out of range or failing a cross-check is refused in words naming the field
// and not previewed. A trial `sare trial run --simulate --db` stored lists its runs with their
// lifts, replayed as recorded and with an edit, and a run whose recording is gone says so, naming
// the file. Screenshots at 1024x640 and
// 1600x1000 in the build tree's screenshots/.

#include "core/control/ParameterSetJson.h"
#include "core/storage/StudioDatabase.h"
#include "core/storage/TrialStore.h"
#include "devices/replay/RecordedSessionFile.h"
#include "devices/replay/SessionReplay.h"
#include "tests/app/SareCli.h"
#include "ui/WindowCapture.h"
#include "ui/preview/WhatIfLiftTable.h"
#include "ui/preview/WhatIfPreview.h"
#include "ui/report/StoredRecordingPreview.h"
#include "ui/report/WhatIfParameterFields.h"
#include "ui/screens/ReportsScreen.h"

#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

using namespace sare;

namespace {

const QString kActivation = QStringLiteral("activation_pressure_kpa");
const QString kHysteresis = QStringLiteral("activation_hysteresis_kpa");

const QByteArray kShortProtocol =
    R"({"format":"sare-protocol","version":1,"name":"what-if test protocol",
 "scenarios":["unloaded-unassisted","loaded-assisted"],"order":"fixed","load_mass_kg":5,
 "lifts_per_scenario":4,"cadence_s":5,"rest_s":1,"relaxation_s":0,"baseline_s":2,"countdown_s":0.5,
 "normalisation":"none"})";

bool settled(ui::WhatIfPreview &preview)
{
    return QTest::qWaitFor([&] { return !preview.isPending(); }, 10000);
}

void typeInto(QLineEdit *field, const QString &text)
{
    field->selectAll();
    QTest::keyClicks(field, text);
}

void shoot(QWidget &screen, const QString &name)
{
    for (const QSize size : {QSize(1024, 640), QSize(1600, 1000)}) {
        screen.resize(size);
        QCoreApplication::processEvents();
        const QString dir = QCoreApplication::applicationDirPath() + QStringLiteral("/screenshots");
        QDir().mkpath(dir);
        const QString error = ui::captureWidgetToPng(
            &screen, dir + QStringLiteral("/%1-%2x%3.png").arg(name).arg(size.width()).arg(size.height()));
        QVERIFY2(error.isEmpty(), qPrintable(error));
    }
}

} // namespace

class TestReportsWhatIf : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

    // The session of one trial whose loaded-assisted run is the recording given, run with `set`.
    static std::optional<qint64> storeSession(storage::StudioDatabase &db, const QString &recording,
                                              qint64 set)
    {
        storage::TrialStore store(db);
        QString error;
        storage::TrialSessionRecord session;
        session.operatorName = QStringLiteral("Operator A");
        session.protocolName = QStringLiteral("what-if test protocol");
        session.protocolJson = kShortProtocol;
        session.subjects = QStringLiteral("S01");
        session.outDir = QFileInfo(recording).absolutePath();
        const auto sid = store.addSession(session, &error);
        storage::StoredTrial trial;
        trial.sessionId = sid.value_or(0);
        trial.subject = QStringLiteral("S01");
        trial.order = {QStringLiteral("loaded-assisted")};
        trial.parameterSetId = set;
        const auto tid = store.addTrial(trial, &error);
        storage::StoredScenarioRun run;
        run.trialId = tid.value_or(0);
        run.scenario = QStringLiteral("loaded-assisted");
        run.recording = QFileInfo(recording).completeBaseName();
        const auto rid = store.startScenarioRun(run, &error);
        storage::StoredFile file;
        file.trialId = run.trialId;
        file.scenarioRunId = rid;
        file.path = recording;
        const bool ok = sid && tid && rid && store.addFile(file, true, &error) &&
                        store.finishScenarioRun(*rid, storage::ScenarioRunState::Done, {}, {}, &error) &&
                        store.setTrialState(*tid, storage::TrialState::Complete, {}, &error);
        if (!ok)
            qWarning("%s", qPrintable(error));
        return ok ? sid : std::nullopt;
    }

    static replay::ReplayResult engine(const QString &path, const control::ParameterValues &values)
    {
        return replay::replaySession(replay::readRecordedSession(path),
                                     control::ControllerParameters::toSettings(values));
    }

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aStoredRecordingIsReplayedWithEditedParameters()
    {
        const QString edf = m_dir.filePath(QStringLiteral("S01-loaded-assisted-1.edf"));
        const auto sim =
            test::runSare({"simulate", "--scenario", "loaded-assisted", "--duration", "25", "--out", edf});
        QVERIFY2(sim.exitCode == 0, sim.err.constData());
        QString error;
        auto db = storage::StudioDatabase::open(m_dir.filePath(QStringLiteral("one.sqlite")), &error);
        QVERIFY2(db, qPrintable(error));
        const control::ControllerParameters metadata = control::ControllerParameters::loadBuiltIn();
        control::ParameterSet set{
            QStringLiteral("W-1 set"), {}, QDateTime::currentDateTimeUtc(), {}, metadata.defaults()};
        storage::ParameterSetRecord row;
        row.name = set.name;
        row.json = control::toParameterSetJson(set);
        const auto setId = db->saveParameterSet(row, &error);
        QVERIFY2(setId, qPrintable(error));
        const auto session = storeSession(*db, edf, *setId);
        QVERIFY(session);

        ui::ReportsScreen screen;
        screen.setDatabase(db.get(), QStringLiteral("Operator A"));
        screen.resize(1600, 1000);
        screen.show();
        QSignalSpy opened(&screen, &ui::ReportsScreen::storedSessionOpened);
        QVERIFY(screen.openStoredSession(*session));
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 20000);
        ui::StoredRecordingPreview *whatIf = screen.whatIfPreview();
        QVERIFY(whatIf);
        if (opened.first().at(1).toBool()) { // the tab comes with the session's report
            QVERIFY(screen.tabs()->isTabVisible(screen.tabs()->indexOf(whatIf)));
            screen.tabs()->setCurrentWidget(whatIf);
        }
        ui::WhatIfPreview &preview = whatIf->preview();
        QVERIFY(QTest::qWaitFor(
            [&] { return !whatIf->recordingText().startsWith(QStringLiteral("Reading")); }, 10000));
        QVERIFY(settled(preview));
        QCOMPARE(whatIf->runCount(), 1);
        QVERIFY2(whatIf->recordingText().contains(QStringLiteral("the trial's parameter set \"W-1 set\"")),
                 qPrintable(whatIf->recordingText()));
        QCOMPARE(whatIf->fields().field(kActivation)->text(), QStringLiteral("280"));

        // The recorded set's lifts are the engine's, the last five of them.
        const control::ParameterValues recorded = whatIf->fields().recorded();
        const replay::ReplayResult asRecorded = engine(edf, recorded);
        QVERIFY(asRecorded.lifts.size() >= 4);
        const std::size_t shown = std::min<std::size_t>(5, asRecorded.lifts.size());
        QCOMPARE(preview.outcome().lifts.size(), shown);
        QCOMPARE(preview.table()->rowCount(), int(shown));
        for (const ui::WhatIfLift &lift : preview.outcome().lifts)
            QVERIFY2(lift.active.activationS,
                     qPrintable(QStringLiteral("lift %1 never activated").arg(lift.index)));

        // Lower activation pressure: later activation in every lift, as the engine says.
        typeInto(whatIf->fields().field(kActivation), QStringLiteral("265"));
        QVERIFY(whatIf->fields().error().isEmpty());
        QVERIFY(settled(preview));
        const replay::ReplayResult lower = engine(edf, whatIf->fields().edited());
        QCOMPARE(preview.outcome().staged->activationKpa, 265.0);
        for (std::size_t i = 0; i < preview.outcome().lifts.size(); ++i) {
            const ui::WhatIfLift &lift = preview.outcome().lifts[i];
            const replay::ReplayLift &expected = lower.lifts[lower.lifts.size() - shown + i];
            QVERIFY(lift.staged && lift.staged->activationS && expected.activationS);
            QCOMPARE(*lift.staged->activationS, *expected.activationS);
            QVERIFY(*lift.staged->activationS > *lift.active.activationS);
        }
        shoot(screen, QStringLiteral("reports-whatif"));

        // Refused edits: said in words, naming the field, and the preview keeps the last good set.
        typeInto(whatIf->fields().field(kActivation), QStringLiteral("abc"));
        QVERIFY2(
            whatIf->fields().error().contains(QStringLiteral("Activation pressure: 'abc' is not a number")),
            qPrintable(whatIf->fields().error()));
        typeInto(whatIf->fields().field(kActivation), QStringLiteral("350"));
        QVERIFY2(whatIf->fields().error().contains(QStringLiteral("Activation pressure")) &&
                     whatIf->fields().error().contains(QStringLiteral("above the maximum 320 kPa")),
                 qPrintable(whatIf->fields().error()));
        // 12 kPa of hysteresis over an activation of 290: above baseline - activation (10 kPa).
        typeInto(whatIf->fields().field(kHysteresis), QStringLiteral("12"));
        typeInto(whatIf->fields().field(kActivation), QStringLiteral("290"));
        QVERIFY2(whatIf->fields().error().contains(QStringLiteral("Activation hysteresis")),
                 qPrintable(whatIf->fields().error()));
        QVERIFY(settled(preview));
        QCOMPARE(preview.outcome().staged->activationKpa, 265.0);
    }

    void aTrialTheProgramStoredListsItsRunsAndAMissingRecordingIsNamed()
    {
        const QString protocol = m_dir.filePath(QStringLiteral("protocol.json"));
        QFile f(protocol);
        QVERIFY(f.open(QIODevice::WriteOnly) && f.write(kShortProtocol) == kShortProtocol.size());
        f.close();
        const QString dbPath = m_dir.filePath(QStringLiteral("trial.sqlite"));
        const QString out = m_dir.filePath(QStringLiteral("trial"));
        const auto trial =
            test::runSare({"trial", "run", "--simulate", "--subjects", "1", "--skip-relaxation", "--protocol",
                           protocol, "--out", out, "--db", dbPath});
        QVERIFY2(trial.exitCode == 0, trial.err.constData());
        QString error;
        auto db = storage::StudioDatabase::open(dbPath, &error);
        QVERIFY2(db, qPrintable(error));
        const QList<storage::TrialSessionRecord> sessions = storage::TrialStore(*db).sessions();
        QCOMPARE(sessions.size(), 1);

        ui::ReportsScreen screen;
        screen.setDatabase(db.get(), QStringLiteral("Operator A"));
        QSignalSpy opened(&screen, &ui::ReportsScreen::storedSessionOpened);
        QVERIFY(screen.openStoredSession(sessions.first().id));
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 20000);
        ui::StoredRecordingPreview *whatIf = screen.whatIfPreview();
        QCOMPARE(whatIf->runCount(), 2); // the two scenario runs; the baseline is no run
        auto *runs = whatIf->findChild<QComboBox *>(QStringLiteral("whatIfRunCombo"));
        const int assisted = runs->findText(QStringLiteral("loaded-assisted"), Qt::MatchContains);
        QVERIFY(assisted >= 0);
        whatIf->setCurrentRun(runs->itemData(assisted).toLongLong());
        QVERIFY(QTest::qWaitFor(
            [&] { return !whatIf->recordingText().startsWith(QStringLiteral("Reading")); }, 10000));
        QVERIFY(settled(whatIf->preview()));
        const QString path = QDir(out).filePath(QStringLiteral("S01-loaded-assisted-1.edf"));
        QVERIFY2(whatIf->recordingText().contains(path), qPrintable(whatIf->recordingText()));
        const replay::ReplayResult asRecorded = engine(path, whatIf->fields().recorded());
        QCOMPARE(whatIf->preview().outcome().lifts.size(), std::min<std::size_t>(5, asRecorded.lifts.size()));
        QVERIFY(!whatIf->preview().outcome().lifts.empty());
        // The trial armed the run as its recording began: every lift assisted as recorded, and
        // a lower activation pressure typed in activates later in each.
        typeInto(whatIf->fields().field(kActivation), QStringLiteral("265"));
        QVERIFY(settled(whatIf->preview()));
        for (const ui::WhatIfLift &lift : whatIf->preview().outcome().lifts) {
            QVERIFY2(lift.active.activationS && lift.staged && lift.staged->activationS,
                     qPrintable(QStringLiteral("lift %1 never activated").arg(lift.index)));
            QVERIFY(*lift.staged->activationS > *lift.active.activationS);
        }

        // The other run's recording is gone: its pick says which file and why.
        const int unassisted = runs->findText(QStringLiteral("unloaded-unassisted"), Qt::MatchContains);
        const QString gone = QDir(out).filePath(QStringLiteral("S01-unloaded-unassisted-1.edf"));
        QVERIFY(QFile::remove(gone));
        QSignalSpy loaded(whatIf, &ui::StoredRecordingPreview::recordingLoaded);
        whatIf->setCurrentRun(runs->itemData(unassisted).toLongLong());
        QTRY_COMPARE_WITH_TIMEOUT(loaded.count(), 1, 10000);
        QCOMPARE(loaded.first().at(0).toBool(), false);
        QVERIFY2(whatIf->recordingText().contains(QFileInfo(gone).fileName()),
                 qPrintable(whatIf->recordingText()));
        QVERIFY(settled(whatIf->preview()));
        QVERIFY(whatIf->preview().outcome().lifts.empty());
        QCOMPARE(whatIf->preview().statusText(),
                 QStringLiteral("Nothing to preview: the recording cannot be read."));
    }
};

QTEST_MAIN(TestReportsWhatIf)
#include "tst_reportswhatif.moc"
