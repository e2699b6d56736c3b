#include "core/storage/MultiSiteMigration.h"

namespace sare::storage {

// Multi-site studies (issue 22, docs/architecture.md "Multi-site studies"): on the study's server,
// the studies and their file stores, the sites that push (each a laptop's database, named by its
// database id, with the key that verifies its audit chain), each site's chain as it arrived, and
// a log of pushes; every pushed row carries its global id (uid: the site database's id and the
// row's id there) and its site. A site's own rows have neither (NULL): they are that database's.
SchemaMigration multiSiteMigration()
{
    SchemaMigration m{
        10, QStringLiteral("multi-site studies: studies, sites, their audit chains, pushed rows"), {}};
    m.statements << QStringLiteral("CREATE TABLE studies ("
                                   " id INTEGER PRIMARY KEY AUTOINCREMENT,"
                                   " name TEXT NOT NULL UNIQUE CHECK (length(trim(name)) > 0),"
                                   " file_store TEXT NOT NULL CHECK (length(trim(file_store)) > 0),"
                                   " created_utc TEXT NOT NULL,"
                                   " created_by TEXT NOT NULL)")
                 << QStringLiteral("CREATE TABLE sites ("
                                   " id INTEGER PRIMARY KEY AUTOINCREMENT,"
                                   " name TEXT NOT NULL UNIQUE CHECK (length(trim(name)) > 0),"
                                   " database_id TEXT NOT NULL UNIQUE CHECK (length(database_id) = 36),"
                                   " audit_key TEXT NOT NULL CHECK (length(audit_key) = 64),"
                                   " first_push_utc TEXT NOT NULL)")
                 << QStringLiteral("CREATE TABLE site_audit_trail ("
                                   " site_id INTEGER NOT NULL REFERENCES sites(id) ON DELETE RESTRICT,"
                                   " seq INTEGER NOT NULL CHECK (seq >= 1),"
                                   " when_utc TEXT NOT NULL,"
                                   " who TEXT NOT NULL,"
                                   " role TEXT NOT NULL,"
                                   " parameter_key TEXT NOT NULL,"
                                   " old_value REAL NOT NULL,"
                                   " new_value REAL NOT NULL,"
                                   " unit TEXT NOT NULL,"
                                   " context TEXT NOT NULL,"
                                   " previous_hash TEXT NOT NULL,"
                                   " hash TEXT NOT NULL,"
                                   " PRIMARY KEY (site_id, seq))")
                 << QStringLiteral("CREATE TABLE site_audit_heads ("
                                   " site_id INTEGER PRIMARY KEY REFERENCES sites(id) ON DELETE RESTRICT,"
                                   " last_seq INTEGER NOT NULL CHECK (last_seq >= 0),"
                                   " last_hash TEXT NOT NULL,"
                                   " keyed_from_seq INTEGER NOT NULL,"
                                   " head_mac TEXT NOT NULL,"
                                   " pushed_utc TEXT NOT NULL)")
                 << QStringLiteral(
                        "CREATE TRIGGER site_audit_trail_no_update BEFORE UPDATE ON site_audit_trail"
                        " BEGIN SELECT RAISE(ABORT, 'a site''s audit trail is append-only'); END")
                 << QStringLiteral(
                        "CREATE TRIGGER site_audit_trail_no_delete BEFORE DELETE ON site_audit_trail"
                        " BEGIN SELECT RAISE(ABORT, 'a site''s audit trail is append-only'); END")
                 << QStringLiteral("CREATE TABLE pushes ("
                                   " id INTEGER PRIMARY KEY AUTOINCREMENT,"
                                   " site_id INTEGER NOT NULL REFERENCES sites(id) ON DELETE RESTRICT,"
                                   " study_id INTEGER NOT NULL REFERENCES studies(id) ON DELETE RESTRICT,"
                                   " started_utc TEXT NOT NULL,"
                                   " finished_utc TEXT,"
                                   " sessions INTEGER NOT NULL DEFAULT 0,"
                                   " files INTEGER NOT NULL DEFAULT 0,"
                                   " bytes INTEGER NOT NULL DEFAULT 0,"
                                   " audit_entries INTEGER NOT NULL DEFAULT 0,"
                                   " program TEXT NOT NULL)");
    for (const char *table : {"workers", "fittings", "parameter_sets", "sessions", "trials", "scenario_runs",
                              "files", "results", "emg_attachments"}) {
        const QString t = QString::fromLatin1(table);
        m.statements
            << QStringLiteral("ALTER TABLE %1 ADD COLUMN uid TEXT").arg(t)
            << QStringLiteral("ALTER TABLE %1 ADD COLUMN site_id INTEGER REFERENCES sites(id)").arg(t)
            << QStringLiteral("CREATE UNIQUE INDEX %1_by_uid ON %1(uid)").arg(t);
    }
    m.statements << QStringLiteral("ALTER TABLE sessions ADD COLUMN study_id INTEGER REFERENCES studies(id)")
                 << QStringLiteral("CREATE INDEX sessions_by_study ON sessions(study_id, site_id)");
    return m;
}

} // namespace sare::storage
