// sare db push and sare db study (docs/multisite.md): a site's studio database pushed to the
// study's database (a PostgreSQL server, or a file), and the studies that database holds.
#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/Output.h"

#include "core/storage/DatabaseLocation.h"
#include "core/storage/StudioDatabase.h"
#include "core/study/StudyCatalog.h"
#include "core/study/StudyPush.h"

#include <QJsonArray>
#include <QSqlQuery>

#include <cstdio>
#include <unistd.h>

namespace sare::cli {

namespace {

const char *const kPushUsage =
    R"(usage: sare db push --db FILE --to URL|FILE [--site NAME] [--study NAME] [--json]

Pushes the site's studio database FILE (the SQLite file this laptop records into; only read)
to the study's database: a PostgreSQL server, postgresql://USER@HOST/DBNAME (the password from
~/.pgpass or PGPASSWORD, never in the URL), or a file. In order:
  1. the site's audit trail, verified with its key, then on arrival against the key and the
     entries the study already holds: a tampered, reordered or truncated chain is refused, its
     first bad entry named, and nothing of the push is stored;
  2. the site's workers, fittings and parameter sets (with the chain, one transaction);
  3. each finished session, in a transaction of its own: its trials, scenario runs, files, EMG
     attachments and results; its recordings are first copied into the study's file store by
     their SHA-256 (checked against the hash the site registered).
Rows carry global ids, so pushing again, or after a crash or a lost connection, leaves one copy
of everything. Sessions with a trial still running are left for a later push.

  --site NAME    the site's name in the study (needed on the first push; fixed by it)
  --study NAME   the study (needed when the database holds more than one)
  --json         one JSON object with the counts, on stdout

Exit status: 0 pushed, 1 refused or stopped (what was stored is said), 2 usage error.)";

const char *const kStudyUsage =
    R"(usage: sare db study --db URL|FILE [--create NAME --file-store DIR] [--json]

Lists the studies of a study database with their file stores, sites and sessions; with
--create, makes a study whose recordings are kept in DIR (an existing folder, given as an
absolute path, that every machine that pushes or reports reaches at that path).)";

int push(const QStringList &args)
{
    struct Options {
        QString db, to, site, study;
        bool json = false;
    } o;
    const QString usage = QString::fromUtf8(kPushUsage);
    const auto parse = [](const QStringList &rest, bool *help) {
        const CommandLine cl(
            rest,
            {QStringLiteral("db"), QStringLiteral("to"), QStringLiteral("site"), QStringLiteral("study")},
            {QStringLiteral("json"), QStringLiteral("help")});
        Options out;
        *help = cl.flag(QStringLiteral("help"));
        if (*help)
            return out;
        if (!cl.positional().isEmpty())
            throw UsageError(QStringLiteral("unexpected argument '%1'").arg(cl.positional().first()));
        out.db = cl.requiredText(QStringLiteral("db"));
        out.to = cl.requiredText(QStringLiteral("to"));
        out.site = cl.text(QStringLiteral("site"));
        out.study = cl.text(QStringLiteral("study"));
        out.json = cl.flag(QStringLiteral("json"));
        if (storage::isDatabaseUrl(out.db))
            throw UsageError(QStringLiteral("--db is the site's own database file, not a server"));
        QString why;
        if (!storage::parseDatabaseLocation(out.to, &why))
            throw UsageError(QStringLiteral("--to: %1").arg(why));
        return out;
    };
    if (const auto done = parseCommand(parse, args, usage, o))
        return *done;
    const bool tty = ::isatty(STDERR_FILENO) == 1;
    study::StudyPushOptions options;
    options.siteName = o.site;
    options.studyName = o.study;
    options.pushedBy = qEnvironmentVariable("USER");
    options.progress = [tty](const study::StudyPushProgress &p) {
        if (p.stage == study::StudyPushProgress::Stage::Sessions)
            std::fprintf(stderr, tty ? "\rsare db push: [%d/%d] %s   " : "sare db push: [%d/%d] %s\n",
                         p.done + 1, p.total, qUtf8Printable(p.text));
        else if (p.stage == study::StudyPushProgress::Stage::Done)
            std::fprintf(stderr, tty ? "\n" : "");
        else
            std::fprintf(stderr, "sare db push: %s\n", qUtf8Printable(p.text));
    };
    const study::StudyPushResult r = study::pushToStudy(o.db, o.to, options);
    QJsonArray skipped;
    for (const QString &s : r.skipped)
        skipped.append(s);
    if (o.json) {
        printJson({{"ok", r.ok},
                   {"error", r.ok ? QJsonValue() : QJsonValue(r.error)},
                   {"first_bad_audit_seq",
                    r.firstBadAuditSeq < 0 ? QJsonValue() : QJsonValue(double(r.firstBadAuditSeq))},
                   {"site", r.siteName},
                   {"study", r.studyName},
                   {"sessions_pushed", r.sessionsPushed},
                   {"sessions_unchanged", r.sessionsUnchanged},
                   {"sessions_skipped", r.sessionsSkipped},
                   {"skipped", skipped},
                   {"files_copied", r.filesCopied},
                   {"files_already_stored", r.filesAlreadyStored},
                   {"bytes_copied", double(r.bytesCopied)},
                   {"audit_entries_new", r.auditEntriesNew},
                   {"audit_head_seq", double(r.auditHeadSeq)},
                   {"seconds", r.seconds}});
    } else if (r.ok) {
        QStringList lines{
            QStringLiteral("site %1 -> study %2: %3 sessions pushed, %4 unchanged, %5 left for later; "
                           "%6 recordings copied (%7 MB), %8 already stored; %9 new audit entries "
                           "(head %10); %11 s")
                .arg(r.siteName, r.studyName)
                .arg(r.sessionsPushed)
                .arg(r.sessionsUnchanged)
                .arg(r.sessionsSkipped)
                .arg(r.filesCopied)
                .arg(r.bytesCopied / 1e6, 0, 'f', 1)
                .arg(r.filesAlreadyStored)
                .arg(r.auditEntriesNew)
                .arg(r.auditHeadSeq)
                .arg(r.seconds, 0, 'f', 2)};
        for (const QString &s : r.skipped)
            lines << QStringLiteral("  left for later: %1").arg(s);
        printText(lines.join(QLatin1Char('\n')));
    }
    if (!r.ok)
        return runtimeFailure(QStringLiteral("db push: %1").arg(r.error));
    return ExitOk;
}

int studies(const QStringList &args)
{
    struct Options {
        QString db, create, fileStore;
        bool json = false;
    } o;
    const QString usage = QString::fromUtf8(kStudyUsage);
    const auto parse = [](const QStringList &rest, bool *help) {
        const CommandLine cl(rest,
                             {QStringLiteral("db"), QStringLiteral("create"), QStringLiteral("file-store")},
                             {QStringLiteral("json"), QStringLiteral("help")});
        Options out;
        *help = cl.flag(QStringLiteral("help"));
        if (*help)
            return out;
        if (!cl.positional().isEmpty())
            throw UsageError(QStringLiteral("unexpected argument '%1'").arg(cl.positional().first()));
        out.db = cl.requiredText(QStringLiteral("db"));
        out.create = cl.text(QStringLiteral("create"));
        out.fileStore = cl.text(QStringLiteral("file-store"));
        if (cl.has(QStringLiteral("create")) != cl.has(QStringLiteral("file-store")))
            throw UsageError(QStringLiteral("--create NAME and --file-store DIR go together"));
        out.json = cl.flag(QStringLiteral("json"));
        return out;
    };
    if (const auto done = parseCommand(parse, args, usage, o))
        return *done;
    QString error;
    const auto db = o.create.isEmpty() ? storage::StudioDatabase::openReadOnly(o.db, &error)
                                       : storage::StudioDatabase::open(o.db, &error);
    if (!db)
        return runtimeFailure(error);
    QSqlDatabase c = db->connection();
    if (!o.create.isEmpty() &&
        !study::createStudy(c, o.create, o.fileStore, qEnvironmentVariable("USER"), &error))
        return runtimeFailure(QStringLiteral("db study: %1").arg(error));
    const QList<study::StudyRecord> all = study::studies(c, &error);
    if (!error.isEmpty())
        return runtimeFailure(error);
    QJsonArray out;
    QStringList lines;
    for (const study::StudyRecord &s : all) {
        const auto sessions = study::studySessions(c, s.id, {}, &error);
        QStringList sites;
        for (const study::StudySessionRef &r : sessions.value_or(QList<study::StudySessionRef>()))
            if (!sites.contains(r.site))
                sites << r.site;
        const int n = sessions ? int(sessions->size()) : 0;
        out.append(QJsonObject{{"name", s.name},
                               {"file_store", s.fileStore},
                               {"created_utc", s.createdUtc.toString(Qt::ISODate)},
                               {"sessions", n},
                               {"sites", QJsonArray::fromStringList(sites)}});
        lines << QStringLiteral("%1: files in %2; %3 sessions from %4")
                     .arg(s.name, s.fileStore)
                     .arg(n)
                     .arg(sites.isEmpty() ? QStringLiteral("no site yet") : sites.join(", "));
    }
    if (o.json)
        printJson({{"database", db->path()}, {"studies", out}});
    else
        printText(lines.isEmpty() ? QStringLiteral("%1 holds no study").arg(db->path())
                                  : lines.join(QLatin1Char('\n')));
    return ExitOk;
}

} // namespace

int runDbPush(const QStringList &args)
{
    return push(args);
}

int runDbStudy(const QStringList &args)
{
    return studies(args);
}

} // namespace sare::cli
