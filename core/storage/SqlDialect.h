#pragma once
// The two SQL engines the studio database runs on (docs/architecture.md, "Studio database on
// PostgreSQL"): SQLite, the embedded default, and a PostgreSQL server through Qt's QPSQL driver.
// The schema is written once, in SQLite's words (StudioSchema.cpp); each statement is carried
// over to PostgreSQL here, mechanically, so the two can never drift apart:
//   INTEGER PRIMARY KEY AUTOINCREMENT -> BIGSERIAL PRIMARY KEY, INTEGER -> BIGINT,
//   REAL -> DOUBLE PRECISION (PostgreSQL's REAL is 4 bytes), a IS NOT b -> IS DISTINCT FROM,
//   and a "BEFORE op ON t [WHEN c] BEGIN SELECT RAISE(ABORT, 'm'); END" trigger -> a PL/pgSQL
//   function that raises 'm' when c holds (c may hold a sub-query, which a WHEN may not) and a
//   FOR EACH ROW trigger that runs it.

#include <QSqlDatabase>
#include <QString>
#include <QStringList>

namespace sare::storage::sql {

enum class Dialect { Sqlite, Postgres };

Dialect dialectOf(const QSqlDatabase &db);

// The statements that do on `dialect` what `sqliteStatement` does on SQLite (one, or two for a
// trigger: its function, then the trigger).
QStringList translate(const QString &sqliteStatement, Dialect dialect);

// A trigger as PostgreSQL keeps it: the name of its function and that function's body
// (pg_proc.prosrc), so the audit verifier can check a trigger against its definition.
struct PostgresTrigger {
    QString function;
    QString body;
};
// Empty function for a statement that is not a RAISE trigger.
PostgresTrigger postgresTriggerOf(const QString &sqliteStatement);

} // namespace sare::storage::sql
