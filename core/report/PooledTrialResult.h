#pragma once
// One efficiency result from the sessions of a multi-site study (docs/reports.md, "Pooled
// reports"): every session's subjects relabelled "SITE/SUBJECT" (two sites both have an S01),
// their exclusions carried over under that label, and the group statistics computed again over
// all of them by the trial result's own group step (TrialGroupStatistics.h), beside a breakdown
// per site (each site's own group). Results analysed differently (EMG pipeline settings,
// normalisation, confidence level) are refused: their E's are not on one scale.

#include "core/report/TrialResult.h"

#include <QString>

#include <optional>
#include <span>
#include <vector>

namespace sare::report {

struct PooledSource {
    QString site;
    qint64 sessionId = 0; // on the study database
    QString uid;          // the session's global id (empty when it has none)
    TrialResult result;   // the session's latest result
};

struct PooledSubjectOrigin {
    QString site;
    QString subject; // the code within its session
    qint64 sessionId = 0;
};

struct SiteBreakdown {
    QString site;
    std::vector<qint64> sessions;
    int subjects = 0;                 // every subject of the site's sessions, in the group or not
    std::optional<GroupResult> group; // over the site's subjects in the group; none without
};

struct PooledSession {
    QString site;
    qint64 sessionId = 0;
    QString uid;
    QString protocol;
    int subjects = 0;
};

struct PooledTrialResult {
    TrialResult pooled;                      // subjects and exclusions labelled "SITE/SUBJECT"
    std::vector<PooledSubjectOrigin> origin; // one per pooled.subjects, same order
    std::vector<SiteBreakdown> sites;        // in the order the sources name them
    std::vector<PooledSession> sessions;     // the sources, in order

    // The origin of a pooled subject label; nullptr when no subject has it.
    const PooledSubjectOrigin *originOf(const QString &pooledSubject) const;
};

QString pooledSubjectLabel(const QString &site, const QString &subject); // "SITE/SUBJECT"

// Pools the sources in order (sessions of one site next to each other, as
// study::studySessions lists them). Throws std::invalid_argument, in words naming the sessions,
// for no sources, an empty site name, sources analysed with different EMG pipeline settings,
// normalisation or confidence level, and a subject label met twice (one site's subject in two
// of its sessions: a pooled group counts each subject once).
PooledTrialResult poolTrialResults(std::span<const PooledSource> sources);

} // namespace sare::report
