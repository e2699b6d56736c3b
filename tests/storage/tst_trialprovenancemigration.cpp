// Schema v6 (docs/trials.md): a database written by v5, with a worker, a parameter set and a
// trial, opens, is upgraded in place and gains the trials row's parameter set, audit trail head
// and operator; its old rows read as not known (NULL), new rows keep exactly what they are
// given, and the parameter set must be one the database holds.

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

const QStringList kColumns = {"parameter_set_id", "audit_seq", "operator_name"};

// A v5 file as the previous release left it: a worker, a parameter set and a trial of theirs.
bool writeVersionFive(const QString &path, QString *error)
{
    bool ok = false;
    {
        QSqlDatabase raw = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("v5"));
        raw.setDatabaseName(path);
        ok = raw.open() && migrateStudioSchema(raw, 5, error) && readStudioSchemaVersion(raw, error) == 5;
        QSqlQuery q(raw);
        for (const char *statement :
             {"INSERT INTO workers (code, height_m, mass_kg, created_utc) VALUES ('W-017', 1.78, 75, "
              "'2026-12-01T08:00:00.000Z')",
              "INSERT INTO parameter_sets (worker_id, name, saved_utc, saved_by, schema_version, json) "
              "VALUES (1, 'fitted', '2026-12-01T08:30:00.000Z', 'A', 1, '{}')",
              "INSERT INTO sessions (started_utc, operator_name, kind, protocol_name, protocol_json, "
              "subjects, out_dir) VALUES ('2026-12-01T09:00:00.000Z', 'A', 'hardware', 'paper', '{}', "
              "'W-017', '/data')",
              "INSERT INTO trials (session_id, worker_id, subject, subject_number, scenario_order, state, "
              "started_utc) VALUES (1, 1, 'W-017', 1, 'loaded-assisted', 'complete', "
              "'2026-12-01T09:00:00.000Z')"})
            if (ok && !q.exec(QString::fromLatin1(statement))) {
                *error = q.lastError().text();
                ok = false;
            }
        if (ok && q.exec(QStringLiteral("SELECT audit_seq FROM trials"))) {
            *error = QStringLiteral("v5 already has the v6 columns");
            ok = false;
        }
        raw.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("v5"));
    return ok;
}

} // namespace

class TestTrialProvenanceMigration : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aVersionFiveDatabaseIsUpgradedAndKeepsItsRows()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("studio.sqlite"));
        QString error;
        QVERIFY2(writeVersionFive(path, &error), qPrintable(error));

        auto db = StudioDatabase::open(path, &error);
        QVERIFY2(db, qPrintable(error));
        QVERIFY(StudioDatabase::latestSchemaVersion() >= 6);
        QCOMPARE(db->schemaVersion(), StudioDatabase::latestSchemaVersion());
        QSqlQuery q(db->connection());
        QVERIFY(q.exec(QStringLiteral("SELECT description FROM schema_version WHERE version = 6")) &&
                q.next());
        QVERIFY(q.value(0).toString().contains(QLatin1String("parameter set")));
        QVERIFY(q.exec(QStringLiteral("SELECT %1 FROM trials").arg(kColumns.join(QLatin1Char(',')))));
        QVERIFY(q.next());
        for (int i = 0; i < kColumns.size(); ++i)
            QVERIFY2(q.value(i).isNull(), qPrintable(kColumns[i]));
        q.finish();

        std::optional<TrialStore> stored(std::in_place, *db);
        TrialStore &store = *stored;
        const std::optional<StoredTrial> old = store.trial(1);
        QVERIFY(old);
        QCOMPARE(old->workerId, std::optional<qint64>(1));
        QVERIFY(!old->parameterSetId);
        QVERIFY(!old->auditSeq);
        QVERIFY(old->operatorName.isEmpty());

        StoredTrial t;
        t.sessionId = 1;
        t.workerId = 1;
        t.parameterSetId = 1;
        t.auditSeq = 0;
        t.operatorName = QStringLiteral("A. Operator");
        t.subject = QStringLiteral("W-017");
        t.order = QStringList{QStringLiteral("loaded-assisted")};
        const auto id = store.addTrial(t, &error);
        QVERIFY2(id, qPrintable(error));
        const std::optional<StoredTrial> back = store.trial(*id);
        QCOMPARE(back->parameterSetId, t.parameterSetId);
        QCOMPARE(back->auditSeq, t.auditSeq);
        QCOMPARE(back->operatorName, t.operatorName);
        // An anonymous subject: nothing known, stored as NULL (not 0, not '').
        StoredTrial anonymous;
        anonymous.sessionId = 1;
        anonymous.subject = QStringLiteral("S01");
        anonymous.order = t.order;
        const auto anonymousId = store.addTrial(anonymous, &error);
        QVERIFY2(anonymousId, qPrintable(error));
        QVERIFY(q.exec(QStringLiteral("SELECT typeof(parameter_set_id), typeof(audit_seq), "
                                      "typeof(operator_name) FROM trials WHERE id = %1")
                           .arg(*anonymousId)) &&
                q.next());
        for (int i = 0; i < 3; ++i)
            QCOMPARE(q.value(i).toString(), QStringLiteral("null"));
        q.finish();

        QVERIFY(q.exec(QStringLiteral("PRAGMA integrity_check")) && q.next());
        QCOMPARE(q.value(0).toString(), QStringLiteral("ok"));
        q = QSqlQuery(); // nothing may hold the connection when it closes
        stored.reset();
        db.reset();
        db = StudioDatabase::open(path, &error); // opening again migrates nothing
        QVERIFY2(db, qPrintable(error));
        QCOMPARE(db->schemaVersion(), StudioDatabase::latestSchemaVersion());
    }

    void aTrialNamesOnlyAStoredParameterSet()
    {
        QTemporaryDir dir;
        QString error;
        auto db = StudioDatabase::open(dir.filePath(QStringLiteral("studio.sqlite")), &error);
        QVERIFY2(db, qPrintable(error));
        TrialStore store(*db);
        TrialSessionRecord session;
        session.protocolName = QStringLiteral("p");
        session.outDir = QStringLiteral("/d");
        const auto sessionId = store.addSession(session, &error);
        QVERIFY2(sessionId, qPrintable(error));
        StoredTrial t;
        t.sessionId = *sessionId;
        t.subject = QStringLiteral("S01");
        t.order = QStringList{QStringLiteral("loaded-assisted")};
        t.parameterSetId = 42;
        QVERIFY(!store.addTrial(t, &error));
        t.parameterSetId.reset();
        t.operatorName = QStringLiteral("  ");
        QVERIFY2(store.addTrial(t, &error), qPrintable(error)); // blank: not known, NULL
        QSqlQuery q(db->connection());
        QVERIFY(!q.exec(QStringLiteral("UPDATE trials SET audit_seq = -1")));
    }

    void theAuditHeadIsTheChainsNewestSeq()
    {
        QTemporaryDir dir;
        QString error;
        auto db = StudioDatabase::open(dir.filePath(QStringLiteral("studio.sqlite")), &error);
        QVERIFY2(db, qPrintable(error));
        TrialStore store(*db);
        QCOMPARE(store.auditHeadSeq(&error), std::optional<qint64>(0));
        AuditRecord entry;
        entry.who = QStringLiteral("A");
        entry.role = QStringLiteral("clinician");
        entry.key = QStringLiteral("activation_pressure_kpa");
        entry.newValue = 280;
        entry.unit = QStringLiteral("kPa");
        entry.context = QStringLiteral("test");
        QVERIFY2(db->appendAudit(entry, &error), qPrintable(error));
        QVERIFY2(db->appendAudit(entry, &error), qPrintable(error));
        QCOMPARE(store.auditHeadSeq(&error), std::optional<qint64>(2));
    }
};

QTEST_GUILESS_MAIN(TestTrialProvenanceMigration)
#include "tst_trialprovenancemigration.moc"
