// The pooled study report of `sare report --study` (docs/reports.md, "Pooled reports"): each
// session's latest stored result (core/study/StudyReportSource), pooled by core/report's
// poolTrialResults, printed through the single-session report's renderer and writers with the
// site column and the per-site breakdown. The study database is only read.
#include "app/cli/PooledReport.h"

#include "SareVersion.h"
#include "app/cli/CommandLine.h"
#include "app/cli/Output.h"
#include "app/cli/SafeOutputFile.h"

#include "core/report/PooledTrialResult.h"
#include "core/report/TrialResultCsv.h"
#include "core/report/TrialResultJson.h"
#include "core/storage/DatabaseLocation.h"
#include "core/storage/StudioDatabase.h"
#include "core/study/StudyReportSource.h"
#include "ui/report/EfficiencyReportPdf.h"
#include "ui/report/PooledReportTables.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <stdexcept>

namespace sare::cli {

namespace {

std::runtime_error failure(const QString &message)
{
    return std::runtime_error(message.toStdString());
}

study::StudyReportSources loadSources(const StudyReportOptions &o)
{
    if (!storage::databaseExists(o.db))
        throw failure(QStringLiteral("%1: no such database").arg(o.db));
    QString error;
    const auto db = storage::StudioDatabase::openReadOnly(o.db, &error);
    if (!db)
        throw failure(error);
    std::optional<study::StudyReportSources> sources =
        study::loadStudyReportSources(*db, o.study, o.sites, &error);
    if (!sources)
        throw failure(QStringLiteral("%1: %2").arg(storage::databaseDisplayName(o.db), error));
    return std::move(*sources);
}

QStringList skippedLines(const study::StudyReportSources &s)
{
    QStringList lines;
    for (const study::SkippedStudySession &k : s.skipped)
        lines << study::skippedSessionText(k);
    return lines;
}

// results.json: the pooled result, then "study", "sites" (each site's sessions, subjects and own
// group), "sessions" (the sources with their site and uid) and "skipped_sessions".
QJsonObject pooledJson(const report::PooledTrialResult &p, const study::StudyReportSources &s)
{
    QJsonObject out = report::toJson(p.pooled);
    QJsonArray sites;
    for (const report::SiteBreakdown &b : p.sites) {
        QJsonArray sessions;
        for (qint64 id : b.sessions)
            sessions.append(id);
        sites.append(
            QJsonObject{{"site", b.site},
                        {"sessions", sessions},
                        {"subjects", b.subjects},
                        {"group", b.group ? QJsonValue(report::groupJson(*b.group)) : QJsonValue()}});
    }
    QJsonArray sessions;
    for (const report::PooledSession &ps : p.sessions)
        sessions.append(QJsonObject{{"site", ps.site},
                                    {"session", ps.sessionId},
                                    {"uid", ps.uid},
                                    {"protocol", ps.protocol},
                                    {"subjects", ps.subjects}});
    QJsonArray skipped;
    for (const study::SkippedStudySession &k : s.skipped)
        skipped.append(
            QJsonObject{{"site", k.site}, {"session", k.sessionId}, {"uid", k.uid}, {"reason", k.reason}});
    out.insert("study", s.study.name);
    out.insert("sites", sites);
    out.insert("sessions", sessions);
    out.insert("skipped_sessions", skipped);
    return out;
}

report::CsvSites csvSites(const report::PooledTrialResult &p)
{
    report::CsvSites sites;
    for (std::size_t i = 0; i < p.origin.size() && i < p.pooled.subjects.size(); ++i)
        sites.subjects.insert(p.pooled.subjects[i].subject, {p.origin[i].site, p.origin[i].subject});
    for (const report::SiteBreakdown &b : p.sites)
        sites.groups.emplace_back(b.site, b.group);
    return sites;
}

QString siteText(const report::PooledTrialResult &p)
{
    const report::ReportTable t = report::PooledReportText::siteTable(p);
    QString text = t.title + QLatin1Char('\n');
    for (const QStringList &row : t.rows) {
        QStringList measures;
        for (int c = 3; c < row.size(); ++c)
            measures << QStringLiteral("%1 %2").arg(
                t.headers[c], QString(row[c]).replace(QLatin1Char('\n'), QLatin1Char(' ')));
        text +=
            QStringLiteral("  %1 (sessions %2, n %3): %4\n").arg(row[0], row[1], row[2], measures.join("; "));
    }
    return text;
}

void writeFile(const QString &path, const QStringList &inputs, bool force, const QByteArray &bytes)
{
    SafeOutputFile file(path, inputs, force);
    file.write(bytes);
    file.commit();
}

} // namespace

void readStudyOptions(const CommandLine &cl, QString &study, QStringList &sites)
{
    if (cl.has(QStringLiteral("session")) || cl.flag(QStringLiteral("recompute")))
        throw UsageError(QStringLiteral("--study pools stored results: not with --session or --recompute"));
    study = cl.requiredText(QStringLiteral("study")).trimmed();
    if (study.isEmpty())
        throw UsageError(QStringLiteral("--study needs a study name"));
    for (const QString &site : cl.values(QStringLiteral("site"))) {
        if (site.trimmed().isEmpty())
            throw UsageError(QStringLiteral("--site needs a site name"));
        if (!sites.contains(site.trimmed()))
            sites << site.trimmed();
    }
}

int reportStudy(const StudyReportOptions &o, QElapsedTimer &clock)
{
    const QDir dir(o.outDir);
    const QString pdfPath = dir.filePath(QStringLiteral("report.pdf"));
    const QString csvPath = dir.filePath(QStringLiteral("results.csv"));
    const QString jsonPath = dir.filePath(QStringLiteral("results.json"));
    const QStringList inputs = storage::isDatabaseUrl(o.db) ? QStringList() : QStringList{o.db};
    for (const QString &path : {pdfPath, csvPath, jsonPath})
        SafeOutputFile::check(path, inputs, o.force);

    const study::StudyReportSources sources = loadSources(o);
    const QStringList skipped = skippedLines(sources);
    for (const QString &line : skipped)
        std::fprintf(stderr, "sare report: skipped %s\n", qPrintable(line));
    if (sources.sources.empty())
        throw failure(
            QStringLiteral("study %1%2 has no session with a stored result%3")
                .arg(sources.study.name,
                     o.sites.isEmpty() ? QString() : QStringLiteral(" (sites %1)").arg(o.sites.join(", ")),
                     skipped.isEmpty() ? QString() : QStringLiteral(": ") + skipped.join("; ")));
    report::PooledTrialResult pooled;
    try {
        pooled = report::poolTrialResults(sources.sources);
    } catch (const std::invalid_argument &e) {
        throw failure(QStringLiteral("study %1: %2").arg(sources.study.name, QString::fromUtf8(e.what())));
    }

    report::ReportContext context;
    context.softwareVersion = QStringLiteral(SARE_VERSION_FULL);
    context.source =
        QStringLiteral("%1, study %2").arg(storage::databaseDisplayName(o.db), sources.study.name);
    context.pageSize = o.pageSize;
    context.pooled = &pooled;
    context.pooledSource = {sources.study.name, o.sites, skipped};
    const report::RenderedReport pdf = report::renderEfficiencyReport(pooled.pooled, context);
    if (!QDir().mkpath(o.outDir))
        throw failure(QStringLiteral("cannot create %1").arg(o.outDir));
    const QJsonObject resultJson = pooledJson(pooled, sources);
    writeFile(jsonPath, inputs, o.force, QJsonDocument(resultJson).toJson());
    writeFile(csvPath, inputs, o.force, report::toCsv(pooled.pooled, csvSites(pooled)));
    writeFile(pdfPath, inputs, o.force, pdf.pdf);
    const double seconds = double(clock.nsecsElapsed()) * 1e-9;
    if (o.json) {
        printJson({{QStringLiteral("input"), context.source},
                   {QStringLiteral("study"), sources.study.name},
                   {QStringLiteral("pdf"), QFileInfo(pdfPath).absoluteFilePath()},
                   {QStringLiteral("pages"), pdf.pages},
                   {QStringLiteral("pdf_bytes"), double(pdf.pdf.size())},
                   {QStringLiteral("csv"), QFileInfo(csvPath).absoluteFilePath()},
                   {QStringLiteral("results_json"), QFileInfo(jsonPath).absoluteFilePath()},
                   {QStringLiteral("seconds"), seconds},
                   {QStringLiteral("result"), resultJson}});
        return ExitOk;
    }
    QString text = QStringLiteral("study %1: %2 sessions of %3 sites pooled, %4 skipped\n")
                       .arg(sources.study.name)
                       .arg(pooled.sessions.size())
                       .arg(pooled.sites.size())
                       .arg(sources.skipped.size());
    text += efficiencyText(pooled.pooled);
    text += siteText(pooled);
    printText(text + QStringLiteral("wrote %1 (%2 pages), %3 and %4 in %5 s")
                         .arg(pdfPath)
                         .arg(pdf.pages)
                         .arg(csvPath, jsonPath)
                         .arg(seconds, 0, 'f', 2));
    return ExitOk;
}

} // namespace sare::cli
