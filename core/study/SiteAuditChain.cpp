#include "core/study/SiteAuditChain.h"

#include "core/storage/SqlSupport.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QSqlQuery>

namespace sare::study {

namespace sql = storage::sql;

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("sare::study::SiteAuditChain", text);
}

QString now()
{
    return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
}

struct StoredSite {
    qint64 id = 0;
    QString name;
    QString key; // hex
    QString firstPush;
};

std::optional<StoredSite> siteWhere(QSqlDatabase &db, const char *column, const QString &value,
                                    QString *error)
{
    QSqlQuery q(db);
    q.prepare(QStringLiteral("SELECT id, name, audit_key, first_push_utc FROM sites WHERE %1 = ?")
                  .arg(QLatin1String(column)));
    q.addBindValue(value);
    if (!sql::execPrepared(q, error) || !q.next())
        return std::nullopt;
    return StoredSite{q.value(0).toLongLong(), q.value(1).toString(), q.value(2).toString(),
                      q.value(3).toString()};
}

struct StoredChain {
    QList<storage::AuditRecord> rows;
    bool hasHead = false;
    storage::VerifiedAuditHead head;
    QString pushedUtc;
};

std::optional<StoredChain> storedChain(QSqlDatabase &db, qint64 siteId, QString *error)
{
    StoredChain chain;
    QSqlQuery q(db);
    q.setForwardOnly(true);
    q.prepare(
        QStringLiteral("SELECT seq, when_utc, who, role, parameter_key, old_value, new_value, unit, context,"
                       " previous_hash, hash FROM site_audit_trail WHERE site_id = ? ORDER BY seq"));
    q.addBindValue(siteId);
    if (!sql::execPrepared(q, error))
        return std::nullopt;
    while (q.next())
        chain.rows.append(storage::auditRecordAt(q));
    q.prepare(QStringLiteral("SELECT last_seq, last_hash, keyed_from_seq, head_mac, pushed_utc FROM "
                             "site_audit_heads WHERE site_id = ?"));
    q.addBindValue(siteId);
    if (!sql::execPrepared(q, error))
        return std::nullopt;
    if (q.next()) {
        chain.hasHead = true;
        chain.head.seq = q.value(0).toLongLong();
        chain.head.lastHash = q.value(1).toString();
        chain.head.keyedFromSeq = q.value(2).toLongLong();
        chain.head.mac = q.value(3).toString();
        chain.pushedUtc = q.value(4).toString();
    }
    return chain;
}

bool insertRow(QSqlDatabase &db, qint64 siteId, const storage::AuditRecord &r, QString *error)
{
    QSqlQuery q(db);
    q.prepare(QStringLiteral("INSERT INTO site_audit_trail (site_id, seq, when_utc, who, role, parameter_key,"
                             " old_value, new_value, unit, context, previous_hash, hash)"
                             " VALUES (?,?,?,?,?,?,?,?,?,?,?,?)"));
    for (const QVariant &v :
         {QVariant(siteId), QVariant(r.seq), QVariant(r.whenUtc.toUTC().toString(Qt::ISODateWithMs)),
          QVariant(sql::notNull(r.who)), QVariant(sql::notNull(r.role)), QVariant(sql::notNull(r.key)),
          QVariant(r.oldValue), QVariant(r.newValue), QVariant(sql::notNull(r.unit)),
          QVariant(sql::notNull(r.context)), QVariant(sql::notNull(r.previousHash)), QVariant(r.hash)})
        q.addBindValue(v);
    return sql::execPrepared(q, error);
}

bool storeHead(QSqlDatabase &db, qint64 siteId, bool update, const storage::VerifiedAuditHead &h,
               QString *error)
{
    QSqlQuery q(db);
    q.prepare(
        update ? QStringLiteral("UPDATE site_audit_heads SET last_seq = ?, last_hash = ?, keyed_from_seq = ?,"
                                " head_mac = ?, pushed_utc = ? WHERE site_id = ?")
               : QStringLiteral("INSERT INTO site_audit_heads (last_seq, last_hash, keyed_from_seq, head_mac,"
                                " pushed_utc, site_id) VALUES (?,?,?,?,?,?)"));
    for (const QVariant &v : {QVariant(h.seq), QVariant(sql::notNull(h.lastHash)), QVariant(h.keyedFromSeq),
                              QVariant(h.mac), QVariant(now()), QVariant(siteId)})
        q.addBindValue(v);
    return sql::execPrepared(q, error);
}

} // namespace

std::optional<SiteChain> readSiteChain(QSqlDatabase &site, storage::AuditChainCheck *check)
{
    QSqlQuery q(site);
    QString error;
    if (!sql::exec(q, sql::beginReadStatement(site), &error)) {
        check->intact = false;
        check->verifiable = false;
        check->message = tr("the site's audit trail cannot be read: %1").arg(error);
        return std::nullopt;
    }
    SiteChain chain;
    *check = storage::verifyAuditChainInTransaction(site, &chain.head);
    if (check->intact)
        chain.rows = storage::readAuditTrail(site, &error);
    sql::exec(q, QStringLiteral("COMMIT"), &error);
    if (!check->intact)
        return std::nullopt;
    return chain;
}

std::optional<SiteChainArrival> receiveSiteChain(QSqlDatabase &server, const QString &siteName,
                                                 const SiteChain &chain, QString *error, qint64 *firstBadSeq)
{
    *firstBadSeq = -1;
    const QString keyHex = QString::fromLatin1(chain.head.key.toHex());
    QString readError;
    std::optional<StoredSite> site = siteWhere(server, "database_id", chain.head.databaseId, &readError);
    if (!readError.isEmpty()) {
        *error = readError;
        return std::nullopt;
    }
    const QString name = siteName.trimmed();
    if (site) {
        if (!name.isEmpty() && name != site->name) {
            *error = tr("this database first pushed as site %1 (%2); its name stays %1: push with --site %1")
                         .arg(site->name, site->firstPush);
            return std::nullopt;
        }
        if (site->key != keyHex) {
            *firstBadSeq = 0;
            *error = tr("the site's audit key is not the one its first push brought (%1): the key file was "
                        "replaced, so its trail cannot be trusted to continue the one the study holds")
                         .arg(site->firstPush);
            return std::nullopt;
        }
    } else {
        if (name.isEmpty()) {
            *error = tr("this database has not pushed to the study before: name its site (--site NAME)");
            return std::nullopt;
        }
        if (const auto taken = siteWhere(server, "name", name, &readError)) {
            *error = tr("the site name %1 is taken by another database (first pushed %2): each laptop's "
                        "database is a site of its own name")
                         .arg(name, taken->firstPush);
            return std::nullopt;
        }
        QSqlQuery q(server);
        q.prepare(QStringLiteral(
            "INSERT INTO sites (name, database_id, audit_key, first_push_utc) VALUES (?, ?, ?, ?)"));
        q.addBindValue(name);
        q.addBindValue(chain.head.databaseId);
        q.addBindValue(keyHex);
        q.addBindValue(now());
        if (!sql::execPrepared(q, error))
            return std::nullopt;
        site = StoredSite{q.lastInsertId().toLongLong(), name, keyHex, now()};
    }
    // On arrival: the chain as sent, with the key the study holds for the site.
    storage::VerifiedAuditHead head = chain.head;
    head.rowHashes.clear();
    const storage::AuditChainCheck sent = storage::checkAuditChainRows(chain.rows, head);
    if (!sent.intact) {
        *firstBadSeq = sent.firstBadSeq;
        *error = tr("the site's audit trail is refused: %1").arg(sent.message);
        return std::nullopt;
    }
    const std::optional<StoredChain> held = storedChain(server, site->id, error);
    if (!held)
        return std::nullopt;
    const qint64 heldSeq = held->hasHead ? held->head.seq : 0;
    if (chain.head.seq < heldSeq) {
        *firstBadSeq = chain.head.seq + 1;
        *error = tr("the site's audit trail is refused: it ends at entry %1, but the study already holds its "
                    "entries up to %2 (pushed %3): the trail was cut back")
                     .arg(chain.head.seq)
                     .arg(heldSeq)
                     .arg(held->pushedUtc);
        return std::nullopt;
    }
    for (const storage::AuditRecord &h : held->rows) {
        const qint64 i = h.seq - 1;
        if (i < 0 || i >= chain.rows.size() || chain.rows[i].hash != h.hash ||
            chain.rows[i].previousHash != h.previousHash) {
            *firstBadSeq = h.seq;
            *error =
                tr("the site's audit trail is refused: audit entry %1 (%2, %3) is not the entry the study "
                   "holds since its push of %4: the trail was rewritten or reordered after it was pushed")
                    .arg(h.seq)
                    .arg(h.key, h.whenUtc.toString(Qt::ISODate), held->pushedUtc);
            return std::nullopt;
        }
    }
    SiteChainArrival arrival{site->id, site->name, 0, chain.head.seq};
    for (const storage::AuditRecord &r : chain.rows) {
        if (r.seq <= heldSeq)
            continue;
        if (!insertRow(server, site->id, r, error))
            return std::nullopt;
        ++arrival.newEntries;
    }
    if (!storeHead(server, site->id, held->hasHead, chain.head, error))
        return std::nullopt;
    return arrival;
}

std::optional<QList<SiteChainCheck>> verifySiteChains(QSqlDatabase &server, QString *error)
{
    QSqlQuery q(server);
    if (!sql::exec(q, QStringLiteral("SELECT id, name, database_id, audit_key FROM sites ORDER BY name"),
                   error))
        return std::nullopt;
    struct Site {
        qint64 id;
        QString name, databaseId, key;
    };
    QList<Site> all;
    while (q.next())
        all.append(
            {q.value(0).toLongLong(), q.value(1).toString(), q.value(2).toString(), q.value(3).toString()});
    QList<SiteChainCheck> checks;
    for (const Site &s : all) {
        const std::optional<StoredChain> held = storedChain(server, s.id, error);
        if (!held)
            return std::nullopt;
        storage::AuditChainCheck check;
        if (!held->hasHead) {
            check.intact = false;
            check.message = tr("the study holds no head for this site's trail (%1 entries): it was deleted")
                                .arg(held->rows.size());
        } else {
            storage::VerifiedAuditHead head = held->head;
            head.databaseId = s.databaseId;
            head.key = QByteArray::fromHex(s.key.toLatin1());
            check = storage::checkAuditChainRows(held->rows, head);
        }
        checks.append({s.name, check});
    }
    return checks;
}

} // namespace sare::study
