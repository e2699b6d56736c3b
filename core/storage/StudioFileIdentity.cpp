#include "core/storage/StudioFileIdentity.h"

#include "core/storage/SqlDialect.h"
#include "core/storage/SqlSupport.h"

#include <QCoreApplication>
#include <QSqlQuery>

namespace sare::storage {

namespace {

std::optional<qint64> singleNumber(QSqlDatabase &db, const QString &statement, QString *error)
{
    QSqlQuery q(db);
    if (!sql::exec(q, statement, error))
        return std::nullopt;
    return q.next() ? q.value(0).toLongLong() : 0;
}

// The table schema_version as migrateStudioSchema creates it: these three columns, and the
// row of the first migration (written in the same transaction as the table).
bool hasStudioSchemaTable(QSqlDatabase &db, QString *error)
{
    QSqlQuery q(db);
    if (!sql::exec(q, QStringLiteral("SELECT name, type, pk FROM pragma_table_info('schema_version')"),
                   error))
        return false;
    QStringList columns;
    bool versionIsKey = false;
    while (q.next()) {
        columns << q.value(0).toString();
        if (q.value(0).toString() == QLatin1String("version"))
            versionIsKey =
                q.value(1).toString().compare(QLatin1String("INTEGER"), Qt::CaseInsensitive) == 0 &&
                q.value(2).toInt() == 1;
    }
    if (columns != QStringList{QStringLiteral("version"), QStringLiteral("applied_utc"),
                               QStringLiteral("description")} ||
        !versionIsKey)
        return false;
    return singleNumber(db, QStringLiteral("SELECT count(*) FROM schema_version WHERE version = 1"), error)
               .value_or(0) == 1;
}

// A server database has no application_id: its tables say what it is. Empty, or this program's
// schema_version table with its first migration, or another program's.
std::optional<StudioFileIdentity> identifyServerDatabase(QSqlDatabase &db, QString *error)
{
    StudioFileIdentity id;
    QSqlQuery q(db);
    if (!sql::exec(q,
                   QStringLiteral("SELECT table_name FROM information_schema.tables WHERE table_schema = "
                                  "current_schema() ORDER BY table_name"),
                   error))
        return std::nullopt;
    while (q.next())
        id.tables << q.value(0).toString();
    if (id.tables.isEmpty()) {
        id.kind = StudioFileKind::Empty;
    } else if (id.tables.contains(QStringLiteral("schema_version"))) {
        const std::optional<qint64> first =
            singleNumber(db, QStringLiteral("SELECT count(*) FROM schema_version WHERE version = 1"), error);
        id.kind = first.value_or(0) == 1 ? StudioFileKind::Studio : StudioFileKind::Foreign;
    }
    return id;
}

} // namespace

std::optional<StudioFileIdentity> identifyStudioFile(QSqlDatabase &db, QString *error)
{
    if (sql::dialectOf(db) == sql::Dialect::Postgres)
        return identifyServerDatabase(db, error);
    StudioFileIdentity id;
    // The first statement is where SQLite reads the header: "file is not a database" shows here.
    const std::optional<qint64> applicationId =
        singleNumber(db, QStringLiteral("PRAGMA application_id"), error);
    const std::optional<qint64> userVersion = singleNumber(db, QStringLiteral("PRAGMA user_version"), error);
    const std::optional<qint64> objects =
        singleNumber(db, QStringLiteral("SELECT count(*) FROM sqlite_master"), error);
    if (!applicationId || !userVersion || !objects)
        return std::nullopt;
    id.applicationId = *applicationId;
    QSqlQuery q(db);
    if (!sql::exec(q,
                   QStringLiteral("SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE "
                                  "'sqlite\\_%' ESCAPE '\\' ORDER BY name"),
                   error))
        return std::nullopt;
    while (q.next())
        id.tables << q.value(0).toString();
    if (id.applicationId == studioApplicationId) {
        id.kind = StudioFileKind::Studio;
    } else if (id.applicationId == 0 && *userVersion == 0 && *objects == 0) {
        id.kind = StudioFileKind::Empty;
    } else if (id.applicationId == 0 && id.tables.contains(QStringLiteral("schema_version"))) {
        QString why;
        id.kind = hasStudioSchemaTable(db, &why) ? StudioFileKind::EarlierStudio : StudioFileKind::Foreign;
    }
    return id;
}

QString foreignDatabaseMessage(const QString &path, const StudioFileIdentity &identity)
{
    if (identity.applicationId == 0 && path.startsWith(QLatin1String("postgresql://")))
        return QCoreApplication::translate("sare::storage::StudioDatabase",
                                           "the PostgreSQL database %1 holds another program's tables (%2); "
                                           "SARE Studio will not change it: give it a database of its own")
            .arg(path, identity.tables.join(QStringLiteral(", ")));
    return QCoreApplication::translate("sare::storage::StudioDatabase",
                                       "%1 is an SQLite database of another program (application_id %2, "
                                       "tables: %3); SARE Studio will not change it")
        .arg(path,
             identity.applicationId == 0
                 ? QStringLiteral("0")
                 : QStringLiteral("0x%1").arg(quint32(identity.applicationId), 8, 16, QLatin1Char('0')),
             identity.tables.isEmpty() ? QStringLiteral("none") : identity.tables.join(QStringLiteral(", ")));
}

bool markAsStudioDatabase(QSqlDatabase &db, QString *error)
{
    if (sql::dialectOf(db) == sql::Dialect::Postgres)
        return true; // no application_id: the schema_version table is the mark
    QSqlQuery q(db);
    return sql::exec(q, QStringLiteral("PRAGMA application_id = %1").arg(studioApplicationId), error);
}

} // namespace sare::storage
