#include "core/trialdb/LiftExclusion.h"

#include "core/storage/StudioDatabase.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlError>
#include <QSqlQuery>

namespace sare::trialdb {

namespace {
QString trEx(const char *text)
{
    return QCoreApplication::translate("sare::trialdb::LiftExclusion", text);
}
bool fail(QString *error, const QString &why)
{
    if (error)
        *error = why;
    return false;
}
} // namespace

bool excludeStoredLift(storage::StudioDatabase &database, const LiftExclusion &x, QString *error)
{
    if (x.reason.trimmed().isEmpty())
        return fail(error, trEx("a lift is excluded only with a reason"));
    if (x.who.trimmed().isEmpty())
        return fail(error, trEx("a lift is excluded only by a named operator"));
    QSqlDatabase db = database.connection();
    QSqlQuery read(db);
    read.prepare(QStringLiteral("SELECT lifts_json, note FROM scenario_runs WHERE id = ?"));
    read.addBindValue(x.runId);
    if (!read.exec())
        return fail(error, read.lastError().text());
    if (!read.next())
        return fail(error, trEx("there is no scenario run %1").arg(x.runId));
    // The stored entries as they are, so keys this program does not know survive the change.
    QJsonArray lifts = QJsonDocument::fromJson(read.value(0).toString().toUtf8()).array();
    QString note = read.value(1).toString();
    read.finish();
    int valid = 0;
    bool found = false;
    const QString when = x.whenUtc.toUTC().toString(Qt::ISODate);
    for (qsizetype i = 0; i < lifts.size(); ++i) {
        QJsonObject o = lifts[i].toObject();
        if (o.value(QStringLiteral("index")).toInt() == x.lift) {
            found = true;
            if (!o.value(QStringLiteral("valid")).toBool(true))
                return fail(error, trEx("lift %1 is already excluded (%2)")
                                       .arg(x.lift)
                                       .arg(o.value(QStringLiteral("invalid_reason")).toString()));
            o[QStringLiteral("valid")] = false;
            o[QStringLiteral("invalid_reason")] = x.reason.trimmed();
            o[QStringLiteral("excluded_by")] = x.who.trimmed();
            o[QStringLiteral("excluded_utc")] = when;
            lifts[i] = o;
        }
        if (lifts[i].toObject().value(QStringLiteral("valid")).toBool(true))
            ++valid;
    }
    if (!found)
        return fail(error, trEx("scenario run %1 has no lift %2").arg(x.runId).arg(x.lift));
    const QString line =
        trEx("lift %1 excluded by %2 at %3: %4").arg(x.lift).arg(x.who.trimmed(), when, x.reason.trimmed());
    note = note.isEmpty() ? line : note + QLatin1Char('\n') + line;
    QSqlQuery write(db);
    write.prepare(
        QStringLiteral("UPDATE scenario_runs SET lifts_json = ?, valid_lifts = ?, note = ? WHERE id = ?"));
    write.addBindValue(QString::fromUtf8(QJsonDocument(lifts).toJson(QJsonDocument::Compact)));
    write.addBindValue(valid);
    write.addBindValue(note);
    write.addBindValue(x.runId);
    if (!write.exec())
        return fail(error, trEx("studio database: %1").arg(write.lastError().text()));
    return true;
}

} // namespace sare::trialdb
