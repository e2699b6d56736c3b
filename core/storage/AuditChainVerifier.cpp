// verifyAuditChain and verifyAuditChainAgainst (AuditTrail.h): the structure first (schema,
// tables, triggers, head row, key), then every row in seq order, then the head against the
// last row and its own MAC; the first fault found is the one named.
#include "core/storage/AuditChainVerifier.h"

#include "core/storage/AuditKeyStore.h"
#include "core/storage/AuditSeal.h"
#include "core/storage/SqlDialect.h"
#include "core/storage/SqlSupport.h"
#include "core/storage/StudioSchema.h"

#include <QCoreApplication>
#include <QSqlQuery>

namespace sare::storage {

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("sare::storage::AuditTrail", text);
}

constexpr int kKeyedSchemaVersion = 8;

struct Verification {
    AuditChainCheck check;
    bool failed = false;
    // A dropped or replaced trigger breaks the chain, but the rows are still checked, so an edit
    // it let through is named first.
    QString triggerProblem;

    void fail(qint64 seq, const QString &message, bool verifiable = true)
    {
        if (failed)
            return;
        failed = true;
        check.intact = false;
        check.verifiable = verifiable;
        check.firstBadSeq = seq;
        check.message = message;
    }
};

// On PostgreSQL a trigger is a pg_trigger row and its PL/pgSQL function (SqlDialect.h): it stands
// for its SQLite definition when it is enabled, fires that function, and the function's body is
// the one translated from the definition; otherwise what is there instead.
std::optional<QString> postgresObjectSql(QSqlDatabase &db, const char *type, const QString &name,
                                         QString *error)
{
    QSqlQuery q(db);
    if (qstrcmp(type, "table") == 0) {
        q.prepare(QStringLiteral("SELECT table_name FROM information_schema.tables WHERE table_schema = "
                                 "current_schema() AND table_name = ?"));
        q.addBindValue(name);
        if (!sql::execPrepared(q, error) || !q.next())
            return std::nullopt;
        return name;
    }
    q.prepare(QStringLiteral("SELECT p.proname, p.prosrc, t.tgenabled FROM pg_trigger t JOIN pg_proc p ON "
                             "p.oid = t.tgfoid WHERE t.tgname = ? AND NOT t.tgisinternal"));
    q.addBindValue(name);
    if (!sql::execPrepared(q, error) || !q.next())
        return std::nullopt;
    for (const AuditTrigger &t : auditTriggers()) {
        if (t.name != name)
            continue;
        const sql::PostgresTrigger expected = sql::postgresTriggerOf(t.sql);
        if (q.value(0).toString() == expected.function && q.value(1).toString() == expected.body &&
            q.value(2).toString() == QLatin1String("O"))
            return t.sql;
    }
    return q.value(1).toString();
}

std::optional<QString> objectSql(QSqlDatabase &db, const char *type, const QString &name, QString *error)
{
    if (sql::dialectOf(db) == sql::Dialect::Postgres)
        return postgresObjectSql(db, type, name, error);
    QSqlQuery q(db);
    q.prepare(QStringLiteral("SELECT sql FROM sqlite_master WHERE type = ? AND name = ?"));
    q.addBindValue(QLatin1String(type));
    q.addBindValue(name);
    if (!sql::execPrepared(q, error) || !q.next())
        return std::nullopt;
    return q.value(0).toString();
}

void checkStructure(QSqlDatabase &db, Verification &v)
{
    QString error;
    const std::optional<int> version = readStudioSchemaVersion(db, &error);
    if (!version)
        return v.fail(0, tr("the database cannot be read: %1").arg(error), false);
    if (*version == 0)
        return v.fail(0, tr("this is not a studio database (it has no schema_version table)"), false);
    if (*version < kKeyedSchemaVersion)
        return v.fail(0,
                      tr("schema version %1 predates keyed audit MACs (schema %2): its SHA-256 chain alone "
                         "cannot show a rewrite; opening it once with this program seals it")
                          .arg(*version)
                          .arg(kKeyedSchemaVersion),
                      false);
    for (const char *table : {"audit_trail", "audit_head", "studio_identity"})
        if (!objectSql(db, "table", QLatin1String(table), &error))
            return v.fail(0, tr("the %1 table is missing: it was dropped").arg(QLatin1String(table)));
    for (const AuditTrigger &t : auditTriggers()) {
        const std::optional<QString> sql = objectSql(db, "trigger", t.name, &error);
        if (v.triggerProblem.isEmpty() && !sql)
            v.triggerProblem =
                tr("the trigger %1 that keeps the audit trail append-only is missing: it was dropped")
                    .arg(t.name);
        else if (v.triggerProblem.isEmpty() && sql && *sql != t.sql)
            v.triggerProblem = tr("the trigger %1 was replaced by another definition").arg(t.name);
    }
}

void readHead(QSqlDatabase &db, Verification &v, VerifiedAuditHead &head)
{
    QString error;
    QSqlQuery q(db);
    if (!sql::exec(q,
                   QStringLiteral("SELECT id, last_seq, last_hash, keyed_from_seq, head_mac FROM audit_head"),
                   &error))
        return v.fail(0, tr("the audit trail's head cannot be read: %1").arg(error));
    int rows = 0;
    while (q.next()) {
        ++rows;
        if (q.value(0).toLongLong() != 1)
            continue;
        head.seq = q.value(1).toLongLong();
        head.lastHash = q.value(2).toString();
        head.keyedFromSeq = q.value(3).toLongLong();
        head.mac = q.value(4).toString();
    }
    if (rows != 1 || head.mac.isEmpty())
        return v.fail(0, tr("the audit trail's head is missing: it was deleted"));
    v.check.headSeq = head.seq;
    const std::optional<QString> id = readDatabaseId(db, &error);
    if (!id)
        return v.fail(0, tr("the audit trail cannot be verified: %1").arg(error));
    head.databaseId = *id;
    const std::optional<QByteArray> key = loadAuditKey(*id, &error);
    if (!key)
        return v.fail(0, tr("the audit trail cannot be verified: %1; it is not reported intact").arg(error),
                      false);
    head.key = *key;
}

QString entryName(const AuditRecord &r)
{
    return tr("Audit entry %1 (%2, %3)").arg(r.seq).arg(r.key, r.whenUtc.toString(Qt::ISODate));
}

void checkRowList(const QList<AuditRecord> &rows, Verification &v, VerifiedAuditHead &head)
{
    QString previous = QStringLiteral("");
    qint64 expected = 1;
    for (const AuditRecord &r : rows) {
        if (r.seq > expected)
            return v.fail(expected, r.seq == expected + 1
                                        ? tr("Audit entry %1 is missing: it was deleted").arg(expected)
                                        : tr("Audit entries %1 to %2 are missing: they were deleted")
                                              .arg(expected)
                                              .arg(r.seq - 1));
        if (r.seq < expected)
            return v.fail(r.seq,
                          tr("Audit entry %1 is numbered out of order: the trail was renumbered").arg(r.seq));
        if (r.seq > head.seq)
            return v.fail(r.seq, tr("%1 lies beyond the trail's head (entry %2): it was added behind the "
                                    "program's back")
                                     .arg(entryName(r))
                                     .arg(head.seq));
        const bool legacy = r.seq < head.keyedFromSeq;
        const QString expectedHash = legacy ? auditRowHash(previous, r) : auditRowMac(head.key, previous, r);
        if (r.previousHash != previous || r.hash != expectedHash) {
            if (!legacy && r.hash == auditRowHash(r.previousHash, r))
                return v.fail(r.seq, tr("%1 carries a plain SHA-256 hash, not the trail's keyed MAC: it was "
                                        "written or rewritten outside the program")
                                         .arg(entryName(r)));
            // The head's MAC failing too points at the key rather than the row.
            if (!legacy && head.mac != auditHeadMac(head.key, head.databaseId, head.seq, head.lastHash,
                                                    head.keyedFromSeq))
                return v.fail(r.seq, tr("%1 does not match its MAC: it was edited, or the key file %2 is not "
                                        "this database's")
                                         .arg(entryName(r), auditKeyPath(head.databaseId)));
            return v.fail(r.seq, tr("%1 was edited after it was written").arg(entryName(r)));
        }
        ++v.check.rowsChecked;
        previous = r.hash;
        head.rowHashes << r.hash;
        ++expected;
    }
    if (expected - 1 < head.seq)
        return v.fail(
            expected,
            expected == head.seq
                ? tr("Audit entry %1 is missing: it was deleted").arg(expected)
                : tr("Audit entries %1 to %2 are missing: they were deleted").arg(expected).arg(head.seq));
    if (head.lastHash != previous)
        return v.fail(head.seq, tr("the audit trail's head does not match its last entry %1").arg(head.seq));
    if (head.mac != auditHeadMac(head.key, head.databaseId, head.seq, head.lastHash, head.keyedFromSeq))
        return v.fail(
            head.seq,
            tr("the audit trail's head (entry %1) does not carry its MAC: it was edited").arg(head.seq));
}

void checkRows(QSqlDatabase &db, Verification &v, VerifiedAuditHead &head)
{
    QString error;
    const QList<AuditRecord> rows = readAuditTrail(db, &error);
    if (!error.isEmpty())
        return v.fail(0, tr("the audit trail cannot be read: %1").arg(error));
    checkRowList(rows, v, head);
}

QString intactMessage(const AuditChainCheck &check, const VerifiedAuditHead &head)
{
    QString text = check.rowsChecked == 1 ? tr("1 audit entry, chain intact")
                                          : tr("%1 audit entries, chain intact").arg(check.rowsChecked);
    if (head.keyedFromSeq > 1)
        text += tr(" (entries 1 to %1 from before schema 8 with SHA-256 only, sealed at its upgrade)")
                    .arg(head.keyedFromSeq - 1);
    return text;
}

} // namespace

AuditChainCheck verifyAuditChainInTransaction(QSqlDatabase &db, VerifiedAuditHead *head)
{
    Verification v;
    checkStructure(db, v);
    if (!v.failed)
        readHead(db, v, *head);
    if (!v.failed)
        checkRows(db, v, *head);
    if (!v.triggerProblem.isEmpty() && v.failed)
        v.check.message += QStringLiteral("; ") + v.triggerProblem;
    else if (!v.triggerProblem.isEmpty())
        v.fail(0, v.triggerProblem);
    if (!v.failed)
        v.check.message = intactMessage(v.check, *head);
    return v.check;
}

AuditChainCheck checkAuditChainRows(const QList<AuditRecord> &rows, VerifiedAuditHead &head)
{
    Verification v;
    v.check.headSeq = head.seq;
    checkRowList(rows, v, head);
    if (!v.failed)
        v.check.message = intactMessage(v.check, head);
    return v.check;
}

AuditChainCheck verifyAuditChain(QSqlDatabase &db)
{
    VerifiedAuditHead head;
    QString error;
    QSqlQuery q(db);
    // One read transaction, so a row appended meanwhile cannot look like a broken head.
    if (!sql::exec(q, sql::beginReadStatement(db), &error)) {
        Verification v;
        v.fail(0, tr("The audit trail cannot be read: %1").arg(error), false);
        return v.check;
    }
    const AuditChainCheck check = verifyAuditChainInTransaction(db, &head);
    sql::exec(q, QStringLiteral("COMMIT"), &error);
    return check;
}

AuditChainCheck verifyAuditChainAgainst(QSqlDatabase &db, const AuditHeadStamp &stamp, const QString &source)
{
    VerifiedAuditHead head;
    QString error;
    QSqlQuery q(db);
    Verification v;
    if (!sql::exec(q, sql::beginReadStatement(db), &error)) {
        v.fail(0, tr("The audit trail cannot be read: %1").arg(error), false);
        return v.check;
    }
    v.check = verifyAuditChainInTransaction(db, &head);
    v.failed = !v.check.intact;
    sql::exec(q, QStringLiteral("COMMIT"), &error);
    if (v.failed)
        return v.check;
    const QString mac = stamp.mac.toLower();
    if (!stamp.databaseId.isEmpty() && stamp.databaseId != head.databaseId) {
        v.fail(0, tr("%1 was made with the studio database %2, not this one (%3)")
                      .arg(source, stamp.databaseId, head.databaseId));
    } else if (stamp.seq > head.seq) {
        v.fail(head.seq + 1, tr("%1 records the audit trail at entry %2, but the trail ends at entry %3: "
                                "entries %4 to %2 were deleted and the head moved back")
                                 .arg(source)
                                 .arg(stamp.seq)
                                 .arg(head.seq)
                                 .arg(head.seq + 1));
    } else if (stamp.seq < 0 || mac.size() < kAuditStampMinHex || mac.size() > 64) {
        v.fail(0, tr("%1 records no usable audit trail head (seq %2, MAC '%3')")
                      .arg(source)
                      .arg(stamp.seq)
                      .arg(mac));
    } else {
        const QString lastHash = stamp.seq == 0 ? QString() : head.rowHashes.value(int(stamp.seq - 1));
        const QString then = auditHeadMac(head.key, head.databaseId, stamp.seq, lastHash, head.keyedFromSeq);
        if (!then.startsWith(mac))
            v.fail(stamp.seq, tr("%1 records the audit trail at entry %2 with another MAC: the trail up to "
                                 "entry %2 was rewritten since")
                                  .arg(source)
                                  .arg(stamp.seq));
    }
    if (!v.failed)
        v.check.message += tr("; it holds the head %1 recorded (entry %2)").arg(source).arg(stamp.seq);
    return v.check;
}

} // namespace sare::storage
