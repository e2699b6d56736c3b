#include "core/storage/AuditTrail.h"

#include "core/storage/AuditChainVerifier.h"
#include "core/storage/SqlSupport.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QMessageAuthenticationCode>
#include <QSqlQuery>
#include <QTimeZone>

namespace sare::storage {

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("sare::storage::AuditTrail", text);
}

QString number(double v)
{
    return QString::number(v, 'g', 17);
}

// Fields joined by the ASCII unit separator, which no field can hold unnoticed: a field
// containing it changes the split, and so the hash.
QByteArray canonicalContent(const AuditRecord &r)
{
    const QChar us(0x1f);
    const QStringList fields{QString::number(r.seq),
                             r.whenUtc.toUTC().toString(Qt::ISODateWithMs),
                             r.who,
                             r.role,
                             r.key,
                             number(r.oldValue),
                             number(r.newValue),
                             r.unit,
                             r.context};
    return fields.join(us).toUtf8();
}

QByteArray chainedBytes(const QString &previousHash, const AuditRecord &record)
{
    QByteArray bytes = previousHash.toLatin1();
    bytes.append('\x1e');
    return bytes + canonicalContent(record);
}

} // namespace

QString auditRowHash(const QString &previousHash, const AuditRecord &record)
{
    return QString::fromLatin1(
        QCryptographicHash::hash(chainedBytes(previousHash, record), QCryptographicHash::Sha256).toHex());
}

QString auditRowMac(const QByteArray &key, const QString &previousHash, const AuditRecord &record)
{
    return QString::fromLatin1(
        QMessageAuthenticationCode::hash(chainedBytes(previousHash, record), key, QCryptographicHash::Sha256)
            .toHex());
}

QString auditHeadMac(const QByteArray &key, const QString &databaseId, qint64 seq, const QString &lastHash,
                     qint64 keyedFromSeq)
{
    const QChar us(0x1f);
    const QByteArray bytes = QStringList{QStringLiteral("sare-audit-head"), databaseId, QString::number(seq),
                                         lastHash, QString::number(keyedFromSeq)}
                                 .join(us)
                                 .toUtf8();
    return QString::fromLatin1(
        QMessageAuthenticationCode::hash(bytes, key, QCryptographicHash::Sha256).toHex());
}

std::optional<qint64> appendAuditRecord(QSqlDatabase &db, AuditRecord record, QString *error)
{
    sql::ImmediateTransaction transaction(db);
    if (!transaction.begin(error))
        return std::nullopt;
    VerifiedAuditHead head;
    const AuditChainCheck check = verifyAuditChainInTransaction(db, &head);
    if (!check.intact) {
        *error =
            check.verifiable
                ? tr("the audit trail is broken, so no change is recorded: %1").arg(check.message)
                : tr("the audit trail cannot be verified, so no change is recorded: %1").arg(check.message);
        return std::nullopt;
    }
    record.seq = head.seq + 1;
    if (!record.whenUtc.isValid())
        record.whenUtc = QDateTime::currentDateTimeUtc();
    // Millisecond precision is what the row stores, so sign that.
    record.whenUtc =
        QDateTime::fromString(record.whenUtc.toUTC().toString(Qt::ISODateWithMs), Qt::ISODateWithMs);
    record.whenUtc.setTimeSpec(Qt::UTC);
    record.previousHash = head.lastHash;
    record.hash = auditRowMac(head.key, head.lastHash, record);
    QSqlQuery q(db);
    q.prepare(
        QStringLiteral("INSERT INTO audit_trail (seq, when_utc, who, role, parameter_key, old_value, "
                       "new_value, unit, context, previous_hash, hash) VALUES (?,?,?,?,?,?,?,?,?,?,?)"));
    q.addBindValue(record.seq);
    q.addBindValue(record.whenUtc.toString(Qt::ISODateWithMs));
    q.addBindValue(sql::notNull(record.who));
    q.addBindValue(sql::notNull(record.role));
    q.addBindValue(sql::notNull(record.key));
    q.addBindValue(record.oldValue);
    q.addBindValue(record.newValue);
    q.addBindValue(sql::notNull(record.unit));
    q.addBindValue(sql::notNull(record.context));
    q.addBindValue(record.previousHash);
    q.addBindValue(record.hash);
    if (!sql::execPrepared(q, error))
        return std::nullopt;
    q.prepare(QStringLiteral("UPDATE audit_head SET last_seq = ?, last_hash = ?, head_mac = ? WHERE id = 1"));
    q.addBindValue(record.seq);
    q.addBindValue(record.hash);
    q.addBindValue(auditHeadMac(head.key, head.databaseId, record.seq, record.hash, head.keyedFromSeq));
    if (!sql::execPrepared(q, error) || !transaction.commit(error))
        return std::nullopt;
    return record.seq;
}

QList<AuditRecord> readAuditTrail(QSqlDatabase &db, QString *error)
{
    QList<AuditRecord> rows;
    QSqlQuery q(db);
    q.setForwardOnly(true);
    if (!sql::exec(
            q,
            QStringLiteral("SELECT seq, when_utc, who, role, parameter_key, old_value, new_value, unit, "
                           "context, previous_hash, hash FROM audit_trail ORDER BY seq"),
            error))
        return rows;
    while (q.next())
        rows.append(auditRecordAt(q));
    return rows;
}

AuditRecord auditRecordAt(const QSqlQuery &q)
{
    AuditRecord r;
    r.seq = q.value(0).toLongLong();
    r.whenUtc = QDateTime::fromString(q.value(1).toString(), Qt::ISODateWithMs);
    r.whenUtc.setTimeSpec(Qt::UTC);
    r.who = q.value(2).toString();
    r.role = q.value(3).toString();
    r.key = q.value(4).toString();
    r.oldValue = q.value(5).toDouble();
    r.newValue = q.value(6).toDouble();
    r.unit = q.value(7).toString();
    r.context = q.value(8).toString();
    r.previousHash = q.value(9).toString();
    r.hash = q.value(10).toString();
    return r;
}

std::optional<AuditHeadStamp> currentAuditHead(QSqlDatabase &db, QString *error)
{
    QSqlQuery q(db);
    if (!sql::exec(q, sql::beginReadStatement(db), error))
        return std::nullopt;
    VerifiedAuditHead head;
    const AuditChainCheck check = verifyAuditChainInTransaction(db, &head);
    sql::exec(q, QStringLiteral("COMMIT"), error);
    if (!check.intact) {
        *error = check.message;
        return std::nullopt;
    }
    return AuditHeadStamp{head.databaseId, head.seq, head.mac};
}

QStringList auditHeadAnnotations(const AuditHeadStamp &stamp)
{
    return {QStringLiteral("audit head %1").arg(stamp.seq),
            QStringLiteral("audit mac %1").arg(stamp.mac.left(kAuditStampMinHex))};
}

std::optional<AuditHeadStamp> auditHeadFromAnnotations(const QStringList &texts)
{
    std::optional<qint64> seq;
    QString mac;
    for (const QString &t : texts) {
        if (t.startsWith(QLatin1String("audit head "))) {
            bool ok = false;
            const qint64 n = t.mid(11).trimmed().toLongLong(&ok);
            if (ok && !seq)
                seq = n;
        } else if (t.startsWith(QLatin1String("audit mac ")) && mac.isEmpty()) {
            mac = t.mid(10).trimmed();
        }
    }
    if (!seq || mac.isEmpty())
        return std::nullopt;
    return AuditHeadStamp{QString(), *seq, mac};
}

} // namespace sare::storage
