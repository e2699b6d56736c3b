#include "core/storage/SqlDialect.h"

#include <QRegularExpression>
#include <QSqlDriver>

namespace sare::storage::sql {

namespace {

// CREATE TRIGGER name BEFORE op ON table [WHEN condition] BEGIN SELECT RAISE(ABORT, 'message'); END
const QRegularExpression &raiseTrigger()
{
    static const QRegularExpression re(
        QStringLiteral(
            R"(^CREATE TRIGGER (\w+) BEFORE (INSERT|UPDATE|DELETE) ON (\w+)(?: WHEN (.+?))?\s+BEGIN )"
            R"(SELECT RAISE\(ABORT, '((?:[^']|'')*)'\); END$)"),
        QRegularExpression::DotMatchesEverythingOption);
    return re;
}

QString translateExpression(QString text)
{
    static const QRegularExpression isNot(QStringLiteral(R"(\bIS NOT (?!NULL\b))"));
    text.replace(isNot, QStringLiteral("IS DISTINCT FROM "));
    return text;
}

QString translateTypes(QString text)
{
    static const QRegularExpression serial(QStringLiteral(R"(\bINTEGER PRIMARY KEY AUTOINCREMENT\b)"));
    static const QRegularExpression integer(QStringLiteral(R"(\bINTEGER\b)"));
    static const QRegularExpression real(QStringLiteral(R"(\bREAL\b)"));
    text.replace(serial, QStringLiteral("BIGSERIAL PRIMARY KEY"));
    text.replace(integer, QStringLiteral("BIGINT"));
    text.replace(real, QStringLiteral("DOUBLE PRECISION"));
    return text;
}

} // namespace

Dialect dialectOf(const QSqlDatabase &db)
{
    return db.driver() && db.driver()->dbmsType() == QSqlDriver::PostgreSQL ? Dialect::Postgres
                                                                            : Dialect::Sqlite;
}

PostgresTrigger postgresTriggerOf(const QString &sqliteStatement)
{
    const QRegularExpressionMatch m = raiseTrigger().match(sqliteStatement.trimmed());
    if (!m.hasMatch())
        return {};
    const QString op = m.captured(2);
    const QString condition = m.captured(4);
    // A BEFORE row trigger lets the row through by returning it: OLD for a delete.
    const QString row = op == QLatin1String("DELETE") ? QStringLiteral("OLD") : QStringLiteral("NEW");
    const QString raise = QStringLiteral("RAISE EXCEPTION '%1';").arg(m.captured(5));
    const QString body = condition.isEmpty() ? QStringLiteral(" BEGIN %1 END ").arg(raise)
                                             : QStringLiteral(" BEGIN IF %1 THEN %2 END IF; RETURN %3; END ")
                                                   .arg(translateExpression(condition), raise, row);
    return {m.captured(1) + QStringLiteral("_fn"), body};
}

QStringList translate(const QString &sqliteStatement, Dialect dialect)
{
    if (dialect == Dialect::Sqlite)
        return {sqliteStatement};
    const QRegularExpressionMatch m = raiseTrigger().match(sqliteStatement.trimmed());
    if (!m.hasMatch())
        return {translateExpression(translateTypes(sqliteStatement))};
    const PostgresTrigger t = postgresTriggerOf(sqliteStatement);
    return {QStringLiteral("CREATE FUNCTION %1() RETURNS trigger LANGUAGE plpgsql AS $body$%2$body$")
                .arg(t.function, t.body),
            QStringLiteral("CREATE TRIGGER %1 BEFORE %2 ON %3 FOR EACH ROW EXECUTE FUNCTION %4()")
                .arg(m.captured(1), m.captured(2), m.captured(3), t.function)};
}

} // namespace sare::storage::sql
