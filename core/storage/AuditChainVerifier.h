#pragma once
// How AuditTrail.h's verifyAuditChain works, for the appender too: the whole check inside a
// transaction the caller already holds, and the verified head and key it ends with, so a new
// entry is chained onto a trail that was intact in the same transaction.

#include "core/storage/AuditTrail.h"

#include <QStringList>

namespace sare::storage {

struct VerifiedAuditHead {
    QString databaseId;
    QByteArray key;
    qint64 seq = 0;
    QString lastHash;
    qint64 keyedFromSeq = 1;
    QString mac;
    QStringList rowHashes; // the verified rows' MACs (or legacy hashes), entry 1 first
};

AuditChainCheck verifyAuditChainInTransaction(QSqlDatabase &db, VerifiedAuditHead *head);

// The rows' part of that check, on rows read from anywhere: every entry's seq, link and MAC (or
// legacy hash) with head.key, and the head (seq, last MAC, its own MAC) against the last entry.
// What a study server checks a site's chain with (docs/multisite.md). Fills head.rowHashes.
AuditChainCheck checkAuditChainRows(const QList<AuditRecord> &rows, VerifiedAuditHead &head);

} // namespace sare::storage
