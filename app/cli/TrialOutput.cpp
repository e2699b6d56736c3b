#include "app/cli/TrialOutput.h"

#include "SareVersion.h"
#include "app/cli/SafeOutputFile.h"

#ifdef SARE_HAS_REPORT_PDF
#include "ui/report/EfficiencyReportPdf.h"
#endif

#include <QDir>
#include <QFileInfo>

#include <cstdio>
#include <unistd.h>

namespace sare::cli {

namespace {

QString percent(const std::optional<double> &v)
{
    return v ? QStringLiteral("%1 %").arg(*v * 100.0, 0, 'f', 1) : QStringLiteral("-");
}

QString groupCell(const emg::MeasureResult &m)
{
    const auto &e = m.efficiency;
    return e.sd ? QStringLiteral("%1 ± %2 %").arg(e.mean * 100.0, 0, 'f', 1).arg(*e.sd * 100.0, 0, 'f', 1)
                : QStringLiteral("%1 %").arg(e.mean * 100.0, 0, 'f', 1);
}

QString resultRow(const QString &label, const QStringList &cells)
{
    QString row = QStringLiteral("%1").arg(label, -12);
    for (const QString &c : cells)
        row += QStringLiteral(" %1").arg(c, 14);
    return row + QLatin1Char('\n');
}

} // namespace

QString trialResultTable(const report::TrialResult &r)
{
    QString t = resultRow(QStringLiteral("E (eq. 9)"),
                          {QStringLiteral("peak loaded"), QStringLiteral("peak unloaded"),
                           QStringLiteral("iEMG loaded"), QStringLiteral("iEMG unloaded")});
    const auto part = [](const std::optional<emg::EfficiencyPair> &p, bool peak) -> std::optional<double> {
        if (!p)
            return std::nullopt;
        return peak ? p->peak : p->iemg;
    };
    for (const report::SubjectResult &s : r.subjects)
        t += resultRow(s.subject, {percent(part(s.loaded, true)), percent(part(s.unloaded, true)),
                                   percent(part(s.loaded, false)), percent(part(s.unloaded, false))});
    if (r.group)
        t += resultRow(QStringLiteral("mean ± SD"),
                       {groupCell(r.group->peakLoaded), groupCell(r.group->peakUnloaded),
                        groupCell(r.group->iemgLoaded), groupCell(r.group->iemgUnloaded)});
    t += resultRow(QStringLiteral("paper (N=3)"),
                   {QStringLiteral("32 ± 15 %"), QStringLiteral("22 ± 8.2 %"),
                    QStringLiteral("24.2 ± 13.6 %"), QStringLiteral("23.6 ± 9 %")});
    if (!r.exclusions.empty())
        t += r.exclusions.size() == 1
                 ? QStringLiteral("1 exclusion (see results.json)\n")
                 : QStringLiteral("%1 exclusions (see results.json)\n").arg(r.exclusions.size());
    return t;
}

void writeTrialFile(const QString &path, const QByteArray &bytes, bool force)
{
    SafeOutputFile file(path, {}, force);
    file.write(bytes);
    file.commit();
}

report::ReportProvenance provenanceOfRecords(const std::vector<trial::TrialRecord> &records,
                                             const QString &operatorName, const QDateTime &started)
{
    report::ReportProvenance out;
    out.known = true;
    for (const trial::TrialRecord &r : records) {
        report::TrialProvenance t;
        t.subject = r.subject;
        t.operatorName = operatorName;
        t.started = started;
        out.trials.push_back(t);
        for (const trial::ScenarioRun &run : r.runs)
            if (run.outcome == trial::RunOutcome::Repeated)
                out.repeated.push_back({r.subject, trial::scenarioName(run.scenario), run.attempt, run.note});
    }
    return out;
}

QString writeTrialReport(const report::TrialResult &result, const QString &dir, const QString &source,
                         bool force, const report::ReportProvenance &provenance)
{
#ifdef SARE_HAS_REPORT_PDF
    report::ReportContext context;
    context.softwareVersion = QStringLiteral(SARE_VERSION_FULL);
    context.source = source;
    context.provenance = provenance;
    const QString path = QDir(dir).filePath(QStringLiteral("report.pdf"));
    writeTrialFile(path, report::renderEfficiencyReport(result, context).pdf, force);
    return path;
#else
    Q_UNUSED(result);
    Q_UNUSED(dir);
    Q_UNUSED(source);
    Q_UNUSED(force);
    Q_UNUSED(provenance);
    return {};
#endif
}

TrialProgress::TrialProgress(int totalRuns) : m_totalRuns(totalRuns), m_terminal(isatty(fileno(stderr)) != 0)
{
}

void TrialProgress::operator()(const QString &line)
{
    const bool lift = line.contains(QStringLiteral(": lift "));
    if (!lift)
        ++m_runsDone;
    if (m_terminal) {
        const int width = 30,
                  filled = m_totalRuns > 0 ? std::min(width, width * m_runsDone / m_totalRuns) : width;
        std::fprintf(stderr, "\r[%s%s] %d/%d %-60s", QByteArray(filled, '#').constData(),
                     QByteArray(width - filled, '.').constData(), m_runsDone, m_totalRuns,
                     qPrintable(line.left(60)));
        if (m_runsDone == m_totalRuns && !lift)
            std::fprintf(stderr, "\n");
    } else if (!lift) {
        std::fprintf(stderr, "sare trial: %s\n", qPrintable(line));
    }
}

} // namespace sare::cli
