#include "ui/plot/StripChart.h"

#include <QVBoxLayout>
#include <cmath>
#include <limits>
#include <qcustomplot.h>

namespace sare::ui {

StripChart::StripChart(const QString &yLabel, QWidget *parent) : QWidget(parent)
{
    m_plot = new QCustomPlot(this);
    m_plot->setObjectName(QStringLiteral("stripChartPlot"));
    m_plot->yAxis->setLabel(yLabel);
    m_plot->xAxis->setLabel(tr("time (s)"));
    m_plot->legend->setVisible(false);
    m_plot->setNoAntialiasingOnDrag(true);
    m_plot->setNotAntialiasedElements(QCP::aeAll); // 60 fps with 10 s of 500 Hz data
    m_plot->axisRect()->setupFullAxesBox(true);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);
    setMinimumHeight(140);
}

int StripChart::addSeries(const QString &name, const QColor &color)
{
    QCPGraph *graph = m_plot->addGraph();
    graph->setName(name);
    graph->setPen(QPen(color, 1.5));
    graph->setAdaptiveSampling(true);
    m_graphs.push_back(graph);
    m_plot->legend->setVisible(m_graphs.size() > 1);
    return int(m_graphs.size()) - 1;
}

void StripChart::setWindowSeconds(double seconds)
{
    m_windowS = std::max(0.5, seconds);
}

void StripChart::setValueRange(double lower, double upper)
{
    m_fixedRange = true;
    m_plot->yAxis->setRange(lower, upper);
}

void StripChart::setReferenceLine(double value, const QString &label)
{
    if (!m_reference) {
        m_reference = new QCPItemStraightLine(m_plot);
        m_reference->setPen(QPen(QColor(200, 60, 60), 1, Qt::DashLine));
        m_referenceLabel = new QCPItemText(m_plot);
        m_referenceLabel->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
        m_referenceLabel->position->setTypeX(QCPItemPosition::ptAxisRectRatio);
        m_referenceLabel->setColor(QColor(200, 60, 60));
    }
    const bool visible = std::isfinite(value);
    m_reference->setVisible(visible);
    m_referenceLabel->setVisible(visible);
    if (visible) {
        m_reference->point1->setCoords(0, value);
        m_reference->point2->setCoords(1, value);
        m_referenceLabel->position->setCoords(0.01, value);
        m_referenceLabel->setText(label);
    }
}

void StripChart::append(int series, const std::vector<SeriesPoint> &points)
{
    if (series < 0 || series >= int(m_graphs.size()) || points.empty())
        return;
    QCPGraph *graph = m_graphs[std::size_t(series)];
    for (const SeriesPoint &p : points)
        graph->addData(p.timeS, p.value);
    m_latestS = std::max(m_latestS, points.back().timeS);
}

void StripChart::refresh()
{
    const double from = m_latestS - m_windowS;
    for (QCPGraph *graph : m_graphs)
        graph->data()->removeBefore(from - 0.5);
    m_plot->xAxis->setRange(from, m_latestS);
    if (!m_fixedRange) {
        bool found = false;
        QCPRange range;
        for (QCPGraph *graph : m_graphs) {
            bool ok = false;
            const QCPRange r = graph->getValueRange(ok, QCP::sdBoth, QCPRange(from, m_latestS));
            if (ok) {
                range = found ? QCPRange(std::min(range.lower, r.lower), std::max(range.upper, r.upper)) : r;
                found = true;
            }
        }
        if (found) {
            // A flat signal gets a readable span, not an axis of 1e-9 ticks.
            const double pad = std::max(0.5, range.size() * 0.08);
            m_plot->yAxis->setRange(range.lower - pad, range.upper + pad);
        }
    }
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void StripChart::clear()
{
    for (QCPGraph *graph : m_graphs)
        graph->data()->clear();
    m_latestS = 0.0;
    m_plot->replot();
}

int StripChart::pointCount(int series) const
{
    if (series < 0 || series >= int(m_graphs.size()))
        return 0;
    return m_graphs[std::size_t(series)]->dataCount();
}

double StripChart::lastValue(int series) const
{
    if (series < 0 || series >= int(m_graphs.size()) || m_graphs[std::size_t(series)]->dataCount() == 0)
        return std::numeric_limits<double>::quiet_NaN();
    return (m_graphs[std::size_t(series)]->data()->constEnd() - 1)->value;
}

} // namespace sare::ui
