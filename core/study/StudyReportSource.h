#pragma once
// What a pooled study report is made from (docs/reports.md, "Pooled reports"): the sessions of a
// study on a studio database (a PostgreSQL server or an SQLite file holding a study), optionally
// of some of its sites, each with its latest stored result (the results.json text a trial
// stored) read back. A session without a result, or with one that cannot be read, is listed as
// skipped with the reason: the report says what it left out.

#include "core/report/PooledTrialResult.h"
#include "core/storage/StudioDatabase.h"
#include "core/study/StudyCatalog.h"

#include <QJsonObject>
#include <QList>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace sare::study {

struct SkippedStudySession {
    qint64 sessionId = 0;
    QString site;
    QString uid;
    QString reason; // "no result stored yet", or why the stored one cannot be read
};

struct StudyReportSources {
    StudyRecord study;
    QStringList sites;                         // the sites asked for (empty: every site)
    std::vector<report::PooledSource> sources; // by site, then start
    QList<SkippedStudySession> skipped;
};

// The study `studyName` (empty: the database's only study) and its sessions of `siteNames`
// (empty: every site). nullopt with *error in words for an unknown study or site, or a database
// that cannot be read.
std::optional<StudyReportSources> loadStudyReportSources(storage::StudioDatabase &db,
                                                         const QString &studyName,
                                                         const QStringList &siteNames, QString *error);

// A pooled study report, loaded and pooled (report::poolTrialResults): what `sare report --study`
// and the Reports screen show.
struct StudyReport {
    StudyReportSources sources;
    report::PooledTrialResult pooled;
};
// nullopt with *error in words: what loadStudyReportSources refuses, no session with a result
// (naming the skipped ones), or results that cannot be pooled. Opens `database` (a file or a
// postgresql:// URL) read-only on the calling thread and closes it again.
std::optional<StudyReport> buildStudyReport(const QString &database, const QString &studyName,
                                            const QStringList &siteNames, QString *error);
// results.json of a study report: report::pooledToJson plus "study" and "skipped_sessions".
QJsonObject studyReportJson(const StudyReport &report);

// One line per skipped session: "session 4 (site B, uid …): no result stored yet".
QString skippedSessionText(const SkippedStudySession &s);

} // namespace sare::study
