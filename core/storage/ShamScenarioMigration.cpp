#include "core/storage/ShamScenarioMigration.h"

#include "core/storage/SqlDialect.h"
#include "core/storage/SqlSupport.h"

#include <QSqlQuery>

namespace sare::storage {

namespace {
// The end of the scenario list as schema 3 wrote it, and what it becomes.
const char *const kOldEnd = "'loaded-assisted')";
const char *const kNewEnd = "'loaded-assisted', 'unloaded-sham', 'loaded-sham')";
} // namespace

bool allowShamScenarios(QSqlDatabase &db, QString *error)
{
    QSqlQuery q(db);
    // PostgreSQL names a column's CHECK table_column_check and can replace it in place.
    if (sql::dialectOf(db) == sql::Dialect::Postgres)
        return sql::exec(
            q,
            QStringLiteral("ALTER TABLE scenario_runs DROP CONSTRAINT scenario_runs_scenario_check,"
                           " ADD CONSTRAINT scenario_runs_scenario_check CHECK (scenario IN"
                           " ('unloaded-unassisted', 'loaded-unassisted', 'unloaded-assisted', %1)")
                .arg(QLatin1String(kNewEnd)),
            error);
    if (!sql::exec(q,
                   QStringLiteral("SELECT sql FROM sqlite_master WHERE type = 'table' AND name = "
                                  "'scenario_runs'"),
                   error))
        return false;
    const QString created = q.next() ? q.value(0).toString() : QString();
    if (created.count(QLatin1String(kOldEnd)) != 1) {
        if (error)
            *error = QStringLiteral("schema 9: table scenario_runs: its scenario check is not the one "
                                    "schema 3 made, so it is left unchanged");
        return false;
    }
    QString widened = created;
    widened.replace(QLatin1String(kOldEnd), QLatin1String(kNewEnd));
    if (!sql::exec(q, QStringLiteral("PRAGMA schema_version"), error) || !q.next())
        return false;
    const qint64 schemaVersion = q.value(0).toLongLong();
    if (!sql::exec(q, QStringLiteral("PRAGMA writable_schema = ON"), error))
        return false;
    q.prepare(
        QStringLiteral("UPDATE sqlite_master SET sql = ? WHERE type = 'table' AND name = 'scenario_runs'"));
    q.addBindValue(widened);
    const bool updated = sql::execPrepared(q, error);
    // The new schema_version makes every connection read the edited text again.
    const bool bumped =
        updated && sql::exec(q, QStringLiteral("PRAGMA schema_version = %1").arg(schemaVersion + 1), error);
    QString ignored;
    const bool reset =
        sql::exec(q, QStringLiteral("PRAGMA writable_schema = OFF"), bumped ? error : &ignored);
    if (!(updated && bumped && reset))
        return false;
    if (!sql::exec(q, QStringLiteral("PRAGMA integrity_check"), error))
        return false;
    const QString check = q.next() ? q.value(0).toString() : QString();
    if (check != QLatin1String("ok")) {
        if (error)
            *error = QStringLiteral("schema 9: table scenario_runs: integrity check after the change: %1")
                         .arg(check);
        return false;
    }
    return true;
}

} // namespace sare::storage
