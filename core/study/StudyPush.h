#pragma once
// A site's studio database pushed to the study's database (docs/multisite.md): the site's audit
// chain first, verified on arrival against its key and against the copy the study already holds
// (a tampered, reordered or truncated chain is refused, with the first bad entry named, and
// nothing of the push is stored); then the site's workers, fittings and parameter sets; then
// each finished session (its trials, scenario runs, files, EMG attachments and results) in one
// transaction of its own, its recordings copied first into the study's file store by content
// hash. Every pushed row carries its global id and its site, so pushing again, or after a crash
// or a dropped connection halfway, leaves exactly one copy of everything.

#include "core/storage/StudioDatabase.h"

#include <QString>
#include <QStringList>

#include <functional>

namespace sare::study {

struct StudyPushProgress {
    enum class Stage { AuditChain, SiteRecords, Sessions, Done };
    Stage stage = Stage::AuditChain;
    int done = 0;  // sessions done, in Stage::Sessions
    int total = 0; // sessions to push
    QString text;  // one line for a progress bar or a terminal
};

struct StudyPushOptions {
    QString siteName;  // the site's name on the server; fixed by its first push
    QString studyName; // empty: the server's only study
    QString pushedBy;  // who, for the push log
    std::function<void(const StudyPushProgress &)> progress;
    std::function<bool()> cancelRequested; // asked between sessions; a cancelled push stops cleanly
};

struct StudyPushResult {
    bool ok = false;
    QString error;                // why it stopped, in words (empty when ok)
    qint64 firstBadAuditSeq = -1; // a refused chain: its first bad entry (0: the head), else -1
    QString siteName;
    QString studyName;
    int sessionsPushed = 0;    // new on the server, or brought up to date
    int sessionsUnchanged = 0; // there already, identical
    int sessionsSkipped = 0;   // not finished (a trial still running): pushed once finished
    QStringList skipped;       // why, one line per skipped session
    int filesCopied = 0;
    int filesAlreadyStored = 0;
    qint64 bytesCopied = 0;
    int auditEntriesNew = 0;
    qint64 auditHeadSeq = 0;
    double seconds = 0.0;
};

class StudyPush {
public:
    // Both databases must be open on this thread; `site` is only read.
    StudyPush(storage::StudioDatabase &site, storage::StudioDatabase &server, StudyPushOptions options);
    StudyPushResult run();

private:
    storage::StudioDatabase &m_site;
    storage::StudioDatabase &m_server;
    StudyPushOptions m_options;
};

// Opens the site database read-only and the study database (a postgresql:// URL, or a file)
// for writing, on the calling thread, and pushes: what `sare db push` and File > Push to study
// database… run.
StudyPushResult pushToStudy(const QString &siteDatabase, const QString &studyDatabase,
                            const StudyPushOptions &options);

} // namespace sare::study
