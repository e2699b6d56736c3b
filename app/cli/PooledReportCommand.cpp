// The pooled study report of `sare report --study` (docs/reports.md, "Pooled reports"): each
// session's latest stored result (core/study/StudyReportSource), pooled by core/report's
// poolTrialResults, printed through the single-session report's renderer and writers with the
// site column and the per-site breakdown. The study database is only read.
#include "app/cli/PooledReport.h"

#include "SareVersion.h"
#include "app/cli/CommandLine.h"
#include "app/cli/EfficiencyText.h"
#include "app/cli/Output.h"
#include "app/cli/SafeOutputFile.h"

#include "core/report/PooledTrialResultWriters.h"
#include "core/storage/DatabaseLocation.h"
#include "core/study/StudyReportSource.h"
#include "ui/report/EfficiencyReportPdf.h"
#include "ui/report/PooledReportTables.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>

#include <stdexcept>

namespace sare::cli {

namespace {

std::runtime_error failure(const QString &message)
{
    return std::runtime_error(message.toStdString());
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

bool readStudyOptions(const CommandLine &cl, QString &study, QStringList &sites)
{
    if (!cl.has(QStringLiteral("study"))) {
        if (cl.has(QStringLiteral("site")))
            throw UsageError(QStringLiteral("--site goes with --study"));
        return false;
    }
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
    return true;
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

    QString error;
    const std::optional<study::StudyReport> built = study::buildStudyReport(o.db, o.study, o.sites, &error);
    if (!built)
        throw failure(error);
    const study::StudyReportSources &sources = built->sources;
    const report::PooledTrialResult &pooled = built->pooled;
    QStringList skipped;
    for (const study::SkippedStudySession &k : sources.skipped) {
        skipped << study::skippedSessionText(k);
        std::fprintf(stderr, "sare report: skipped %s\n", qPrintable(skipped.last()));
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
    const QJsonObject resultJson = study::studyReportJson(*built);
    writeFile(jsonPath, inputs, o.force, QJsonDocument(resultJson).toJson());
    writeFile(csvPath, inputs, o.force, report::pooledToCsv(pooled));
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
