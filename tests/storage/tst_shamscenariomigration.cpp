// Schema v9 (docs/trials.md, "Sham scenarios"): a v8 database with a trial, a scenario run and
// its file opens, is upgraded in place, keeps its rows and keys, and then accepts sham runs
// (and still refuses an unknown scenario), on its own connection and on another. A database
// whose scenario check is not the one schema 3 made is refused, named, and left at v8.

#include "core/storage/StudioDatabase.h"
#include "core/storage/StudioSchema.h"

#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace sare::storage;

namespace {

// A v8 file with one trial, one loaded-assisted run and its recording; `alter` edits its
// scenario_runs text (through writable_schema) to stand for a schema this program did not make.
bool writeVersionEight(const QString &path, bool alter, QString *error)
{
    bool ok = false;
    {
        QSqlDatabase raw = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("v8"));
        raw.setDatabaseName(path);
        ok = raw.open() && migrateStudioSchema(raw, 8, error) && readStudioSchemaVersion(raw, error) == 8;
        QSqlQuery q(raw);
        QStringList statements{
            "PRAGMA foreign_keys = ON",
            "INSERT INTO sessions (started_utc, operator_name, kind, protocol_name, protocol_json, subjects, "
            "out_dir) VALUES ('2026-12-01T09:00:00.000Z', 'A', 'simulated', 'paper', '{}', 'S01', '/data')",
            "INSERT INTO trials (session_id, subject, subject_number, scenario_order, state, started_utc) "
            "VALUES (1, 'S01', 1, 'loaded-assisted', 'complete', '2026-12-01T09:00:00.000Z')",
            "INSERT INTO scenario_runs (trial_id, position, scenario, attempt, recording, state, "
            "started_utc) "
            "VALUES (1, 0, 'loaded-assisted', 1, 'S01-loaded-assisted-1', 'done', "
            "'2026-12-01T09:01:00.000Z')",
            "INSERT INTO files (trial_id, scenario_run_id, path, kind, registered_utc) VALUES (1, 1, "
            "'/data/S01-loaded-assisted-1.edf', 'edf', '2026-12-01T09:01:00.000Z')"};
        if (alter)
            statements << "PRAGMA writable_schema = ON"
                       << "UPDATE sqlite_master SET sql = replace(sql, '''loaded-assisted'')', "
                          "'''loaded-assisted'' )') WHERE name = 'scenario_runs'"
                       << "PRAGMA schema_version = 500"
                       << "PRAGMA writable_schema = OFF";
        for (const QString &statement : statements)
            if (ok && !q.exec(statement)) {
                *error = statement + QStringLiteral(": ") + q.lastError().text();
                ok = false;
            }
        raw.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("v8"));
    return ok;
}

bool insertRun(QSqlDatabase db, const QString &scenario, QString *error)
{
    QSqlQuery q(db);
    q.prepare(
        QStringLiteral("INSERT INTO scenario_runs (trial_id, position, scenario, attempt, recording, "
                       "state, started_utc) VALUES (1, 1, ?, 1, 'r', 'done', '2026-12-01T09:02:00.000Z')"));
    q.addBindValue(scenario);
    const bool ok = q.exec();
    if (!ok)
        *error = q.lastError().text();
    return ok;
}

} // namespace

class TestShamScenarioMigration : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aVersionEightDatabaseIsUpgradedAndAcceptsShamRuns()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("studio.sqlite"));
        QString error;
        QVERIFY2(writeVersionEight(path, false, &error), qPrintable(error));

        auto db = StudioDatabase::open(path, &error);
        QVERIFY2(db, qPrintable(error));
        QVERIFY(StudioDatabase::latestSchemaVersion() >= 9);
        QCOMPARE(db->schemaVersion(), StudioDatabase::latestSchemaVersion());
        QSqlQuery q(db->connection());
        QVERIFY(q.exec(QStringLiteral("SELECT description FROM schema_version WHERE version = 9")) &&
                q.next());
        QCOMPARE(q.value(0).toString(), QStringLiteral("sham scenario runs"));
        // The old rows, and the file's key to its run, are as they were.
        QVERIFY(q.exec(QStringLiteral("SELECT r.scenario, f.path FROM files f JOIN scenario_runs r ON "
                                      "r.id = f.scenario_run_id")) &&
                q.next());
        QCOMPARE(q.value(0).toString(), QStringLiteral("loaded-assisted"));
        QCOMPARE(q.value(1).toString(), QStringLiteral("/data/S01-loaded-assisted-1.edf"));
        QVERIFY(q.exec(QStringLiteral("PRAGMA integrity_check")) && q.next());
        QCOMPARE(q.value(0).toString(), QStringLiteral("ok"));
        QVERIFY(q.exec(QStringLiteral("PRAGMA foreign_key_check")));
        QVERIFY(!q.next());

        QVERIFY2(insertRun(db->connection(), QStringLiteral("loaded-sham"), &error), qPrintable(error));
        QVERIFY(!insertRun(db->connection(), QStringLiteral("loaded-shams"), &error));
        QVERIFY2(error.contains(QLatin1String("CHECK")), qPrintable(error));

        // Another connection reads the widened check too.
        {
            QSqlDatabase other =
                QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("other"));
            other.setDatabaseName(path);
            QVERIFY(other.open());
            QVERIFY2(insertRun(other, QStringLiteral("unloaded-sham"), &error), qPrintable(error));
            QVERIFY(!insertRun(other, QStringLiteral("sham"), &error));
            other.close();
        }
        QSqlDatabase::removeDatabase(QStringLiteral("other"));
    }

    void aScenarioCheckThisProgramDidNotMakeIsRefusedAndLeftAlone()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("foreign.sqlite"));
        QString error;
        QVERIFY2(writeVersionEight(path, true, &error), qPrintable(error));
        QVERIFY(!StudioDatabase::open(path, &error));
        QVERIFY2(error.contains(QLatin1String("scenario_runs")) && error.contains(QLatin1String("schema 9")),
                 qPrintable(error));
        {
            QSqlDatabase raw = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("after"));
            raw.setDatabaseName(path);
            QVERIFY(raw.open());
            QCOMPARE(readStudioSchemaVersion(raw, &error), std::optional<int>(8));
            raw.close();
        }
        QSqlDatabase::removeDatabase(QStringLiteral("after"));
    }
};

QTEST_GUILESS_MAIN(TestShamScenarioMigration)
#include "tst_shamscenariomigration.moc"
