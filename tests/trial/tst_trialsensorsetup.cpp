// What each recording was made with, in the studio database (schema v5, docs/trials.md): a
// trial registered through TrialDatabaseLink with a sensor setup stores exactly it on every
// recording's file row and `sare trial list` shows it; one registered without stores NULLs, as
// do values no sensor has (not zeros or NaN); a resumed trial's recordings each keep their own.
// A session's recordingSetup(), what the trial service hands the link, gives the EDF+
// annotation's text, and `sare trial run --simulate --db` stores what its recordings say.
#include "../app/SareCli.h"

#include "core/storage/RecordingReader.h"
#include "core/storage/StudioDatabase.h"
#include "core/storage/TrialStore.h"
#include "core/trialdb/TrialDatabaseLink.h"
#include "devices/runtime/SuitSession.h"

#include "tests/trial/ShortProtocol.h"
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace sare;
using sare::test::runSare;

namespace {

storage::StoredSensorSetup fitted()
{
    storage::StoredSensorSetup s;
    s.sensorHeightMm = 85.5;
    s.sensorLengthMm = 310.0;
    s.geometrySource = QStringLiteral("fitting of W-017");
    s.strainModel = QStringLiteral("linear");
    s.strainBaselineKpa = 300.0;
    s.strainSensitivityKpaPerPct = 4.5;
    return s;
}

void touch(const QString &path)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("not really an EDF+, only hashed");
}

// One subject's baseline and first scenario run through the link, as the trial service drives it.
qint64 registerTrial(storage::StudioDatabase &db, const QString &protocolPath, const QString &dir,
                     const std::optional<storage::StoredSensorSetup> &setup)
{
    QDir().mkpath(dir);
    QFile protocolFile(protocolPath);
    protocolFile.open(QIODevice::ReadOnly);
    const trial::TrialProtocol protocol = trial::loadProtocol(protocolPath);
    trialdb::TrialDatabaseLink link(db);
    link.prepare(QStringLiteral("socketcan:can0"), protocolFile.readAll());
    if (setup)
        link.setSensorSetup(*setup);
    trial::TrialRecord record;
    record.subject = QStringLiteral("W-017");
    record.order = protocol.orderFor(1);
    link.trialStarting(protocol, record, dir);
    const QString baseline = QDir(dir).filePath(QStringLiteral("W-017-baseline.edf"));
    touch(baseline);
    link.recordingStarting(baseline, std::nullopt, 0, 1);
    link.recordingFinished(baseline, nullptr, false);
    trial::ScenarioRun run;
    run.scenario = record.order.front();
    run.recordingName = QStringLiteral("W-017-%1-1").arg(trial::scenarioName(run.scenario));
    run.outcome = trial::RunOutcome::Completed;
    const QString path = QDir(dir).filePath(run.recordingName + QStringLiteral(".edf"));
    touch(path);
    link.recordingStarting(path, run.scenario, 0, 1);
    link.recordingFinished(path, &run, false);
    record.runs.push_back(run);
    link.trialEnded(record, true);
    return link.trialId();
}

QJsonObject listedTrial(const QString &dbPath, QByteArray *text)
{
    const auto r = runSare({"trial", "list", "--db", dbPath, "--json"});
    if (r.exitCode != 0)
        qWarning("%s", r.err.constData());
    if (text)
        *text = runSare({"trial", "list", "--db", dbPath}).out;
    const QJsonArray sessions = QJsonDocument::fromJson(r.out).object()["sessions"].toArray();
    return sessions.isEmpty() ? QJsonObject() : sessions.last()["trials"].toArray().last().toObject();
}

} // namespace

class TestTrialSensorSetup : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void theLinkStoresExactlyTheSetupItIsGiven()
    {
        QTemporaryDir dir;
        const QString dbPath = dir.filePath(QStringLiteral("studio.sqlite"));
        QString error;
        auto db = storage::StudioDatabase::open(dbPath, &error);
        QVERIFY2(db, qPrintable(error));
        const qint64 trialId = registerTrial(*db, sare::test::writeShortProtocol(dir), dir.path(), fitted());
        const QList<storage::StoredFile> files = storage::TrialStore(*db).files(trialId);
        QCOMPARE(files.size(), 2);
        for (const storage::StoredFile &f : files)
            QVERIFY2(f.sensor == fitted(), qPrintable(f.path));
        db.reset();

        QByteArray text;
        const QJsonObject t = listedTrial(dbPath, &text);
        const QJsonArray setups = t["sensor_setups"].toArray();
        QCOMPARE(setups.size(), 1); // the baseline and the run share one
        const QJsonObject s = setups[0].toObject();
        QCOMPARE(s["sensor_height_mm"].toDouble(), 85.5);
        QCOMPARE(s["sensor_length_mm"].toDouble(), 310.0);
        QCOMPARE(s["geometry_source"].toString(), QStringLiteral("fitting of W-017"));
        QCOMPARE(s["strain_model"].toString(), QStringLiteral("linear"));
        QCOMPARE(s["strain_baseline_kpa"].toDouble(), 300.0);
        QCOMPARE(s["strain_sensitivity_kpa_per_pct"].toDouble(), 4.5);
        QCOMPARE(s["recordings"].toArray().size(), 2);
        const QJsonObject runFile = t["runs"][0]["files"][0]["sensor"].toObject();
        QCOMPARE(runFile["sensor_height_mm"].toDouble(), 85.5);
        QVERIFY2(text.contains("    sensor h 85.5 mm, L 310.0 mm (fitting of W-017); strain linear, 300 kPa, "
                               "4.50 kPa/%\n"),
                 text.constData());
    }

    void missingOrImpossibleValuesAreStoredAsNull()
    {
        QTemporaryDir dir;
        const QString dbPath = dir.filePath(QStringLiteral("studio.sqlite"));
        QString error;
        auto db = storage::StudioDatabase::open(dbPath, &error);
        QVERIFY2(db, qPrintable(error));
        const QString protocol = sare::test::writeShortProtocol(dir);
        registerTrial(*db, protocol, dir.filePath(QStringLiteral("none")), std::nullopt);
        storage::StoredSensorSetup broken;
        broken.sensorHeightMm = 0.0;
        broken.sensorLengthMm = std::nan("");
        broken.geometrySource = QStringLiteral("  ");
        broken.strainBaselineKpa = INFINITY;
        broken.strainSensitivityKpaPerPct = -4.5;
        registerTrial(*db, protocol, dir.filePath(QStringLiteral("broken")), broken);
        QSqlQuery q(db->connection());
        QVERIFY(q.exec(QStringLiteral(
            "SELECT count(*) FROM files WHERE coalesce(sensor_height_mm, sensor_length_mm, geometry_source, "
            "strain_model, strain_baseline_kpa, strain_sensitivity_kpa_per_pct) IS NOT NULL")));
        QVERIFY(q.next());
        QCOMPARE(q.value(0).toInt(), 0);
        QVERIFY(q.exec(QStringLiteral("SELECT count(*) FROM files")) && q.next());
        QCOMPARE(q.value(0).toInt(), 4);
        db.reset();

        QByteArray text;
        const QJsonObject t = listedTrial(dbPath, &text);
        const QJsonObject s = t["sensor_setups"][0].toObject();
        for (const char *key : {"sensor_height_mm", "sensor_length_mm", "geometry_source", "strain_model",
                                "strain_baseline_kpa", "strain_sensitivity_kpa_per_pct"})
            QVERIFY2(s[key].isNull(), key);
        QVERIFY(t["files"][0]["sensor"].isNull());
        QVERIFY2(text.contains("    sensor setup not recorded\n"), text.constData());
    }

    // Resumed on another session (here without the fitting), a trial's later recordings keep
    // their own setup; the earlier ones keep theirs.
    void aResumedTrialKeepsEachRecordingsOwnSetup()
    {
        QTemporaryDir dir;
        const QString dbPath = dir.filePath(QStringLiteral("studio.sqlite"));
        QString error;
        auto db = storage::StudioDatabase::open(dbPath, &error);
        QVERIFY2(db, qPrintable(error));
        const QString protocolPath = sare::test::writeShortProtocol(dir);
        const qint64 trialId = registerTrial(*db, protocolPath, dir.path(), fitted());
        storage::StoredSensorSetup unfitted = fitted();
        unfitted.sensorHeightMm = 60.0;
        unfitted.sensorLengthMm = 300.0;
        unfitted.geometrySource = QStringLiteral("default, not measured");

        const trial::TrialProtocol protocol = trial::loadProtocol(protocolPath);
        trialdb::TrialDatabaseLink link(*db);
        link.prepare(QStringLiteral("socketcan:can0"), QByteArray("{}"));
        link.resumeNext(*storage::TrialStore(*db).trial(trialId));
        link.setSensorSetup(unfitted);
        trial::TrialRecord record;
        record.subject = QStringLiteral("W-017");
        record.order = protocol.orderFor(1);
        link.trialStarting(protocol, record, dir.path());
        trial::ScenarioRun run;
        run.scenario = record.order[1];
        run.recordingName = QStringLiteral("W-017-%1-1").arg(trial::scenarioName(run.scenario));
        run.outcome = trial::RunOutcome::Completed;
        const QString path = dir.filePath(run.recordingName + QStringLiteral(".edf"));
        touch(path);
        link.recordingStarting(path, run.scenario, 1, 1);
        link.recordingFinished(path, &run, false);
        QCOMPARE(link.trialId(), trialId);
        db.reset();

        QByteArray text;
        const QJsonArray setups = listedTrial(dbPath, &text)["sensor_setups"].toArray();
        QCOMPARE(setups.size(), 2);
        QCOMPARE(setups[0]["sensor_height_mm"].toDouble(), 85.5);
        QCOMPARE(setups[0]["recordings"].toArray().size(), 2);
        QCOMPARE(setups[1]["sensor_height_mm"].toDouble(), 60.0);
        QCOMPARE(setups[1]["recordings"].toArray(), QJsonArray{run.recordingName});
        QVERIFY2(
            text.contains(QStringLiteral("    sensor h 60.0 mm, L 300.0 mm (default, not measured); strain "
                                         "linear, 300 kPa, 4.50 kPa/% for %1\n")
                              .arg(run.recordingName)
                              .toUtf8()),
            text.constData());
    }

    void aSessionsSetupIsWhatItsRecordingsState()
    {
        runtime::SessionOptions options;
        options.spine = {77.0, 290.0};
        options.spineSource = QStringLiteral("fitting of W-017");
        const runtime::SuitSession session(options);
        const runtime::RecordingSetup setup = session.recordingSetup();
        QCOMPARE(runtime::annotationText(setup.strain),
                 QStringLiteral("strain: linear, 300 kPa, 4.50 kPa/%"));
        const storage::StoredSensorSetup stored = runtime::storedSensorSetup(setup);
        QCOMPARE(stored.sensorHeightMm, std::optional(77.0));
        QCOMPARE(stored.sensorLengthMm, std::optional(290.0));
        QCOMPARE(stored.geometrySource, QStringLiteral("fitting of W-017"));
        QCOMPARE(stored.strainModel, QStringLiteral("linear"));
        QCOMPARE(stored.strainBaselineKpa, std::optional(300.0));
        QCOMPARE(stored.strainSensitivityKpaPerPct, std::optional(4.5));
    }

    // The database row and the EDF+ annotations of one recording say the same.
    void aSimulatedTrialStoresWhatItsRecordingsSay()
    {
        QTemporaryDir dir;
        const QString dbPath = dir.filePath(QStringLiteral("studio.sqlite"));
        sare::test::ShortProtocol shortened;
        shortened.liftsPerScenario = 1;
        const QString out = dir.filePath(QStringLiteral("run"));
        const auto r = runSare({"trial", "run", "--simulate", "--subjects", "1", "--out", out, "--protocol",
                                sare::test::writeShortProtocol(dir, shortened), "--db", dbPath});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject t = listedTrial(dbPath, nullptr);
        const QJsonArray setups = t["sensor_setups"].toArray();
        QCOMPARE(setups.size(), 1);
        QCOMPARE(setups[0]["recordings"].toArray().size(), 5); // the baseline and four scenarios
        const QJsonObject s = setups[0].toObject();
        QCOMPARE(s["geometry_source"].toString(), QStringLiteral("simulated subject model"));
        const QString edf = t["files"][0]["path"].toString();
        QStringList notes;
        for (const storage::Event &e : storage::RecordingReader().read(edf).events)
            notes << e.text;
        QVERIFY2(notes.contains(QStringLiteral("sensor h %1 mm, L %2 mm")
                                    .arg(s["sensor_height_mm"].toDouble(), 0, 'f', 1)
                                    .arg(s["sensor_length_mm"].toDouble(), 0, 'f', 1)),
                 qPrintable(notes.join(QStringLiteral(" | "))));
        QVERIFY(notes.contains(QStringLiteral("h from: simulated subject model")));
        QVERIFY(notes.contains(QStringLiteral("strain: %1, %2 kPa, %3 kPa/%")
                                   .arg(s["strain_model"].toString())
                                   .arg(s["strain_baseline_kpa"].toDouble(), 0, 'f', 0)
                                   .arg(s["strain_sensitivity_kpa_per_pct"].toDouble(), 0, 'f', 2)));
    }
};

QTEST_GUILESS_MAIN(TestTrialSensorSetup)
#include "tst_trialsensorsetup.moc"
