#pragma once
// A site's audit chain on the study database (docs/multisite.md, "The audit trail across sites"):
// read and verified at the site with its key, checked again on arrival against the key the
// site's first push brought and against the entries the study already holds, and appended.
// A chain that is not a continuation of what the study holds (an entry rewritten, the order
// changed, the trail cut back) is refused with its first bad entry named.

#include "core/storage/AuditChainVerifier.h"

#include <QList>
#include <QSqlDatabase>
#include <QString>
#include <optional>

namespace sare::study {

struct SiteChain {
    storage::VerifiedAuditHead head; // with the key
    QList<storage::AuditRecord> rows;
};

// The site database's trail in one read transaction, verified with its key; nullopt with *check
// (not intact, naming the first bad entry) when it is broken or cannot be verified.
std::optional<SiteChain> readSiteChain(QSqlDatabase &site, storage::AuditChainCheck *check);

struct SiteChainArrival {
    qint64 siteId = 0;
    QString siteName;
    int newEntries = 0;
    qint64 headSeq = 0;
};

// Inside the caller's write transaction on the study database. The site is found by its
// database id (its name fixed by its first push; an empty siteName takes that name) or
// registered with its key. nullopt with *error and *firstBadSeq (0: the head or the key; -1:
// not the chain's fault, e.g. a taken site name) when it is refused.
std::optional<SiteChainArrival> receiveSiteChain(QSqlDatabase &server, const QString &siteName,
                                                 const SiteChain &chain, QString *error, qint64 *firstBadSeq);

struct SiteChainCheck {
    QString site;
    storage::AuditChainCheck check;
};

// Every site's chain as the study database holds it, each checked with its site's key: what
// `sare db verify --db URL` reports. nullopt with *error when the tables cannot be read.
std::optional<QList<SiteChainCheck>> verifySiteChains(QSqlDatabase &server, QString *error);

} // namespace sare::study
