#include "core/study/StudyPush.h"

#include "core/storage/SqlSupport.h"
#include "core/study/PushedRows.h"
#include "core/study/SiteAuditChain.h"
#include "core/study/StudyCatalog.h"
#include "core/study/StudyFileStore.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QSqlField>
#include <QSqlQuery>

namespace sare::study {

namespace sql = storage::sql;

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("sare::study::StudyPush", text);
}

QString now()
{
    return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
}

struct SiteSession {
    qint64 id = 0;
    QString started;
    QString unfinished; // why it is not pushed yet
};

} // namespace

StudyPush::StudyPush(storage::StudioDatabase &site, storage::StudioDatabase &server, StudyPushOptions options)
    : m_site(site), m_server(server), m_options(std::move(options))
{
}

StudyPushResult StudyPush::run()
{
    QElapsedTimer clock;
    clock.start();
    StudyPushResult r;
    QSqlDatabase site = m_site.connection();
    QSqlDatabase server = m_server.connection();
    const auto report = [&](StudyPushProgress::Stage stage, int done, int total, const QString &text) {
        if (m_options.progress)
            m_options.progress({stage, done, total, text});
    };
    const auto fail = [&](const QString &why) {
        r.ok = false;
        r.error = why;
        r.seconds = clock.elapsed() / 1000.0;
        return r;
    };

    QString error;
    const std::optional<StudyRecord> study = resolveStudy(server, m_options.studyName, &error);
    if (!study)
        return fail(tr("%1: %2").arg(m_server.path(), error));
    r.studyName = study->name;

    // 1. The audit chain, verified at the site, then on arrival; with the site's own rows, in
    //    one transaction: a refused chain stores nothing.
    report(StudyPushProgress::Stage::AuditChain, 0, 0, tr("checking the site's audit trail"));
    storage::AuditChainCheck check;
    const std::optional<SiteChain> chain = readSiteChain(site, &check);
    if (!chain) {
        r.firstBadAuditSeq = check.firstBadSeq;
        return fail(tr("the site's audit trail is %1, so nothing was pushed: %2")
                        .arg(check.verifiable ? tr("broken") : tr("not verifiable"), check.message));
    }
    sql::ImmediateTransaction first(server);
    if (!first.begin(&error))
        return fail(tr("%1: %2").arg(m_server.path(), error));
    qint64 badSeq = -1;
    const std::optional<SiteChainArrival> arrival =
        receiveSiteChain(server, m_options.siteName, *chain, &error, &badSeq);
    if (!arrival) {
        r.firstBadAuditSeq = badSeq;
        return fail(tr("%1; nothing was pushed").arg(error));
    }
    r.siteName = arrival->siteName;
    r.auditEntriesNew = arrival->newEntries;
    r.auditHeadSeq = arrival->headSeq;
    PushedRows rows(site, server, chain->head.databaseId, arrival->siteId);
    report(StudyPushProgress::Stage::SiteRecords, 0, 0,
           tr("site %1: workers, fittings and parameter sets").arg(r.siteName));
    RowCounts siteCounts;
    // A worker code names one person across the study: another site's worker of that code is
    // refused in words, before the unique code would refuse it in SQL's.
    const PushedRows::Adjust ownCode = [&](qint64 id, QSqlRecord &v, QString *why) {
        QSqlQuery c(server);
        c.prepare(
            QStringLiteral("SELECT coalesce(t.name, '') FROM workers w LEFT JOIN sites t ON t.id = w.site_id"
                           " WHERE w.code = ? AND (w.uid IS NULL OR w.uid <> ?)"));
        c.addBindValue(v.value(QStringLiteral("code")));
        c.addBindValue(rows.uidOf(QStringLiteral("workers"), id));
        if (!sql::execPrepared(c, why))
            return false;
        if (!c.next())
            return true;
        const QString other = c.value(0).toString();
        *why =
            tr("the worker code %1 is already the study's worker of %2: worker codes must be unique across "
               "the study's sites (a site prefix, e.g. %3-%1, keeps them apart)")
                .arg(v.value(QStringLiteral("code")).toString(),
                     other.isEmpty() ? tr("the study database itself") : tr("site %1").arg(other),
                     r.siteName);
        return false;
    };
    for (const char *table : {"workers", "fittings", "parameter_sets"}) {
        const QString t = QString::fromLatin1(table);
        const auto found = rows.siteRows(t, QStringLiteral("1 = 1"), {}, &error);
        if (!found || !rows.copy(pushedTable(t), *found, siteCounts, &error,
                                 t == QLatin1String("workers") ? ownCode : PushedRows::Adjust()))
            return fail(tr("%1; nothing was pushed").arg(error));
    }
    QSqlQuery q(server);
    q.prepare(QStringLiteral("INSERT INTO pushes (site_id, study_id, started_utc, program, audit_entries)"
                             " VALUES (?, ?, ?, ?, ?)"));
    q.addBindValue(arrival->siteId);
    q.addBindValue(study->id);
    q.addBindValue(now());
    q.addBindValue(
        QStringLiteral("%1 (%2)").arg(QCoreApplication::applicationName(), sql::notNull(m_options.pushedBy)));
    q.addBindValue(r.auditEntriesNew);
    if (!sql::execPrepared(q, &error))
        return fail(tr("%1; nothing was pushed").arg(error));
    const qint64 pushId = q.lastInsertId().toLongLong();
    if (!first.commit(&error))
        return fail(tr("%1: %2; nothing was pushed").arg(m_server.path(), error));

    // 2. Each finished session in a transaction of its own, its recordings stored first.
    std::vector<SiteSession> sessions;
    {
        QSqlQuery s(site);
        if (!sql::exec(
                s,
                QStringLiteral(
                    "SELECT s.id, s.started_utc, (SELECT count(*) FROM trials t WHERE t.session_id = s.id"
                    " AND t.state = 'running'), (SELECT count(*) FROM files f JOIN trials t ON"
                    " t.id = f.trial_id WHERE t.session_id = s.id AND f.sha256 IS NULL)"
                    " FROM sessions s ORDER BY s.id"),
                &error))
            return fail(error);
        while (s.next()) {
            SiteSession one{s.value(0).toLongLong(), s.value(1).toString(), {}};
            if (s.value(2).toLongLong() > 0)
                one.unfinished =
                    tr("session %1 (%2): a trial is still running, or stopped without being marked "
                       "(sare trial resume finishes it); pushed once it has ended")
                        .arg(one.id)
                        .arg(one.started);
            else if (s.value(3).toLongLong() > 0)
                one.unfinished =
                    tr("session %1 (%2): a recording is still being written").arg(one.id).arg(one.started);
            sessions.push_back(one);
        }
    }
    const StudyFileStore store(study->fileStore);
    const int total = int(sessions.size());
    int done = 0;
    for (const SiteSession &s : sessions) {
        if (m_options.cancelRequested && m_options.cancelRequested())
            return fail(
                tr("cancelled after %1 of %2 sessions; the sessions pushed so far are stored, push again "
                   "to finish")
                    .arg(done)
                    .arg(total));
        report(StudyPushProgress::Stage::Sessions, done, total,
               tr("session %1 of %2").arg(done + 1).arg(total));
        ++done;
        if (!s.unfinished.isEmpty()) {
            ++r.sessionsSkipped;
            r.skipped << s.unfinished;
            continue;
        }
        // Recordings first, outside the transaction: content-addressed, so a copy that outlives a
        // failed transaction is only found again by the next push.
        const auto files = rows.siteRows(
            QStringLiteral("files"),
            QStringLiteral("trial_id IN (SELECT id FROM trials WHERE session_id = ?)"), {s.id}, &error);
        if (!files)
            return fail(error);
        QHash<qint64, QString> storedPath;
        for (const QSqlRecord &f : *files) {
            const std::optional<StoredRecording> stored =
                store.store(f.value(QStringLiteral("path")).toString(),
                            f.value(QStringLiteral("sha256")).toString(), &error);
            if (!stored)
                return fail(tr("session %1: %2; the sessions before it are stored, push again once it is "
                               "mended")
                                .arg(s.id)
                                .arg(error));
            storedPath.insert(f.value(QStringLiteral("id")).toLongLong(), stored->path);
            if (stored->copied) {
                ++r.filesCopied;
                r.bytesCopied += stored->bytes;
            } else {
                ++r.filesAlreadyStored;
            }
        }
        sql::ImmediateTransaction transaction(server);
        if (!transaction.begin(&error))
            return fail(tr("%1: %2").arg(m_server.path(), error));
        const auto lost = [&](const QString &why) {
            rows.forgetUncommitted();
            return fail(
                tr("session %1 was not stored (%2); the %3 sessions before it are, push again to finish")
                    .arg(s.id)
                    .arg(why)
                    .arg(done - 1));
        };
        q = QSqlQuery(server);
        q.prepare(QStringLiteral("SELECT study_id FROM sessions WHERE uid = ?"));
        q.addBindValue(rows.uidOf(QStringLiteral("sessions"), s.id));
        if (!sql::execPrepared(q, &error))
            return lost(error);
        if (q.next() && q.value(0).toLongLong() != study->id)
            return lost(tr("it was pushed to another study of this database before"));
        q.finish();
        RowCounts counts;
        const auto copyWhere = [&](const char *table, const QString &where,
                                   const PushedRows::Adjust &adjust) {
            const QString t = QString::fromLatin1(table);
            const auto found = rows.siteRows(t, where, {s.id}, &error);
            return found && rows.copy(pushedTable(t), *found, counts, &error, adjust);
        };
        const PushedRows::Adjust inStudy = [&](qint64, QSqlRecord &v, QString *) {
            if (!v.contains(QStringLiteral("study_id")))
                v.append(QSqlField(QStringLiteral("study_id"), QMetaType(QMetaType::LongLong)));
            v.setValue(QStringLiteral("study_id"), study->id);
            return true;
        };
        const PushedRows::Adjust inStore = [&](qint64 id, QSqlRecord &v, QString *) {
            v.setValue(QStringLiteral("path"), storedPath.value(id));
            return true;
        };
        const QString ofTrials = QStringLiteral("trial_id IN (SELECT id FROM trials WHERE session_id = ?)");
        const QString ofRuns = QStringLiteral("scenario_run_id IN (SELECT r.id FROM scenario_runs r JOIN "
                                              "trials t ON t.id = r.trial_id WHERE t.session_id = ?)");
        if (!copyWhere("sessions", QStringLiteral("id = ?"), inStudy) ||
            !copyWhere("trials", QStringLiteral("session_id = ?"), {}) ||
            !copyWhere("scenario_runs", ofTrials, {}) || !copyWhere("files", ofTrials, inStore) ||
            !copyWhere("emg_attachments", ofRuns, {}) ||
            !copyWhere("results", QStringLiteral("session_id = ?"), {}))
            return lost(error);
        if (!transaction.commit(&error))
            return lost(error);
        if (counts.anyChange())
            ++r.sessionsPushed;
        else
            ++r.sessionsUnchanged;
    }
    report(StudyPushProgress::Stage::Done, total, total, tr("done"));
    r.seconds = clock.elapsed() / 1000.0;
    q = QSqlQuery(server);
    q.prepare(QStringLiteral(
        "UPDATE pushes SET finished_utc = ?, sessions = ?, files = ?, bytes = ? WHERE id = ?"));
    q.addBindValue(now());
    q.addBindValue(r.sessionsPushed);
    q.addBindValue(r.filesCopied);
    q.addBindValue(r.bytesCopied);
    q.addBindValue(pushId);
    sql::execPrepared(q, &error); // the log only: the data is stored either way
    r.ok = true;
    return r;
}

StudyPushResult pushToStudy(const QString &siteDatabase, const QString &studyDatabase,
                            const StudyPushOptions &options)
{
    StudyPushResult r;
    QString error;
    const auto site = storage::StudioDatabase::openReadOnly(siteDatabase, &error);
    if (!site) {
        r.error = error;
        return r;
    }
    if (site->isServer()) {
        r.error = tr("the site database is the local SQLite file a laptop records into; %1 is a server")
                      .arg(site->path());
        return r;
    }
    // A study database is made once, by `sare db study --create`; a mistyped file name must not
    // quietly become a new, empty one.
    if (!storage::isDatabaseUrl(studyDatabase) && !QFileInfo::exists(studyDatabase)) {
        r.error = tr("there is no study database %1 (sare db study --db FILE --create NAME --file-store DIR "
                     "makes one)")
                      .arg(studyDatabase);
        return r;
    }
    const auto server = storage::StudioDatabase::open(studyDatabase, &error);
    if (!server) {
        r.error = error;
        return r;
    }
    if (QFileInfo(site->path()) == QFileInfo(server->path())) {
        r.error = tr("the site database and the study database are the same file");
        return r;
    }
    return StudyPush(*site, *server, options).run();
}

} // namespace sare::study
