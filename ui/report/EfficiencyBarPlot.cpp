#include "ui/report/EfficiencyBarPlot.h"

#include "ui/plot/CategoryScaleDraw.h"
#include "ui/plot/PlotTrackerPicker.h"
#include "ui/plot/PlotWidgetLook.h"
#include "ui/report/ReportPainting.h"

#include <QEvent>
#include <QVBoxLayout>
#include <qwt_column_symbol.h>
#include <qwt_interval_symbol.h>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_barchart.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_symbol.h>

#include <algorithm>
#include <cmath>

namespace sare::ui {

namespace {
constexpr double kOffset = 0.18; // the trial's bar left of the slot centre, the paper's right
constexpr double kWidth = 0.34;  // in slots

QwtPlotBarChart *barChart(QwtPlot *plot, const QColor &colour)
{
    auto *bars = new QwtPlotBarChart;
    // Bar widths in axis units, so the pair fills the same share of a slot at any size.
    bars->setLayoutPolicy(QwtPlotAbstractBarChart::ScaleSamplesToAxes);
    bars->setLayoutHint(kWidth);
    auto *column = new QwtColumnSymbol(QwtColumnSymbol::Box);
    column->setFrameStyle(QwtColumnSymbol::NoFrame);
    QPalette fill;
    fill.setColor(QPalette::Window, colour);
    column->setPalette(fill);
    bars->setSymbol(column);
    bars->attach(plot);
    return bars;
}

QwtPlotIntervalCurve *errorBars(QwtPlot *plot)
{
    auto *sd = new QwtPlotIntervalCurve;
    sd->setStyle(QwtPlotIntervalCurve::NoCurve);
    sd->setItemAttribute(QwtPlotItem::Legend, false);
    sd->attach(plot);
    return sd;
}

QStringList slotNames()
{
    QStringList names;
    for (const report::EfficiencyMeasure m : report::kEfficiencyMeasures)
        names << report::ReportText::measureName(m) + QLatin1Char('\n') +
                     report::ReportText::conditionName(m);
    return names;
}
} // namespace

EfficiencyBarPlot::EfficiencyBarPlot(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("efficiencyBarPlot"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_plot = new QwtPlot(this);
    m_plot->setObjectName(QStringLiteral("efficiencyBarQwtPlot"));
    layout->addWidget(m_plot);

    m_grid = new QwtPlotGrid;
    m_grid->enableX(false);
    m_grid->attach(m_plot);
    m_trial = barChart(m_plot, report::kTrialBarColor);
    m_paper = barChart(m_plot, report::kPaperBarColor);
    m_trialSd = errorBars(m_plot);
    m_paperSd = errorBars(m_plot);
    m_subjects = new QwtPlotCurve(tr("Subjects"));
    m_subjects->setStyle(QwtPlotCurve::NoCurve);
    m_subjects->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
    m_subjects->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    m_subjects->attach(m_plot);

    m_plot->setAxisTitle(QwtAxis::YLeft, tr("E (%)"));
    auto *categories = new CategoryScaleDraw(slotNames());
    const QwtScaleDiv division = categories->scaleDiv();
    m_plot->setAxisScaleDraw(QwtAxis::XBottom, categories);
    m_plot->setAxisScaleDiv(QwtAxis::XBottom, division);
    // The legend in a row of its own above the axes, so it never covers a bar.
    m_plot->insertLegend(new QwtLegend, QwtPlot::TopLegend);

    m_picker = new PlotTrackerPicker(m_plot->canvas(), [this](const QPointF &p) { return barTextAt(p.x()); });
    m_picker->setObjectName(QStringLiteral("efficiencyBarPicker"));
    restyle();
    setBars({}, 0);
}

void EfficiencyBarPlot::changeEvent(QEvent *event)
{
    QWidget::changeEvent(event);
    // m_picker is made last: before it, the constructor is still building what restyle() styles.
    if (m_picker && (event->type() == QEvent::PaletteChange || event->type() == QEvent::FontChange))
        restyle();
}

void EfficiencyBarPlot::restyle()
{
    const QPalette pal = palette();
    applyWidgetLook(*m_plot, pal, font());
    applyWidgetLook(*m_grid, pal);
    const QColor ink = pal.color(QPalette::WindowText);
    for (QwtPlotIntervalCurve *sd : {m_trialSd, m_paperSd}) {
        auto *whisker = new QwtIntervalSymbol(QwtIntervalSymbol::Bar);
        whisker->setWidth(9);
        whisker->setPen(ink, 1.2);
        sd->setSymbol(whisker);
    }
    m_subjects->setSymbol(
        new QwtSymbol(QwtSymbol::Ellipse, pal.color(QPalette::Base), QPen(ink, 1), QSize(6, 6)));
    m_plot->replot();
}

void EfficiencyBarPlot::setBars(const std::vector<report::EfficiencyBar> &bars, int groupSize)
{
    m_bars = bars;
    m_groupSize = groupSize;
    QVector<QPointF> trial, paper, subjects;
    QVector<QwtIntervalSample> trialSd, paperSd;
    double low = 0.0, high = 10.0;
    for (std::size_t i = 0; i < bars.size(); ++i) {
        const report::EfficiencyBar &b = bars[i];
        const double slot = double(i) + 1.0;
        const double paperMean = b.paper.mean * 100.0, paperSpread = b.paper.sd * 100.0;
        paper.append(QPointF(slot + kOffset, paperMean));
        paperSd.append(QwtIntervalSample(slot + kOffset, paperMean - paperSpread, paperMean + paperSpread));
        high = std::max(high, paperMean + paperSpread);
        if (b.trial) {
            const double mean = b.trial->mean * 100.0, spread = b.trial->sd.value_or(0.0) * 100.0;
            trial.append(QPointF(slot - kOffset, mean));
            trialSd.append(QwtIntervalSample(slot - kOffset, mean - spread, mean + spread));
            high = std::max(high, mean + spread);
            low = std::min(low, mean - spread);
        }
        for (std::size_t k = 0; k < b.subjects.size(); ++k) {
            const double spread = b.subjects.size() > 1
                                      ? (double(k) / double(b.subjects.size() - 1) - 0.5) * kWidth * 0.6
                                      : 0.0;
            subjects.append(QPointF(slot - kOffset + spread, b.subjects[k] * 100.0));
            high = std::max(high, b.subjects[k] * 100.0);
            low = std::min(low, b.subjects[k] * 100.0);
        }
    }
    m_trial->setSamples(trial);
    m_paper->setSamples(paper);
    m_trialSd->setSamples(trialSd);
    m_paperSd->setSamples(paperSd);
    m_subjects->setSamples(subjects);
    m_trial->setTitle(tr("This trial, mean ± SD (n = %1)").arg(groupSize));
    m_paper->setTitle(tr("Paper, mean ± SD (n = 3), for reference"));
    m_plot->setAxisScale(QwtAxis::YLeft, low * 1.1, high * 1.12);
    m_plot->replot();
}

QString EfficiencyBarPlot::barTextAt(double x) const
{
    const double slot = std::round(x);
    if (slot < 1.0 || slot > double(m_bars.size()))
        return QString();
    const report::EfficiencyBar &b = m_bars[std::size_t(slot) - 1];
    const QString name = tr("%1, %2").arg(report::ReportText::measureName(b.measure),
                                          report::ReportText::conditionName(b.measure));
    if (b.trial && std::abs(x - (slot - kOffset)) <= kWidth / 2.0)
        return tr("%1: this trial %2 (n = %3)")
            .arg(name, report::ReportText::percentMeanSd(*b.trial))
            .arg(m_groupSize);
    if (std::abs(x - (slot + kOffset)) <= kWidth / 2.0)
        return tr("%1: paper %2").arg(name, report::ReportText::paperMeanSd(b.measure));
    return QString();
}

} // namespace sare::ui
