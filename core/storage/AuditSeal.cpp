#include "core/storage/AuditSeal.h"

#include "core/storage/AuditKeyStore.h"
#include "core/storage/AuditTrail.h"
#include "core/storage/SqlDialect.h"
#include "core/storage/SqlSupport.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QSqlQuery>
#include <QUuid>

namespace sare::storage {

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("sare::storage::AuditTrail", text);
}

AuditTrigger trigger(const char *name, const char *body)
{
    return {QString::fromLatin1(name),
            QStringLiteral("CREATE TRIGGER %1 %2").arg(QLatin1String(name), QLatin1String(body))};
}

} // namespace

const std::vector<AuditTrigger> &auditTriggers()
{
    static const std::vector<AuditTrigger> all{
        // Schema 2's, as its migration wrote them (StudioSchema.cpp).
        trigger(
            "audit_trail_no_update",
            "BEFORE UPDATE ON audit_trail BEGIN SELECT RAISE(ABORT, 'the audit trail is append-only'); END"),
        trigger(
            "audit_trail_no_delete",
            "BEFORE DELETE ON audit_trail BEGIN SELECT RAISE(ABORT, 'the audit trail is append-only'); END"),
        // Schema 8's.
        trigger("audit_trail_append_at_head",
                "BEFORE INSERT ON audit_trail WHEN NEW.seq IS NOT (SELECT last_seq + 1 FROM audit_head WHERE "
                "id = 1)"
                " BEGIN SELECT RAISE(ABORT, 'audit entries are appended at the head only'); END"),
        trigger("audit_head_no_delete",
                "BEFORE DELETE ON audit_head BEGIN SELECT RAISE(ABORT, 'the audit trail head is kept'); END"),
        trigger(
            "audit_head_forward_only",
            "BEFORE UPDATE ON audit_head WHEN NEW.id IS NOT OLD.id OR NEW.last_seq IS NOT OLD.last_seq + 1"
            " OR NEW.keyed_from_seq IS NOT OLD.keyed_from_seq"
            " BEGIN SELECT RAISE(ABORT, 'the audit trail head only moves one entry forward'); END"),
        trigger(
            "studio_identity_no_update",
            "BEFORE UPDATE ON studio_identity BEGIN SELECT RAISE(ABORT, 'the database id is fixed'); END"),
        trigger(
            "studio_identity_no_delete",
            "BEFORE DELETE ON studio_identity BEGIN SELECT RAISE(ABORT, 'the database id is fixed'); END")};
    return all;
}

std::optional<QString> readDatabaseId(QSqlDatabase &db, QString *error)
{
    QSqlQuery q(db);
    if (!sql::exec(q, QStringLiteral("SELECT database_id FROM studio_identity WHERE id = 1"), error))
        return std::nullopt;
    if (!q.next()) {
        *error = tr("the database has no id (the studio_identity row was deleted)");
        return std::nullopt;
    }
    return q.value(0).toString();
}

bool sealAuditTrail(QSqlDatabase &db, QString *error)
{
    const QString id = QUuid::createUuid().toString(QUuid::WithoutBraces);
    QSqlQuery q(db);
    q.prepare(QStringLiteral("INSERT INTO studio_identity (id, database_id, created_utc) VALUES (1, ?, ?)"));
    q.addBindValue(id);
    q.addBindValue(QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs));
    if (!sql::execPrepared(q, error))
        return false;
    if (!sql::exec(q,
                   QStringLiteral("SELECT last_seq, last_hash, keyed_from_seq FROM audit_head WHERE id = 1"),
                   error))
        return false;
    if (!q.next()) {
        *error = tr("the audit trail has no head to seal");
        return false;
    }
    const qint64 seq = q.value(0).toLongLong();
    const QString lastHash = q.value(1).toString();
    const qint64 keyedFrom = q.value(2).toLongLong();
    q.finish();
    const std::optional<QByteArray> key = createAuditKey(id, error);
    if (!key)
        return false;
    q.prepare(QStringLiteral("UPDATE audit_head SET head_mac = ? WHERE id = 1"));
    q.addBindValue(auditHeadMac(*key, id, seq, lastHash, keyedFrom));
    if (!sql::execPrepared(q, error))
        return false;
    // After the seal: the head's own trigger would refuse an update that does not move it forward.
    for (const AuditTrigger &t : auditTriggers()) {
        if (t.name.startsWith(QLatin1String("audit_trail_no_")))
            continue;
        for (const QString &statement : sql::translate(t.sql, sql::dialectOf(db)))
            if (!sql::exec(q, statement, error))
                return false;
    }
    return true;
}

} // namespace sare::storage
