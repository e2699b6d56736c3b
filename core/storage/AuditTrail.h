#pragma once
// The audit trail of applied parameter changes (DESIGN §9, docs/architecture.md "Audit trail"):
// append-only rows, each chained to the one before by HMAC-SHA-256 over (the previous row's MAC
// + this row's content) with a key kept outside the database (AuditKeyStore.h), and a head row
// (seq 0 from creation) that carries its own MAC over the last seq and MAC. An edited, deleted,
// renumbered or forged row, a moved head, a dropped trigger or table breaks the chain; a head
// replayed from an older copy of the file is caught against the head a recording, results.json
// or report recorded (verifyAuditChainAgainst). Rows written before schema 8 keep their plain
// SHA-256 chain ("legacy"); keyed rows start at the head's keyed_from_seq.

#include <QByteArray>
#include <QDateTime>
#include <QList>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QString>
#include <optional>

namespace sare::storage {

struct AuditRecord {
    qint64 seq = 0; // 1, 2, 3 ... assigned when stored
    QDateTime whenUtc;
    QString who;
    QString role; // control::toString(ParameterRole), e.g. "clinician"
    QString key;  // controller.json key
    double oldValue = 0.0;
    double newValue = 0.0;
    QString unit;
    QString context;      // e.g. "worker W-017, connection sim"
    QString previousHash; // hex; empty for the first row
    QString hash;         // hex: HMAC-SHA-256, or SHA-256 for a legacy row
};

// What a recording, results.json or a report says the trail held when it was made.
struct AuditHeadStamp {
    QString databaseId; // empty where the file has no room for it (an EDF+ annotation)
    qint64 seq = 0;
    QString mac; // the head's MAC as hex: all 64 digits, or at least kAuditStampMinHex of them
};
inline constexpr int kAuditStampMinHex = 24;

struct AuditChainCheck {
    bool intact = true;
    bool verifiable = true; // false: the key is missing or the schema predates keys (never intact)
    int rowsChecked = 0;
    qint64 firstBadSeq = 0; // the first row edited or missing (0: the head, a table or trigger)
    qint64 headSeq = 0;
    QString message; // operator-readable either way, naming the first bad entry
};

// The legacy (schema < 8) row hash: SHA-256 over previousHash and the row's content, as hex.
QString auditRowHash(const QString &previousHash, const AuditRecord &record);
// A keyed row's MAC: HMAC-SHA-256 with the database's key over the same bytes, as hex.
QString auditRowMac(const QByteArray &key, const QString &previousHash, const AuditRecord &record);
// The head's MAC over the database id, its seq, the last row's MAC and the first keyed seq.
QString auditHeadMac(const QByteArray &key, const QString &databaseId, qint64 seq, const QString &lastHash,
                     qint64 keyedFromSeq);

// Appends in one IMMEDIATE transaction (another process may be appending), after verifying the
// whole chain: a broken or unverifiable trail refuses the entry. The stored seq.
std::optional<qint64> appendAuditRecord(QSqlDatabase &db, AuditRecord record, QString *error);
QList<AuditRecord> readAuditTrail(QSqlDatabase &db, QString *error);
// The entry on q's current row, whose columns are seq, when_utc, who, role, parameter_key,
// old_value, new_value, unit, context, previous_hash, hash (a site's chain on a study server too).
AuditRecord auditRecordAt(const QSqlQuery &q);
AuditChainCheck verifyAuditChain(QSqlDatabase &db);
// verifyAuditChain, then that the trail still holds the head `source` recorded in `stamp`
// (its seq, with that MAC): a trail truncated below it, or another database's, is broken.
AuditChainCheck verifyAuditChainAgainst(QSqlDatabase &db, const AuditHeadStamp &stamp, const QString &source);
// The head now, for a recording, results.json or report to carry; nullopt with *error.
std::optional<AuditHeadStamp> currentAuditHead(QSqlDatabase &db, QString *error);

// The head as a recording's EDF+ annotations at onset 0 ("audit head 12", "audit mac " and the
// MAC's first kAuditStampMinHex hex digits: EDFlib keeps 40 bytes of an annotation), and back
// from a recording's annotation texts (nullopt when it has none, or only half of them).
QStringList auditHeadAnnotations(const AuditHeadStamp &stamp);
std::optional<AuditHeadStamp> auditHeadFromAnnotations(const QStringList &texts);

} // namespace sare::storage
