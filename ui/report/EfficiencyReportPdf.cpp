#include "ui/report/EfficiencyReportPdf.h"

#include "ui/report/FatigueFigure.h"
#include "ui/report/LiftDetailTables.h"
#include "ui/report/PdfPageFlow.h"
#include "ui/report/ReportFigureData.h"
#include "ui/report/ReportPainting.h"

#include <QBuffer>
#include <QGuiApplication>
#include <QPdfWriter>

#include <algorithm>
#include <stdexcept>

namespace sare::report {

namespace {

int groupSize(const TrialResult &r)
{
    return r.group ? int(r.group->subjects.size()) : 0;
}

QString joinedDistinct(const QStringList &items)
{
    QStringList distinct;
    for (const QString &i : items)
        if (!i.isEmpty() && !distinct.contains(i))
            distinct << i;
    return distinct.isEmpty() ? ReportText::tr("not recorded") : distinct.join(QStringLiteral(", "));
}

// Which trials these are: when, who ran them, of which worker with which stored parameter set
// (named by the audit trail's head at the start), and what was run again and why.
QList<QStringList> provenanceRows(const ReportProvenance &p)
{
    if (!p.known || p.trials.empty())
        return {};
    QStringList days, operators, workers, sets;
    QDateTime first, last;
    const bool several = p.trials.size() > 1;
    for (const TrialProvenance &t : p.trials) {
        if (t.started.isValid()) {
            first = first.isValid() ? std::min(first, t.started) : t.started;
            last = last.isValid() ? std::max(last, t.started) : t.started;
        }
        operators << t.operatorName;
        workers << (t.workerCode.isEmpty() ? ReportText::tr("%1 (anonymous subject)").arg(t.subject)
                                           : t.workerCode);
        const QString who =
            several ? (t.workerCode.isEmpty() ? t.subject : t.workerCode) + QStringLiteral(": ") : QString();
        if (t.parameterSetId)
            sets << who + ReportText::tr("\"%1\" (id %2); values as applied at audit trail seq %3")
                              .arg(t.parameterSetName.isEmpty() ? ReportText::tr("no longer stored")
                                                                : t.parameterSetName)
                              .arg(*t.parameterSetId)
                              .arg(t.auditSeq ? QString::number(*t.auditSeq) : ReportText::dash());
        else
            sets << who + ReportText::tr("none (the controller's values as they were)");
    }
    const QString format = QStringLiteral("yyyy-MM-dd HH:mm t");
    QString date = first.isValid() ? first.toLocalTime().toString(format) : ReportText::tr("not recorded");
    if (first.isValid() && last.toLocalTime().date() != first.toLocalTime().date())
        date += ReportText::tr(" to %1").arg(last.toLocalTime().toString(format));
    QStringList repeated;
    for (const RepeatedRun &r : p.repeated)
        repeated << ReportText::tr("%1 %2 run %3: %4")
                        .arg(r.subject, r.scenario)
                        .arg(r.attempt)
                        .arg(r.reason.isEmpty() ? ReportText::tr("no reason given") : r.reason);
    return {
        {ReportText::tr("Trial date"), date},
        {ReportText::tr("Operator"), joinedDistinct(operators)},
        {several ? ReportText::tr("Workers") : ReportText::tr("Worker"), workers.join(QStringLiteral("; "))},
        {several ? ReportText::tr("Parameter sets") : ReportText::tr("Parameter set"),
         sets.join(QStringLiteral("; "))},
        {ReportText::tr("Repeated runs"),
         repeated.isEmpty() ? ReportText::tr("none") : repeated.join(QLatin1Char('\n'))}};
}

void titleBlock(PdfPageFlow &flow, const TrialResult &result, const ReportContext &context)
{
    flow.title(context.pooled ? ReportText::tr("Assist efficiency report, pooled across sites")
                              : ReportText::tr("Assist efficiency report"));
    int lifts = 0;
    int included = 0;
    for (const SubjectResult &s : result.subjects)
        for (const ScenarioResult &r : s.scenarios) {
            lifts += int(r.lifts.size());
            included += r.includedLifts;
        }
    QList<QStringList> rows{
        {ReportText::tr("Protocol"), result.protocol.isEmpty() ? ReportText::dash() : result.protocol}};
    rows += provenanceRows(context.provenance);
    if (context.pooled)
        rows += PooledReportText::titleRows(*context.pooled, context.pooledSource);
    rows += QList<QStringList>{
        {ReportText::tr("Report generated"),
         context.generated.toString(QStringLiteral("yyyy-MM-dd HH:mm t"))},
        {ReportText::tr("Subjects"),
         ReportText::tr("%1 (%2 with both load conditions, in the group statistics)")
             .arg(result.subjects.size())
             .arg(groupSize(result))},
        {ReportText::tr("Lifts"), ReportText::tr("%1 of %2 included").arg(included).arg(lifts)},
        {ReportText::tr("Normalisation"), ReportText::normalisationName(result.normalisation)},
        {ReportText::tr("Software"), ReportText::tr("SARE Studio %1").arg(context.softwareVersion)},
    };
    if (!context.source.isEmpty())
        rows.append({ReportText::tr("Results file"), context.source});
    // The trail's head when the result was made (docs/architecture.md, "Audit trail"): a trail later
    // truncated below it is caught by `sare db verify --against` this report's results.json.
    if (result.auditHead)
        rows.append({ReportText::tr("Audit trail head"),
                     ReportText::tr("entry %1, MAC %2, studio database %3")
                         .arg(result.auditHead->seq)
                         .arg(result.auditHead->mac, result.auditHead->databaseId)});
    flow.keyValues(rows);
}

void barChart(PdfPageFlow &flow, const TrialResult &result)
{
    const double height = flow.pt(230);
    flow.heading(ReportText::tr("Figure 1. Assist efficiency E per measure and condition"), height);
    const QRectF r = flow.reserve(height);
    paintEfficiencyBars(flow.painter(), r, flow.pt(1), efficiencyBars(result), groupSize(result));
    flow.paragraph(
        ReportText::tr("Bars: mean ± SD across subjects; circles: each subject's E; grey: the paper's "
                       "group values (n = 3 subjects) for reference, not part of this trial."),
        7.5, QColor(60, 60, 60));
}

QString amplitudeLabel(const TrialResult &result)
{
    return result.normalisation == emg::NormalisationMethod::Mvc ? ReportText::tr("Envelope (× MVC)")
                                                                 : ReportText::tr("Envelope (signal unit)");
}

void envelopeFigure(PdfPageFlow &flow, const TrialResult &result)
{
    const std::vector<CycleCurve> curves = cycleCurves(result);
    const double height = flow.pt(190);
    if (curves.empty()) {
        flow.heading(ReportText::tr("Figure 2. Peak EMG of every included lift"), height);
        const QRectF r = flow.reserve(height);
        paintLiftScatter(flow.painter(), r, flow.pt(1), QString(), liftPoints(result, true),
                         result.normalisation == emg::NormalisationMethod::Mvc
                             ? ReportText::tr("Peak EMG (× MVC)")
                             : ReportText::tr("Peak EMG (signal unit)"));
        flow.paragraph(
            ReportText::tr("The result carries no envelopes over the lift cycle: each included lift's "
                           "peak EMG by lift number and scenario."),
            7.5, QColor(60, 60, 60));
        return;
    }
    flow.heading(ReportText::tr("Figure 2. EMG envelope over the normalised lift cycle"), height);
    const QRectF r = flow.reserve(height);
    double yMax = 0.0;
    for (const CycleCurve &c : curves)
        for (std::size_t i = 0; i < c.mean.size(); ++i)
            yMax = std::max(yMax, c.mean[i] + (c.sd.size() == c.mean.size() ? c.sd[i] : 0.0));
    const double gap = flow.pt(14);
    const double w = (r.width() - gap) / 2;
    for (int loaded = 0; loaded < 2; ++loaded) {
        std::vector<const CycleCurve *> panel;
        for (const CycleCurve &c : curves)
            if (trial::isLoaded(c.scenario) == bool(loaded))
                panel.push_back(&c);
        const QRectF pr(r.left() + loaded * (w + gap), r.top(), w, r.height());
        paintCyclePanel(flow.painter(), pr, flow.pt(1),
                        loaded ? ReportText::tr("Loaded") : ReportText::tr("Unloaded"), panel, yMax * 1.05,
                        amplitudeLabel(result));
    }
    flow.paragraph(
        ReportText::tr("Line: mean across subjects of each subject's mean envelope over its included "
                       "lifts, time normalised from lift start (0 %) to end (100 %); band: ± SD across "
                       "subjects (cf. the paper's Fig. 7a)."),
        7.5, QColor(60, 60, 60));
}

// Phase-resolved E (Figure 3), strain-bin E and the flags (docs/reports.md, "Per-lift analyses").
void liftDetailSection(PdfPageFlow &flow, const TrialResult &result)
{
    const std::vector<PhaseBar> bars = LiftDetailText::phaseBars(result);
    if (!bars.empty()) {
        const double height = flow.pt(170);
        flow.heading(ReportText::tr("Figure 3. Assist efficiency E by lift phase"), height);
        const QRectF r = flow.reserve(height);
        paintPhaseBars(flow.painter(), r, flow.pt(1), bars);
        flow.paragraph(ReportText::tr("Bars: mean ± SD across subjects of each subject's E in the phase; "
                                      "–: no E (no activity without the suit in that phase)."),
                       7.5, QColor(60, 60, 60));
    }
    flow.table(LiftDetailText::phaseTable(result));
    if (LiftDetailText::hasDetail(result)) {
        flow.table(LiftDetailText::strainBinTable(result));
        flow.table(LiftDetailText::flagTable(result));
    }
}

// MDF per lift (Figure 4), the slopes per run and the group's paired comparison (docs/reports.md,
// "Fatigue"); a result made without the spectral stage prints as before.
void fatigueSection(PdfPageFlow &flow, const TrialResult &result)
{
    if (!FatigueText::hasFatigue(result))
        return;
    const double height = flow.pt(190);
    flow.heading(ReportText::tr("Figure 4. Median frequency (MDF) of the EMG per lift"), height);
    const QRectF r = flow.reserve(height);
    paintFatigueFigure(flow.painter(), r, flow.pt(1), FatigueText::mdfCurves(result));
    flow.paragraph(
        ReportText::tr("Line: mean MDF across subjects of the included lifts with that number; band: "
                       "± SD across subjects (two or more). A muscle that tires shows a falling MDF."),
        7.5, QColor(60, 60, 60));
    flow.table(FatigueText::slopeTable(result));
    flow.table(FatigueText::comparisonTable(result));
}

int render(const TrialResult &result, const ReportContext &context, int totalPages, QByteArray &out)
{
    QBuffer buffer(&out);
    buffer.open(QIODevice::WriteOnly);
    QPdfWriter writer(&buffer);
    writer.setPageSize(QPageSize(context.pageSize));
    writer.setPageMargins(QMarginsF(0, 0, 0, 0));
    writer.setResolution(600);
    writer.setTitle(ReportText::tr("Assist efficiency report: %1").arg(result.protocol));
    writer.setCreator(ReportText::tr("SARE Studio %1").arg(context.softwareVersion));
    PageFrame frame;
    frame.headerLeft = ReportText::tr("SARE Studio · assist efficiency report");
    frame.headerRight =
        context.pooled ? ReportText::tr("Study %1").arg(context.pooledSource.study) : result.protocol;
    frame.footerLeft =
        ReportText::tr("Generated %1 · SARE Studio %2")
            .arg(context.generated.toString(QStringLiteral("yyyy-MM-dd HH:mm")), context.softwareVersion);
    frame.totalPages = totalPages;
    PdfPageFlow flow(writer, frame);
    titleBlock(flow, result, context);
    flow.table(ReportText::groupTable(result));
    barChart(flow, result);
    if (context.pooled) {
        flow.table(PooledReportText::subjectTable(*context.pooled));
        flow.table(PooledReportText::siteTable(*context.pooled));
    } else {
        flow.table(ReportText::subjectTable(result));
    }
    // The placebo control beside E, only when the trial ran it (docs/reports.md, "Sham control").
    if (const ReportTable sham = ReportText::shamTable(result); !sham.rows.isEmpty())
        flow.table(sham);
    flow.table(ReportText::sampleSizeTable(result));
    envelopeFigure(flow, result);
    flow.table(ReportText::scenarioTable(result));
    liftDetailSection(flow, result);
    fatigueSection(flow, result);
    flow.table(ReportText::exclusionTable(result));
    flow.table(ReportText::settingsTable(result));
    flow.finish();
    return flow.pageCount();
}

} // namespace

RenderedReport renderEfficiencyReport(const TrialResult &result, const ReportContext &context)
{
    if (!qobject_cast<QGuiApplication *>(QCoreApplication::instance()))
        throw std::runtime_error("the PDF report needs a QGuiApplication (fonts)");
    // The first pass counts the pages, so the second can print "Page i of N".
    RenderedReport report;
    QByteArray counting;
    const int pages = render(result, context, 0, counting);
    report.pages = render(result, context, pages, report.pdf);
    return report;
}

} // namespace sare::report
