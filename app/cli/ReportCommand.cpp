// sare report --input results.json|DIR --pdf OUT.pdf [--csv OUT.csv] [--json]:
// prints the efficiency report of a trial from its results.json (the model
// `sare trial run` wrote, read back by core/report), through the same
// renderer as the GUI's export (ui/report); --db FILE --session ID --out DIR
// the same from the result a recorded session stored in the studio database.
// Needs a QGuiApplication for the fonts: offscreenMain() makes one on the
// offscreen platform (for `sare trial` too, which writes report.pdf), so it
// runs without a display.
#include "SareVersion.h"
#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/EfficiencyText.h"
#include "app/cli/Output.h"
#include "app/cli/PooledReport.h"
#include "app/cli/SafeOutputFile.h"

#include "core/report/TrialResultCsv.h"
#include "core/report/TrialResultJson.h"
#include "core/storage/DatabaseLocation.h"
#include "core/storage/LocalFile.h"
#include "core/storage/StudioDatabase.h"
#include "core/storage/TrialStore.h"
#include "core/trialdb/SessionProvenance.h"
#include "core/trialdb/SessionReanalysis.h"
#include "ui/report/EfficiencyReportPdf.h"
#include "ui/report/ReportTables.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QGuiApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>

#include <cstdio>
#include <exception>
#include <stdexcept>

namespace sare::cli {

namespace {

const char *const kReportUsage = R"(usage: sare report --input results.json|DIR --pdf OUT.pdf [--csv OUT.csv]
                   [--page-size a4|letter] [--force] [--json]
       sare report --db FILE --session ID --out DIR [--recompute] [--page-size a4|letter]
                   [--force] [--json]
       sare report --db FILE|URL --study NAME [--site S]... --out DIR [--page-size a4|letter]
                   [--force] [--json]

Prints the assist efficiency report of a trial from the results.json that
`sare trial run` wrote (DIR: a trial output directory holding results.json):
a PDF (title, group and per-subject efficiency E by eq. 9 with the paper's
values for reference, the E bar chart, the subjects a paired t test needs for
80 % power per E measure, with sham runs the sham control E_sham per
measure, the envelope over the lift cycle per
scenario, the exclusions and the analysis settings) and, with --csv, the
same numbers as results.csv. With --db, the latest result a session of the
studio database FILE stored (`sare trial run --db`, `sare trial list` names
the sessions) goes to DIR/report.pdf, DIR/results.csv and DIR/results.json;
when an external EMG file was attached to one of its runs since that result
(`sare trial attach-emg`), or with --recompute, the session is analysed again
from its recordings and the new result is stored too. With --study, the
latest stored results of a study's sessions on its database (a file or a
postgresql:// URL), of every site or those named by --site, pooled: subjects
SITE/SUBJECT, a site column and a per-site table; sessions without a result
are listed as skipped.
No output replaces an existing file unless --force, and never the input.
--json prints the paths, the page count and the result model on stdout.)";

struct ReportOptions {
    QString input;
    QString pdf;
    QString csv;
    QString db; // with session and outDir instead of input, pdf and csv
    qint64 session = 0;
    QString outDir;
    QString study; // --db with --study: a pooled study report (PooledReportCommand.cpp)
    QStringList sites;
    QPageSize::PageSizeId pageSize = QPageSize::A4;
    bool force = false;
    bool json = false;
    bool recompute = false; // --db: analyse the recordings again even without a newer attachment
};

ReportOptions parse(const QStringList &args, bool &help)
{
    const CommandLine cl(args,
                         {QStringLiteral("input"), QStringLiteral("pdf"), QStringLiteral("csv"),
                          QStringLiteral("page-size"), QStringLiteral("db"), QStringLiteral("session"),
                          QStringLiteral("out"), QStringLiteral("study"), QStringLiteral("site")},
                         {QStringLiteral("force"), QStringLiteral("json"), QStringLiteral("help"),
                          QStringLiteral("recompute")});
    help = cl.flag(QStringLiteral("help"));
    ReportOptions o;
    if (help)
        return o;
    if (!cl.positional().isEmpty())
        throw UsageError(QStringLiteral("unexpected argument '%1'").arg(cl.positional().first()));
    if (cl.has(QStringLiteral("db"))) {
        for (const char *other : {"input", "pdf", "csv"})
            if (cl.has(QString::fromLatin1(other)))
                throw UsageError(
                    QStringLiteral("--db takes --session or --study, and --out, not --%1").arg(other));
        o.db = cl.requiredText(QStringLiteral("db"));
        if (o.db.trimmed().isEmpty())
            throw UsageError(QStringLiteral("--db needs a database file"));
        if (!readStudyOptions(cl, o.study, o.sites)) {
            if (!cl.has(QStringLiteral("session")))
                throw UsageError(
                    QStringLiteral("--db needs --session ID (sare trial list names them) or --study NAME"));
            o.session = cl.integer(QStringLiteral("session"), 0, 1, 1'000'000'000);
            o.recompute = cl.flag(QStringLiteral("recompute"));
        }
        o.outDir = cl.requiredText(QStringLiteral("out"));
    } else {
        for (const char *other : {"study", "site"})
            if (cl.has(QString::fromLatin1(other)))
                throw UsageError(QStringLiteral("--%1 goes with --db").arg(other));
        if (cl.flag(QStringLiteral("recompute")))
            throw UsageError(QStringLiteral("--recompute goes with --db"));
        o.input = cl.requiredText(QStringLiteral("input"));
        o.pdf = cl.requiredText(QStringLiteral("pdf"));
        o.csv = cl.text(QStringLiteral("csv"));
    }
    const QString page = cl.text(QStringLiteral("page-size"), QStringLiteral("a4")).toLower();
    if (page == QLatin1String("letter"))
        o.pageSize = QPageSize::Letter;
    else if (page != QLatin1String("a4"))
        throw UsageError(QStringLiteral("--page-size must be a4 or letter, got '%1'").arg(page));
    o.force = cl.flag(QStringLiteral("force"));
    o.json = cl.flag(QStringLiteral("json"));
    if (!o.csv.isEmpty() && QFileInfo(o.csv).absoluteFilePath() == QFileInfo(o.pdf).absoluteFilePath())
        throw UsageError(QStringLiteral("--pdf and --csv name the same file %1").arg(o.pdf));
    return o;
}

// `path`: where the bytes came from, for the messages.
report::TrialResult parseResult(const QByteArray &bytes, const QString &path)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &error);
    if (error.error != QJsonParseError::NoError)
        throw std::runtime_error(QStringLiteral("%1: not JSON (%2 at byte %3)")
                                     .arg(path, error.errorString())
                                     .arg(error.offset)
                                     .toStdString());
    if (!doc.isObject() || doc.object().value(QStringLiteral("format")).toString() != "sare-trial-result")
        throw std::runtime_error(
            QStringLiteral("%1: not a trial result (format \"sare-trial-result\")").arg(path).toStdString());
    try {
        return report::trialResultFromJson(doc.object());
    } catch (const std::invalid_argument &e) {
        throw std::runtime_error(
            QStringLiteral("%1: %2").arg(path, QString::fromUtf8(e.what())).toStdString());
    }
}

report::TrialResult readResult(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw std::runtime_error(
            QStringLiteral("cannot read %1: %2").arg(path, file.errorString()).toStdString());
    return parseResult(file.readAll(), path);
}

// The latest result the session stored (its results.json text), or a new one analysed from its
// recordings when an external EMG file was attached since (or when asked); throws naming the session.
report::TrialResult readSessionResult(const QString &dbPath, qint64 sessionId, bool recompute,
                                      QString *source)
{
    if (!storage::databaseExists(dbPath))
        throw std::runtime_error(QStringLiteral("%1: no such database").arg(dbPath).toStdString());
    QString error;
    // Read-only unless the session is analysed again, whose result is stored (docs/reports.md).
    const auto db = storage::StudioDatabase::openReadOnly(dbPath, &error);
    if (!db)
        throw std::runtime_error(error.toStdString());
    const storage::TrialStore store(*db);
    if (!store.session(sessionId))
        throw std::runtime_error(QStringLiteral("no session %1 in %2 (sare trial list names them)")
                                     .arg(sessionId)
                                     .arg(dbPath)
                                     .toStdString());
    const QList<storage::StoredResult> results = store.results(sessionId);
    const QDateTime latest = results.isEmpty() ? QDateTime() : results.last().computedUtc;
    const int newer = trialdb::attachmentsSince(store, sessionId, latest);
    if (recompute || newer > 0) {
        const auto writable = storage::StudioDatabase::open(dbPath, &error);
        if (!writable)
            throw std::runtime_error(error.toStdString());
        storage::TrialStore writableStore(*writable);
        const trialdb::SessionReanalysis again = trialdb::reanalyseSession(writableStore, sessionId);
        std::fprintf(
            stderr,
            "sare report: session %lld analysed again from its recordings (%d runs on attached EMG)\n",
            sessionId, again.externalEmgRuns);
        *source = QStringLiteral("%1, session %2, result %3")
                      .arg(storage::databaseDisplayName(dbPath))
                      .arg(sessionId)
                      .arg(again.resultId);
        return again.result;
    }
    if (results.isEmpty())
        throw std::runtime_error(
            QStringLiteral("session %1 in %2 has no result yet").arg(sessionId).arg(dbPath).toStdString());
    *source = QStringLiteral("%1, session %2, result %3")
                  .arg(storage::databaseDisplayName(dbPath))
                  .arg(sessionId)
                  .arg(results.last().id);
    return parseResult(results.last().json, QStringLiteral("session %1's result").arg(sessionId));
}

void writeFile(const QString &path, const QStringList &inputs, bool force, const QByteArray &bytes)
{
    SafeOutputFile file(path, inputs, force);
    file.write(bytes);
    file.commit();
}

// --db: DIR/report.pdf, results.csv and results.json of a recorded session.
int reportSession(const ReportOptions &o, QElapsedTimer &clock)
{
    const QDir dir(o.outDir);
    const QString pdfPath = dir.filePath(QStringLiteral("report.pdf"));
    const QString csvPath = dir.filePath(QStringLiteral("results.csv"));
    const QString jsonPath = dir.filePath(QStringLiteral("results.json"));
    const QStringList inputs{o.db};
    for (const QString &path : {pdfPath, csvPath, jsonPath})
        SafeOutputFile::check(path, inputs, o.force);
    report::ReportContext context;
    report::TrialResult result = readSessionResult(o.db, o.session, o.recompute, &context.source);
    context.softwareVersion = QStringLiteral(SARE_VERSION_FULL);
    context.pageSize = o.pageSize;
    {
        // The title block's trial date, operator, worker and parameter set, as the database holds them.
        QString error;
        const auto db = storage::StudioDatabase::openReadOnly(o.db, &error);
        if (db) {
            context.provenance = trialdb::sessionProvenance(*db, o.session);
            result.auditHead = trialdb::currentAuditHeadMark(*db); // docs/architecture.md, "Audit trail"
        }
    }
    const report::RenderedReport pdf = report::renderEfficiencyReport(result, context);
    if (!QDir().mkpath(o.outDir))
        throw std::runtime_error(QStringLiteral("cannot create %1").arg(o.outDir).toStdString());
    const QJsonObject resultJson = report::toJson(result);
    writeFile(jsonPath, inputs, o.force, QJsonDocument(resultJson).toJson());
    writeFile(csvPath, inputs, o.force, report::toCsv(result));
    writeFile(pdfPath, inputs, o.force, pdf.pdf);
    const double seconds = double(clock.nsecsElapsed()) * 1e-9;
    if (o.json)
        printJson({{QStringLiteral("input"), context.source},
                   {QStringLiteral("session"), double(o.session)},
                   {QStringLiteral("pdf"), QFileInfo(pdfPath).absoluteFilePath()},
                   {QStringLiteral("pages"), pdf.pages},
                   {QStringLiteral("pdf_bytes"), double(pdf.pdf.size())},
                   {QStringLiteral("csv"), QFileInfo(csvPath).absoluteFilePath()},
                   {QStringLiteral("results_json"), QFileInfo(jsonPath).absoluteFilePath()},
                   {QStringLiteral("seconds"), seconds},
                   {QStringLiteral("result"), resultJson}});
    else
        printText(efficiencyText(result) +
                  QStringLiteral("session %1: wrote %2 (%3 pages), %4 and %5 in %6 s")
                      .arg(o.session)
                      .arg(pdfPath)
                      .arg(pdf.pages)
                      .arg(csvPath, jsonPath)
                      .arg(seconds, 0, 'f', 2));
    return ExitOk;
}

} // namespace

int runReport(const QStringList &args)
{
    const QString usage = QString::fromUtf8(kReportUsage);
    ReportOptions o;
    try {
        bool help = false;
        o = parse(args, help);
        if (help) {
            printText(usage);
            return ExitOk;
        }
    } catch (const UsageError &e) {
        return usageFailure(e.message(), usage);
    }
    try {
        QElapsedTimer clock;
        clock.start();
        if (!o.study.isEmpty())
            return reportStudy({o.db, o.study, o.sites, o.outDir, o.pageSize, o.force, o.json}, clock);
        if (!o.db.isEmpty())
            return reportSession(o, clock);
        QString input = o.input;
        if (QFileInfo(input).isDir())
            input = QDir(input).filePath(QStringLiteral("results.json"));
        const QStringList inputs{input};
        // Every output is checked before any work, so a refused one leaves nothing behind.
        SafeOutputFile::check(o.pdf, inputs, o.force);
        if (!o.csv.isEmpty())
            SafeOutputFile::check(o.csv, inputs, o.force);
        const report::TrialResult result = readResult(input);
        report::ReportContext context;
        context.softwareVersion = QStringLiteral(SARE_VERSION_FULL);
        context.source = QFileInfo(input).absoluteFilePath();
        context.pageSize = o.pageSize;
        const report::RenderedReport pdf = report::renderEfficiencyReport(result, context);
        writeFile(o.pdf, inputs, o.force, pdf.pdf);
        if (!o.csv.isEmpty())
            writeFile(o.csv, inputs, o.force, report::toCsv(result));
        const double seconds = double(clock.nsecsElapsed()) * 1e-9;
        if (o.json) {
            printJson({{QStringLiteral("input"), context.source},
                       {QStringLiteral("pdf"), QFileInfo(o.pdf).absoluteFilePath()},
                       {QStringLiteral("pages"), pdf.pages},
                       {QStringLiteral("pdf_bytes"), double(pdf.pdf.size())},
                       {QStringLiteral("csv"),
                        o.csv.isEmpty() ? QJsonValue() : QFileInfo(o.csv).absoluteFilePath()},
                       {QStringLiteral("seconds"), seconds},
                       {QStringLiteral("result"), report::toJson(result)}});
        } else {
            printText(efficiencyText(result) +
                      QStringLiteral("wrote %1 (%2 pages)%3 in %4 s")
                          .arg(o.pdf)
                          .arg(pdf.pages)
                          .arg(o.csv.isEmpty() ? QString() : QStringLiteral(" and ") + o.csv)
                          .arg(seconds, 0, 'f', 2));
        }
        return ExitOk;
    } catch (const OutputFileError &e) {
        return runtimeFailure(e.message());
    } catch (const std::exception &e) {
        return runtimeFailure(QString::fromUtf8(e.what()));
    }
}

namespace {

QtMessageHandler g_previousHandler = nullptr;

// The offscreen QGuiApplication asks QStandardPaths for a runtime directory it
// never uses; without XDG_RUNTIME_DIR (a cron job, ssh without a login session)
// Qt warns on every `sare report` and `sare trial`. That one line is dropped;
// every other message goes where it went.
void withoutRuntimeDirNotice(QtMsgType type, const QMessageLogContext &context, const QString &message)
{
    if (type == QtWarningMsg && message.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR not set")))
        return;
    g_previousHandler(type, context, message);
}

} // namespace

int offscreenMain(int argc, char **argv)
{
    // Fonts need a QGuiApplication; the offscreen platform needs no display.
    qputenv("QT_QPA_PLATFORM", "offscreen");
    g_previousHandler = qInstallMessageHandler(withoutRuntimeDirNotice);
    // Read before QGuiApplication, which takes its own options (--session among them) out of argv.
    QStringList args;
    for (int i = 0; i < argc; ++i)
        args << storage::fileNameFromArgument(argv[i]); // names that are not UTF-8 too (LocalFile.h)
    QGuiApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("sare"));
    QCoreApplication::setOrganizationName(QStringLiteral("SARE Studio"));
    QCoreApplication::setApplicationVersion(QStringLiteral(SARE_VERSION));
    try {
        return args.value(1) == QLatin1String("trial") ? runTrial(args.mid(2)) : runReport(args.mid(2));
    } catch (const UsageError &e) {
        return usageFailure(e.message(), QStringLiteral("usage: sare %1 --help").arg(args.value(1)));
    } catch (const std::exception &e) {
        return runtimeFailure(QString::fromUtf8(e.what()));
    }
}

} // namespace sare::cli
