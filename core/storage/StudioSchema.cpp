#include "core/storage/StudioSchema.h"

#include "core/storage/AuditSeal.h"
#include "core/storage/MultiSiteMigration.h"
#include "core/storage/ShamScenarioMigration.h"
#include "core/storage/SqlDialect.h"
#include "core/storage/SqlSupport.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QSqlQuery>

namespace sare::storage {

namespace {

QList<SchemaMigration> buildMigrations()
{
    QList<SchemaMigration> list;
    list.append(SchemaMigration{
        1,
        QStringLiteral("workers and their fittings"),
        {QStringLiteral("CREATE TABLE workers ("
                        " id INTEGER PRIMARY KEY AUTOINCREMENT,"
                        " code TEXT NOT NULL UNIQUE CHECK (length(trim(code)) > 0),"
                        " height_m REAL NOT NULL CHECK (height_m > 0),"
                        " mass_kg REAL NOT NULL CHECK (mass_kg > 0),"
                        " created_utc TEXT NOT NULL,"
                        " notes TEXT NOT NULL DEFAULT '')"),
         QStringLiteral(
             "CREATE TABLE fittings ("
             " id INTEGER PRIMARY KEY AUTOINCREMENT,"
             " worker_id INTEGER NOT NULL REFERENCES workers(id) ON DELETE RESTRICT,"
             " when_utc TEXT NOT NULL,"
             " operator_name TEXT NOT NULL,"
             " baseline_mean_kpa REAL NOT NULL, baseline_sd_kpa REAL NOT NULL,"
             " flexed_min_kpa REAL NOT NULL, max_strain_pct REAL NOT NULL,"
             " cubic0 REAL NOT NULL, cubic1 REAL NOT NULL, cubic2 REAL NOT NULL, cubic3 REAL NOT NULL,"
             " cubic_centre_kpa REAL NOT NULL, cubic_scale_kpa REAL NOT NULL,"
             " calibration_min_kpa REAL NOT NULL, calibration_max_kpa REAL NOT NULL,"
             " r_squared REAL NOT NULL, sample_count INTEGER NOT NULL,"
             " suggested_json TEXT NOT NULL DEFAULT '{}')"),
         QStringLiteral("CREATE INDEX fittings_by_worker ON fittings(worker_id, when_utc)")}});
    list.append(SchemaMigration{
        2,
        QStringLiteral("parameter sets and the chained audit trail"),
        {QStringLiteral("CREATE TABLE parameter_sets ("
                        " id INTEGER PRIMARY KEY AUTOINCREMENT,"
                        " worker_id INTEGER REFERENCES workers(id) ON DELETE RESTRICT,"
                        " name TEXT NOT NULL CHECK (length(trim(name)) > 0),"
                        " saved_utc TEXT NOT NULL,"
                        " saved_by TEXT NOT NULL,"
                        " schema_version INTEGER NOT NULL,"
                        " json TEXT NOT NULL)"),
         QStringLiteral("CREATE INDEX parameter_sets_by_worker ON parameter_sets(worker_id, saved_utc)"),
         // seq counts from 1 without gaps, so a deleted row leaves a hole the check can name.
         QStringLiteral("CREATE TABLE audit_trail ("
                        " seq INTEGER PRIMARY KEY,"
                        " when_utc TEXT NOT NULL,"
                        " who TEXT NOT NULL,"
                        " role TEXT NOT NULL,"
                        " parameter_key TEXT NOT NULL,"
                        " old_value REAL NOT NULL,"
                        " new_value REAL NOT NULL,"
                        " unit TEXT NOT NULL,"
                        " context TEXT NOT NULL,"
                        " previous_hash TEXT NOT NULL,"
                        " hash TEXT NOT NULL)"),
         // The chain's head, so deleting the newest rows is detected too.
         QStringLiteral("CREATE TABLE audit_head ("
                        " id INTEGER PRIMARY KEY CHECK (id = 1),"
                        " last_seq INTEGER NOT NULL, last_hash TEXT NOT NULL)"),
         QStringLiteral("CREATE TRIGGER audit_trail_no_update BEFORE UPDATE ON audit_trail"
                        " BEGIN SELECT RAISE(ABORT, 'the audit trail is append-only'); END"),
         QStringLiteral("CREATE TRIGGER audit_trail_no_delete BEFORE DELETE ON audit_trail"
                        " BEGIN SELECT RAISE(ABORT, 'the audit trail is append-only'); END")}});
    // Trials (issue 11, docs/trials.md): a session of one or more subjects' trials,
    // each trial's scenario runs, the files they wrote and the session's results.
    // Rows are written as things happen, one short transaction each, so a crash
    // leaves the last state that was true ('running' rows of a dead process).
    list.append(SchemaMigration{
        3,
        QStringLiteral("trial sessions, trials, scenario runs, files and results"),
        {QStringLiteral("CREATE TABLE sessions ("
                        " id INTEGER PRIMARY KEY AUTOINCREMENT,"
                        " started_utc TEXT NOT NULL,"
                        " operator_name TEXT NOT NULL,"
                        " kind TEXT NOT NULL CHECK (kind IN ('simulated', 'hardware')),"
                        " protocol_name TEXT NOT NULL,"
                        " protocol_json TEXT NOT NULL,"
                        " subjects TEXT NOT NULL,"
                        " seed INTEGER NOT NULL DEFAULT 1,"
                        " skip_relaxation INTEGER NOT NULL DEFAULT 0 CHECK (skip_relaxation IN (0, 1)),"
                        " out_dir TEXT NOT NULL,"
                        " notes TEXT NOT NULL DEFAULT '')"),
         QStringLiteral("CREATE TABLE trials ("
                        " id INTEGER PRIMARY KEY AUTOINCREMENT,"
                        " session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE RESTRICT,"
                        " worker_id INTEGER REFERENCES workers(id) ON DELETE RESTRICT,"
                        " subject TEXT NOT NULL CHECK (length(trim(subject)) > 0),"
                        " subject_number INTEGER NOT NULL CHECK (subject_number >= 1),"
                        " scenario_order TEXT NOT NULL,"
                        " state TEXT NOT NULL"
                        "  CHECK (state IN ('running', 'complete', 'interrupted', 'aborted')),"
                        " owner_pid INTEGER NOT NULL DEFAULT 0,"
                        " owner_host TEXT NOT NULL DEFAULT '',"
                        " started_utc TEXT NOT NULL,"
                        " ended_utc TEXT,"
                        " note TEXT NOT NULL DEFAULT '')"),
         QStringLiteral("CREATE INDEX trials_by_session ON trials(session_id, id)"),
         QStringLiteral("CREATE TABLE scenario_runs ("
                        " id INTEGER PRIMARY KEY AUTOINCREMENT,"
                        " trial_id INTEGER NOT NULL REFERENCES trials(id) ON DELETE RESTRICT,"
                        " position INTEGER NOT NULL CHECK (position >= 0),"
                        " scenario TEXT NOT NULL CHECK (scenario IN ('unloaded-unassisted',"
                        "  'loaded-unassisted', 'unloaded-assisted', 'loaded-assisted')),"
                        " attempt INTEGER NOT NULL CHECK (attempt >= 1),"
                        " recording TEXT NOT NULL,"
                        " state TEXT NOT NULL"
                        "  CHECK (state IN ('running', 'done', 'repeated', 'invalid', 'interrupted')),"
                        " started_utc TEXT NOT NULL,"
                        " ended_utc TEXT,"
                        " valid_lifts INTEGER NOT NULL DEFAULT 0,"
                        " lifts_json TEXT NOT NULL DEFAULT '[]',"
                        " note TEXT NOT NULL DEFAULT '')"),
         QStringLiteral("CREATE INDEX scenario_runs_by_trial ON scenario_runs(trial_id, id)"),
         // size and sha256 stay NULL while the file is being written.
         QStringLiteral("CREATE TABLE files ("
                        " id INTEGER PRIMARY KEY AUTOINCREMENT,"
                        " trial_id INTEGER NOT NULL REFERENCES trials(id) ON DELETE RESTRICT,"
                        " scenario_run_id INTEGER REFERENCES scenario_runs(id) ON DELETE RESTRICT,"
                        " path TEXT NOT NULL CHECK (length(path) > 0),"
                        " kind TEXT NOT NULL CHECK (kind IN ('edf', 'labchart', 'csv', 'frame-log')),"
                        " size_bytes INTEGER CHECK (size_bytes IS NULL OR size_bytes >= 0),"
                        " sha256 TEXT CHECK (sha256 IS NULL OR length(sha256) = 64),"
                        " registered_utc TEXT NOT NULL)"),
         QStringLiteral("CREATE INDEX files_by_trial ON files(trial_id, id)"),
         QStringLiteral("CREATE TABLE results ("
                        " id INTEGER PRIMARY KEY AUTOINCREMENT,"
                        " session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE RESTRICT,"
                        " computed_utc TEXT NOT NULL,"
                        " format_version INTEGER NOT NULL,"
                        " json TEXT NOT NULL,"
                        " subjects INTEGER NOT NULL CHECK (subjects >= 0),"
                        " peak_loaded REAL, peak_unloaded REAL, iemg_loaded REAL, iemg_unloaded REAL)"),
         QStringLiteral("CREATE INDEX results_by_session ON results(session_id, id)")}});
    // External EMG (issue 11, docs/trials.md): the lab amplifier's file attached to a scenario
    // run, its channel and the alignment; rows are only added, the newest of a run counts.
    list.append(SchemaMigration{
        4,
        QStringLiteral("external EMG files attached to scenario runs"),
        {QStringLiteral("CREATE TABLE emg_attachments ("
                        " id INTEGER PRIMARY KEY AUTOINCREMENT,"
                        " scenario_run_id INTEGER NOT NULL REFERENCES scenario_runs(id) ON DELETE RESTRICT,"
                        " file_id INTEGER NOT NULL REFERENCES files(id) ON DELETE RESTRICT,"
                        " channel TEXT NOT NULL CHECK (length(trim(channel)) > 0),"
                        " offset_s REAL NOT NULL,"
                        " alignment TEXT NOT NULL"
                        "  CHECK (alignment = 'offset' OR alignment LIKE 'annotation:_%'),"
                        " operator_name TEXT NOT NULL,"
                        " attached_utc TEXT NOT NULL)"),
         QStringLiteral("CREATE INDEX emg_attachments_by_run ON emg_attachments(scenario_run_id, id)")}});
    // What each suit recording was made with (issue 17, docs/trials.md), as its EDF+ header says:
    // sensor height h and length L, who measured them, and the strain calibration. On the file's
    // row, not the trial's: a recording is always made by one suit session, whose options fix
    // all of these, while a trial resumed after a crash continues on another session (another
    // process, maybe another fitting or none), so one trial can hold recordings made with two
    // geometries. NULL is "not known" (the lab's files, rows from before v5), never 0.
    list.append(SchemaMigration{
        5,
        QStringLiteral("sensor geometry and strain calibration of each recording"),
        {QStringLiteral("ALTER TABLE files ADD COLUMN sensor_height_mm REAL"
                        " CHECK (sensor_height_mm IS NULL OR sensor_height_mm > 0)"),
         QStringLiteral("ALTER TABLE files ADD COLUMN sensor_length_mm REAL"
                        " CHECK (sensor_length_mm IS NULL OR sensor_length_mm > 0)"),
         QStringLiteral("ALTER TABLE files ADD COLUMN geometry_source TEXT"
                        " CHECK (geometry_source IS NULL OR length(trim(geometry_source)) > 0)"),
         QStringLiteral("ALTER TABLE files ADD COLUMN strain_model TEXT"
                        " CHECK (strain_model IS NULL OR length(trim(strain_model)) > 0)"),
         QStringLiteral("ALTER TABLE files ADD COLUMN strain_baseline_kpa REAL"),
         QStringLiteral("ALTER TABLE files ADD COLUMN strain_sensitivity_kpa_per_pct REAL"
                        " CHECK (strain_sensitivity_kpa_per_pct IS NULL OR"
                        " strain_sensitivity_kpa_per_pct > 0)")}});
    // One thread from worker to report (issue 18, docs/trials.md): which stored parameter set a
    // trial ran with and the audit trail's head seq when it started, so the values the controller
    // held are named by the hash chain (a row edited later breaks the chain before that seq), and
    // who ran it. NULL: not known (an anonymous subject, rows from before v6).
    list.append(SchemaMigration{
        6,
        QStringLiteral("the parameter set, audit trail head and operator of each trial"),
        {QStringLiteral("ALTER TABLE trials ADD COLUMN parameter_set_id INTEGER"
                        " REFERENCES parameter_sets(id) ON DELETE RESTRICT"),
         QStringLiteral("ALTER TABLE trials ADD COLUMN audit_seq INTEGER"
                        " CHECK (audit_seq IS NULL OR audit_seq >= 0)"),
         QStringLiteral("ALTER TABLE trials ADD COLUMN operator_name TEXT"
                        " CHECK (operator_name IS NULL OR length(trim(operator_name)) > 0)")}});
    // Fault history (issue 18, docs/architecture.md "Fault history"): each suit session the
    // studio opened and every fault it raised, kept across reconnects and restarts, with who
    // acknowledged it. Only added; a fault row changes once, when it is acknowledged.
    list.append(SchemaMigration{
        7,
        QStringLiteral("suit sessions and the faults they raised"),
        {QStringLiteral("CREATE TABLE suit_sessions ("
                        " id INTEGER PRIMARY KEY AUTOINCREMENT,"
                        " connection TEXT NOT NULL CHECK (length(trim(connection)) > 0),"
                        " operator_name TEXT NOT NULL,"
                        " host TEXT NOT NULL DEFAULT '',"
                        " pid INTEGER NOT NULL DEFAULT 0,"
                        " opened_utc TEXT NOT NULL,"
                        " closed_utc TEXT)"),
         QStringLiteral("CREATE TABLE faults ("
                        " id INTEGER PRIMARY KEY AUTOINCREMENT,"
                        " suit_session_id INTEGER NOT NULL REFERENCES suit_sessions(id) ON DELETE RESTRICT,"
                        " when_utc TEXT NOT NULL,"
                        " session_time_s REAL NOT NULL,"
                        " code TEXT NOT NULL CHECK (length(trim(code)) > 0),"
                        " description TEXT NOT NULL,"
                        " value REAL NOT NULL,"
                        " limit_value REAL NOT NULL,"
                        " acknowledged_utc TEXT,"
                        " acknowledged_by TEXT,"
                        " CHECK ((acknowledged_utc IS NULL) = (acknowledged_by IS NULL)))"),
         QStringLiteral("CREATE INDEX faults_by_session ON faults(suit_session_id, id)"),
         QStringLiteral("CREATE TRIGGER faults_no_delete BEFORE DELETE ON faults"
                        " BEGIN SELECT RAISE(ABORT, 'the fault history is append-only'); END"),
         // The one change allowed: an unacknowledged row gains its acknowledgement, nothing else.
         QStringLiteral(
             "CREATE TRIGGER faults_acknowledge_only BEFORE UPDATE ON faults"
             " WHEN OLD.acknowledged_utc IS NOT NULL OR NEW.id IS NOT OLD.id"
             " OR NEW.suit_session_id IS NOT OLD.suit_session_id OR NEW.when_utc IS NOT OLD.when_utc"
             " OR NEW.session_time_s IS NOT OLD.session_time_s OR NEW.code IS NOT OLD.code"
             " OR NEW.description IS NOT OLD.description OR NEW.value IS NOT OLD.value"
             " OR NEW.limit_value IS NOT OLD.limit_value"
             " BEGIN SELECT RAISE(ABORT, 'a stored fault changes only by being acknowledged once'); END")}});
    // The keyed audit trail (issue 23, docs/architecture.md "Audit trail"): the database's random
    // id names its MAC key file outside the database; the head exists from creation (seq 0) and
    // carries its own MAC; a v7 database's rows keep their SHA-256 chain and keyed MACs start
    // after its last one (keyed_from_seq), so no existing row is re-signed. sealAuditTrail makes
    // the key, seals the head and adds the triggers that keep the head and the id in place.
    list.append(SchemaMigration{
        8,
        QStringLiteral("keyed audit trail: database id, head MAC, append-only head"),
        {QStringLiteral("CREATE TABLE studio_identity ("
                        " id INTEGER PRIMARY KEY CHECK (id = 1),"
                        " database_id TEXT NOT NULL,"
                        " created_utc TEXT NOT NULL)"),
         QStringLiteral("ALTER TABLE audit_head ADD COLUMN keyed_from_seq INTEGER NOT NULL DEFAULT 1"),
         QStringLiteral("ALTER TABLE audit_head ADD COLUMN head_mac TEXT NOT NULL DEFAULT ''"),
         QStringLiteral("INSERT INTO audit_head (id, last_seq, last_hash)"
                        " SELECT 1, 0, '' WHERE NOT EXISTS (SELECT 1 FROM audit_head)"),
         QStringLiteral("UPDATE audit_head SET keyed_from_seq = last_seq + 1")}});
    // The sham scenarios (issue 19, docs/trials.md "Sham scenarios"): allowShamScenarios widens
    // scenario_runs' check; no statement here.
    list.append(SchemaMigration{9, QStringLiteral("sham scenario runs"), {}});
    list.append(multiSiteMigration());
    return list;
}

bool hasSchemaTable(QSqlDatabase &db, bool *has, QString *error)
{
    QSqlQuery q(db);
    if (!sql::exec(q,
                   sql::dialectOf(db) == sql::Dialect::Postgres
                       ? QStringLiteral("SELECT count(*) FROM information_schema.tables WHERE table_schema = "
                                        "current_schema() AND table_name = 'schema_version'")
                       : QStringLiteral("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = "
                                        "'schema_version'"),
                   error))
        return false;
    *has = q.next() && q.value(0).toInt() > 0;
    return true;
}

std::optional<int> versionInTransaction(QSqlDatabase &db, QString *error)
{
    bool has = false;
    if (!hasSchemaTable(db, &has, error))
        return std::nullopt;
    if (!has)
        return 0;
    QSqlQuery q(db);
    if (!sql::exec(q, QStringLiteral("SELECT coalesce(max(version), 0) FROM schema_version"), error))
        return std::nullopt;
    return q.next() ? q.value(0).toInt() : 0;
}

} // namespace

const QList<SchemaMigration> &studioMigrations()
{
    static const QList<SchemaMigration> migrations = buildMigrations();
    return migrations;
}

int latestStudioSchemaVersion()
{
    return studioMigrations().constLast().version;
}

std::optional<int> readStudioSchemaVersion(QSqlDatabase &db, QString *error)
{
    return versionInTransaction(db, error);
}

bool migrateStudioSchema(QSqlDatabase &db, int targetVersion, QString *error)
{
    sql::ImmediateTransaction transaction(db);
    if (!transaction.begin(error))
        return false;
    const std::optional<int> current = versionInTransaction(db, error);
    if (!current)
        return false;
    if (*current > targetVersion) {
        if (error)
            *error = QCoreApplication::translate(
                         "sare::storage::StudioDatabase",
                         "the database has schema version %1, newer than the %2 this program knows; it was "
                         "written by a newer SARE Studio and is left untouched")
                         .arg(*current)
                         .arg(targetVersion);
        return false;
    }
    if (*current == targetVersion)
        return transaction.commit(error);
    QSqlQuery q(db);
    const sql::Dialect dialect = sql::dialectOf(db);
    const auto run = [&](const QString &statement) {
        for (const QString &s : sql::translate(statement, dialect))
            if (!sql::exec(q, s, error))
                return false;
        return true;
    };
    if (*current == 0 && !run(QStringLiteral("CREATE TABLE IF NOT EXISTS schema_version ("
                                             " version INTEGER PRIMARY KEY, applied_utc TEXT NOT NULL,"
                                             " description TEXT NOT NULL)")))
        return false;
    for (const SchemaMigration &m : studioMigrations()) {
        if (m.version <= *current || m.version > targetVersion)
            continue;
        for (const QString &statement : m.statements)
            if (!run(statement))
                return false;
        // What SQL alone cannot do, in the same transaction: schema 8's key file and sealed head.
        if (m.version == 8 && !sealAuditTrail(db, error))
            return false;
        if (m.version == 9 && !allowShamScenarios(db, error))
            return false;
        q.prepare(QStringLiteral("INSERT INTO schema_version (version, applied_utc, description) "
                                 "VALUES (?, ?, ?)"));
        q.addBindValue(m.version);
        q.addBindValue(QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs));
        q.addBindValue(m.description);
        if (!sql::execPrepared(q, error))
            return false;
    }
    return transaction.commit(error);
}

} // namespace sare::storage
