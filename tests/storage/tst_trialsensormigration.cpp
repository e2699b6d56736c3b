// Schema v5 (docs/trials.md): a database written by v4, with a trial and its recording, opens,
// is upgraded in place and gains the files row's sensor columns; its old rows read as not known
// (NULL), new rows keep exactly what they are given, and the columns refuse a height, length or
// sensitivity no sensor has.

#include "core/storage/StudioDatabase.h"
#include "core/storage/StudioSchema.h"
#include "core/storage/TrialStore.h"

#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace sare::storage;

namespace {

const QStringList kSensorColumns = {"sensor_height_mm",    "sensor_length_mm",
                                    "geometry_source",     "strain_model",
                                    "strain_baseline_kpa", "strain_sensitivity_kpa_per_pct"};

// A v4 file as the previous release left it: a session, a trial and its baseline recording.
bool writeVersionFour(const QString &path, QString *error)
{
    bool ok = false;
    {
        QSqlDatabase raw = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("v4"));
        raw.setDatabaseName(path);
        ok = raw.open() && migrateStudioSchema(raw, 4, error) && readStudioSchemaVersion(raw, error) == 4;
        QSqlQuery q(raw);
        for (const char *statement :
             {"INSERT INTO sessions (started_utc, operator_name, kind, protocol_name, protocol_json, "
              "subjects, out_dir) VALUES ('2026-12-01T09:00:00.000Z', 'A', 'hardware', 'paper', '{}', "
              "'W-017', '/data')",
              "INSERT INTO trials (session_id, subject, subject_number, scenario_order, state, "
              "started_utc) VALUES (1, 'W-017', 1, 'loaded-assisted', 'complete', "
              "'2026-12-01T09:00:00.000Z')",
              "INSERT INTO files (trial_id, path, kind, size_bytes, sha256, registered_utc) VALUES (1, "
              "'/data/W-017-baseline.edf', 'edf', 0, "
              "'e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855', "
              "'2026-12-01T09:00:01.000Z')"})
            if (ok && !q.exec(QString::fromLatin1(statement))) {
                *error = q.lastError().text();
                ok = false;
            }
        if (ok && q.exec(QStringLiteral("SELECT sensor_height_mm FROM files"))) {
            *error = QStringLiteral("v4 already has the v5 columns");
            ok = false;
        }
        raw.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("v4"));
    return ok;
}

QStringList columnsOf(QSqlDatabase db, const QString &table)
{
    QStringList names;
    QSqlQuery q(db);
    q.exec(QStringLiteral("PRAGMA table_info(%1)").arg(table));
    while (q.next())
        names << q.value(1).toString();
    return names;
}

} // namespace

class TestTrialSensorMigration : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aVersionFourDatabaseIsUpgradedAndKeepsItsRows()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("studio.sqlite"));
        QString error;
        QVERIFY2(writeVersionFour(path, &error), qPrintable(error));

        auto db = StudioDatabase::open(path, &error);
        QVERIFY2(db, qPrintable(error));
        QCOMPARE(db->schemaVersion(), StudioDatabase::latestSchemaVersion()); // v5 and any later
        const QStringList columns = columnsOf(db->connection(), QStringLiteral("files"));
        for (const QString &c : kSensorColumns)
            QVERIFY2(columns.contains(c), qPrintable(c));
        QSqlQuery q(db->connection());
        QVERIFY(q.exec(QStringLiteral("SELECT description FROM schema_version WHERE version = 5")) &&
                q.next());
        QVERIFY(q.value(0).toString().contains(QLatin1String("sensor geometry")));
        QVERIFY(q.exec(QStringLiteral("SELECT %1 FROM files").arg(kSensorColumns.join(QLatin1Char(',')))));
        QVERIFY(q.next());
        for (int i = 0; i < kSensorColumns.size(); ++i)
            QVERIFY2(q.value(i).isNull(), qPrintable(kSensorColumns[i]));

        TrialStore store(*db);
        const QList<StoredFile> old = store.files(1);
        QCOMPARE(old.size(), 1);
        QCOMPARE(old[0].path, QStringLiteral("/data/W-017-baseline.edf"));
        QVERIFY(!old[0].sensor.isKnown());

        StoredFile f;
        f.trialId = 1;
        f.path = QStringLiteral("/data/W-017-loaded-assisted-1.edf");
        f.sensor.sensorHeightMm = 90.0;
        f.sensor.sensorLengthMm = 300.0;
        f.sensor.geometrySource = QStringLiteral("simulated subject model");
        f.sensor.strainModel = QStringLiteral("linear");
        f.sensor.strainBaselineKpa = 300.0;
        f.sensor.strainSensitivityKpaPerPct = 4.5;
        QVERIFY2(store.addFile(f, false, &error), qPrintable(error));
        QCOMPARE(store.files(1).last().sensor, f.sensor);
        // Only what is known: the rest stays NULL.
        StoredFile partial = f;
        partial.sensor = {};
        partial.sensor.sensorHeightMm = 85.0;
        QVERIFY2(store.addFile(partial, false, &error), qPrintable(error));
        QCOMPARE(store.files(1).last().sensor, partial.sensor);
        QVERIFY(
            q.exec(QStringLiteral("SELECT typeof(sensor_length_mm), typeof(strain_baseline_kpa) FROM files "
                                  "ORDER BY id DESC LIMIT 1")) &&
            q.next());
        QCOMPARE(q.value(0).toString(), QStringLiteral("null"));
        QCOMPARE(q.value(1).toString(), QStringLiteral("null"));

        QVERIFY(q.exec(QStringLiteral("PRAGMA integrity_check")) && q.next());
        QCOMPARE(q.value(0).toString(), QStringLiteral("ok"));
        db.reset();
        db = StudioDatabase::open(path, &error); // opening again migrates nothing
        QVERIFY2(db, qPrintable(error));
        QCOMPARE(db->schemaVersion(), StudioDatabase::latestSchemaVersion());
    }

    void theColumnsRefuseValuesNoSensorHas()
    {
        QTemporaryDir dir;
        QString error;
        auto db = StudioDatabase::open(dir.filePath(QStringLiteral("studio.sqlite")), &error);
        QVERIFY2(db, qPrintable(error));
        QSqlQuery q(db->connection());
        QVERIFY(
            q.exec(QStringLiteral("INSERT INTO sessions (started_utc, operator_name, kind, protocol_name, "
                                  "protocol_json, subjects, out_dir) VALUES ('t', 'A', 'hardware', 'p', "
                                  "'{}', 'W', '/d')")));
        QVERIFY(
            q.exec(QStringLiteral("INSERT INTO trials (session_id, subject, subject_number, scenario_order, "
                                  "state, started_utc) VALUES (1, 'W', 1, '', 'running', 't')")));
        const QString insert = QStringLiteral("INSERT INTO files (trial_id, path, kind, registered_utc, %1) "
                                              "VALUES (1, '/d/a.edf', 'edf', 't', %2)");
        for (const auto &[column, value] :
             std::vector<std::pair<QString, QString>>{{"sensor_height_mm", "0"},
                                                      {"sensor_length_mm", "-300"},
                                                      {"strain_sensitivity_kpa_per_pct", "0"},
                                                      {"geometry_source", "' '"},
                                                      {"strain_model", "''"}})
            QVERIFY2(!q.exec(insert.arg(column, value)), qPrintable(column));
        QVERIFY2(q.exec(insert.arg(QStringLiteral("sensor_height_mm"), QStringLiteral("90"))),
                 qPrintable(q.lastError().text()));
    }
};

QTEST_GUILESS_MAIN(TestTrialSensorMigration)
#include "tst_trialsensormigration.moc"
