#include "ui/plot/TimePlotStack.h"

#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>
#include <qcustomplot.h>

namespace sare::ui {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
int sideIndex(TimePlotStack::Side side)
{
    return side == TimePlotStack::Side::Left ? 0 : 1;
}
} // namespace

TimePlotStack::TimePlotStack(QWidget *parent) : QWidget(parent), m_cursorS(kNaN)
{
    setObjectName(QStringLiteral("timePlotStack"));
    m_plot = new QCustomPlot(this);
    m_plot->setObjectName(QStringLiteral("timePlotStackPlot"));
    m_plot->plotLayout()->clear();
    m_plot->plotLayout()->setRowSpacing(0);
    // Thin lines without antialiasing: 60 fps with every signal of a 10 s window on screen.
    m_plot->setNotAntialiasedElements(QCP::aeAll);
    m_plot->setNoAntialiasingOnDrag(true);
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    // One paint buffer, not two: the overlay layer would cost a second clear and blend per frame.
    m_plot->layer(QStringLiteral("overlay"))->setMode(QCPLayer::lmLogical);
    // Its buffer covers the whole area in the base colour (m_background): nothing beneath it needs
    // painting first.
    m_plot->setAttribute(Qt::WA_OpaquePaintEvent);
    m_plot->setMouseTracking(true);
    m_plot->installEventFilter(this);
    m_margins = new QCPMarginGroup(m_plot);
    m_plot->setBackground(Qt::NoBrush); // see addPane: the background is an item in the buffer
    connect(m_plot, &QCustomPlot::afterReplot, this, [this] { ++m_replots; });
    connect(m_plot, &QCustomPlot::mouseMove, this, [this](QMouseEvent *event) {
        if (m_panes.empty())
            return;
        const QCPAxisRect *rect = m_panes.front().rect;
        const double x = event->position().x();
        const double t =
            (x >= rect->left() && x <= rect->right()) ? rect->axis(QCPAxis::atBottom)->pixelToCoord(x) : kNaN;
        setCursorTime(t);
        Q_EMIT cursorMoved(t);
    });
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);
}

int TimePlotStack::addPane(const QString &leftLabel, const QString &rightLabel, int stretch)
{
    auto *rect = new QCPAxisRect(m_plot, true);
    const int row = m_plot->plotLayout()->rowCount();
    m_plot->plotLayout()->addElement(row, 0, rect);
    m_plot->plotLayout()->setRowStretchFactor(row, std::max(1, stretch));
    rect->setMarginGroup(QCP::msLeft | QCP::msRight, m_margins);
    if (!m_background) { // once the plot has an axis rect, which every item wants
        // The base colour painted into the plot's buffer rather than under it: the buffer is then
        // opaque, so showing it is a copy rather than a blend, and the widget needs no fill first.
        m_background = new QCPItemRect(m_plot);
        m_background->setLayer(QStringLiteral("background"));
        m_background->setClipToAxisRect(false);
        m_background->setPen(Qt::NoPen);
        m_background->setSelectable(false);
        for (QCPItemPosition *p : {m_background->topLeft, m_background->bottomRight})
            p->setType(QCPItemPosition::ptViewportRatio);
        m_background->topLeft->setCoords(0.0, 0.0);
        m_background->bottomRight->setCoords(1.0, 1.0);
    }
    rect->setRangeDrag(Qt::Horizontal);
    rect->setRangeZoom(Qt::Horizontal);
    rect->axis(QCPAxis::atTop)->setVisible(false);
    rect->axis(QCPAxis::atRight)->setVisible(!rightLabel.isEmpty());
    QCPAxis *time = rect->axis(QCPAxis::atBottom);
    connect(time, qOverload<const QCPRange &>(&QCPAxis::rangeChanged), this, [this, time](const QCPRange &r) {
        if (m_settingRange)
            return;
        m_settingRange = true;
        for (const Pane &p : m_panes)
            if (p.rect->axis(QCPAxis::atBottom) != time)
                p.rect->axis(QCPAxis::atBottom)->setRange(r);
        m_settingRange = false;
        Q_EMIT timeRangeChangedByUser(r.lower, r.upper);
    });

    Pane pane;
    pane.rect = rect;
    pane.hasRight = !rightLabel.isEmpty();
    pane.label[0] = leftLabel;
    pane.label[1] = rightLabel;
    addTitles(pane);
    pane.cursor = new QCPItemStraightLine(m_plot);
    pane.cursor->setClipAxisRect(rect);
    for (QCPItemPosition *p : {pane.cursor->point1, pane.cursor->point2})
        p->setAxes(time, rect->axis(QCPAxis::atLeft));
    pane.cursor->setVisible(false);
    if (!m_panes.empty()) // continue the time range of the panes above
        time->setRange(m_panes.front().rect->axis(QCPAxis::atBottom)->range());
    m_panes.push_back(pane);
    relabelTimeAxes();
    applyLook();
    return int(m_panes.size()) - 1;
}

int TimePlotStack::addBandPane(const QString &label)
{
    const int pane = addPane(label, {}, 1);
    Pane &p = m_panes[std::size_t(pane)];
    p.band = true;
    p.fixed[0] = true;
    p.title[0]->setVisible(false); // the intervals name themselves
    QCPAxis *left = p.rect->axis(QCPAxis::atLeft);
    left->setRange(0.0, 1.0);
    left->setTicks(false);
    left->setTickLabels(false);
    left->grid()->setVisible(false);
    return pane;
}

QCPAxis *TimePlotStack::valueAxis(int pane, Side side) const
{
    return m_panes[std::size_t(pane)].rect->axis(side == Side::Left ? QCPAxis::atLeft : QCPAxis::atRight);
}

int TimePlotStack::addSeries(int pane, Side side, const QString &name, const QColor &color,
                             Qt::PenStyle style)
{
    QCPGraph *graph =
        m_plot->addGraph(m_panes[std::size_t(pane)].rect->axis(QCPAxis::atBottom), valueAxis(pane, side));
    graph->setName(name);
    graph->setPen(QPen(color, 1, style));
    graph->setAdaptiveSampling(true);
    m_series.push_back({graph, pane, side});
    applyLook();
    return int(m_series.size()) - 1;
}

void TimePlotStack::setValueRange(int pane, Side side, double lower, double upper)
{
    m_panes[std::size_t(pane)].fixed[sideIndex(side)] = true;
    valueAxis(pane, side)->setRange(lower, upper);
}

void TimePlotStack::setMinimumSpan(int pane, Side side, double span)
{
    m_panes[std::size_t(pane)].minSpan[sideIndex(side)] = std::max(1e-9, span);
}

int TimePlotStack::addLevel(int pane, const QString &label, const QColor &color, Qt::PenStyle style,
                            bool below)
{
    const Pane &p = m_panes[std::size_t(pane)];
    Level level;
    level.line = new QCPItemStraightLine(m_plot);
    level.line->setClipAxisRect(p.rect);
    level.line->setPen(QPen(color, 2, style));
    level.text = new QCPItemText(m_plot);
    level.text->setClipAxisRect(p.rect);
    level.text->setColor(color);
    level.text->setPositionAlignment(Qt::AlignLeft | (below ? Qt::AlignTop : Qt::AlignBottom));
    for (QCPItemPosition *pos : {level.line->point1, level.line->point2, level.text->position})
        pos->setAxes(p.rect->axis(QCPAxis::atBottom), p.rect->axis(QCPAxis::atLeft));
    // Just right of the pane's titles, so the two never cover each other.
    level.text->position->setTypeX(QCPItemPosition::ptAbsolute);
    level.text->position->setParentAnchorX((p.hasRight ? p.title[1] : p.title[0])->topRight);
    level.pane = pane;
    level.below = below;
    m_levels.push_back(level);
    const int id = int(m_levels.size()) - 1;
    setLevel(id, kNaN, label);
    return id;
}

void TimePlotStack::setLevel(int id, double value, const QString &label)
{
    if (id < 0 || id >= int(m_levels.size()))
        return;
    Level &level = m_levels[std::size_t(id)];
    level.value = value;
    const bool shown = std::isfinite(value);
    level.line->setVisible(shown);
    level.text->setVisible(shown);
    level.text->setText(label);
    if (shown) {
        level.line->point1->setCoords(0.0, value);
        level.line->point2->setCoords(1.0, value);
        level.text->position->setCoords(fontMetrics().averageCharWidth(), value);
    }
}

double TimePlotStack::levelValue(int id) const
{
    return id >= 0 && id < int(m_levels.size()) ? m_levels[std::size_t(id)].value : kNaN;
}

bool TimePlotStack::isLevelShown(int id) const
{
    return id >= 0 && id < int(m_levels.size()) && m_levels[std::size_t(id)].line->visible();
}

void TimePlotStack::appendData(int series, std::span<const devices::LiveSample> samples)
{
    if (series < 0 || series >= int(m_series.size()))
        return;
    QCPGraph *graph = m_series[std::size_t(series)].graph;
    for (const devices::LiveSample &s : samples)
        graph->addData(s.timeS, s.value);
}

void TimePlotStack::replaceData(int series, std::span<const devices::LiveSample> samples)
{
    if (series < 0 || series >= int(m_series.size()))
        return;
    QVector<QCPGraphData> data;
    data.reserve(qsizetype(samples.size()));
    for (const devices::LiveSample &s : samples)
        data.push_back(QCPGraphData(s.timeS, s.value));
    m_series[std::size_t(series)].graph->data()->set(data, true);
}

void TimePlotStack::removeDataBefore(int series, double timeS)
{
    if (series >= 0 && series < int(m_series.size()))
        m_series[std::size_t(series)].graph->data()->removeBefore(timeS);
}

int TimePlotStack::pointCount(int series) const
{
    return series >= 0 && series < int(m_series.size()) ? m_series[std::size_t(series)].graph->dataCount()
                                                        : 0;
}

double TimePlotStack::valueAt(int series, double timeS) const
{
    if (series < 0 || series >= int(m_series.size()) || !std::isfinite(timeS))
        return kNaN;
    const QSharedPointer<QCPGraphDataContainer> data = m_series[std::size_t(series)].graph->data();
    const auto after = std::upper_bound(data->constBegin(), data->constEnd(), timeS,
                                        [](double t, const QCPGraphData &d) { return t < d.key; });
    return after == data->constBegin() ? kNaN : (after - 1)->value;
}

void TimePlotStack::setTimeRange(double t0S, double t1S)
{
    m_settingRange = true;
    for (const Pane &p : m_panes)
        p.rect->axis(QCPAxis::atBottom)->setRange(t0S, t1S);
    m_settingRange = false;
}

double TimePlotStack::timeFromS() const
{
    return m_panes.empty() ? 0.0 : m_panes.front().rect->axis(QCPAxis::atBottom)->range().lower;
}

double TimePlotStack::timeToS() const
{
    return m_panes.empty() ? 0.0 : m_panes.front().rect->axis(QCPAxis::atBottom)->range().upper;
}

void TimePlotStack::setCursorTime(double timeS)
{
    m_cursorS = timeS;
    for (const Pane &p : m_panes) {
        p.cursor->setVisible(std::isfinite(timeS));
        if (std::isfinite(timeS)) {
            p.cursor->point1->setCoords(timeS, 0.0);
            p.cursor->point2->setCoords(timeS, 1.0);
        }
    }
    if (isVisible())
        m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void TimePlotStack::rescale(int pane, Side side)
{
    const Pane &p = m_panes[std::size_t(pane)];
    if (p.fixed[sideIndex(side)])
        return;
    const QCPRange keys(timeFromS(), timeToS());
    bool found = false;
    QCPRange data;
    for (const Series &s : m_series) {
        if (s.pane != pane || s.side != side)
            continue;
        bool ok = false;
        const QCPRange r = s.graph->getValueRange(ok, QCP::sdBoth, keys);
        if (!ok)
            continue;
        data = found ? QCPRange(std::min(data.lower, r.lower), std::max(data.upper, r.upper)) : r;
        found = true;
    }
    if (!found)
        return;
    QCPAxis *axis = valueAxis(pane, side);
    const QCPRange current = axis->range();
    const double wanted = std::max(p.minSpan[sideIndex(side)], data.size() * 1.16);
    // The titles take the top of the pane: the data stay below them.
    const double titled = p.title[0]->visible() && p.rect->height() > 0
                              ? std::min(0.35, 1.2 * fontMetrics().height() / double(p.rect->height()))
                              : 0.0;
    const QCPRange usable(current.lower, current.upper - titled * current.size());
    // Hysteresis: keep the axis while the data fit and fill a fair part of it, so ticks
    // (and the tick labels' width) do not change every frame.
    if (usable.contains(data.lower) && usable.contains(data.upper) &&
        current.size() <= 2.5 * wanted / (1 - titled))
        return;
    const double lower = data.center() - wanted / 2;
    axis->setRange(lower, lower + wanted / (1.0 - titled));
}

void TimePlotStack::redraw()
{
    const int tickSpacing = 2 * fontMetrics().height(); // value labels never crowd a short pane
    for (int pane = 0; pane < paneCount(); ++pane) {
        const Pane &p = m_panes[std::size_t(pane)];
        if (!p.band)
            for (QCPAxis *axis : {p.rect->axis(QCPAxis::atLeft), p.rect->axis(QCPAxis::atRight)})
                axis->ticker()->setTickCount(std::clamp(p.rect->height() / tickSpacing, 2, 6));
        rescale(pane, Side::Left);
        if (p.linked) {
            const QCPRange left = p.rect->axis(QCPAxis::atLeft)->range();
            p.rect->axis(QCPAxis::atRight)
                ->setRange(p.linkOffset + p.linkFactor * left.lower,
                           p.linkOffset + p.linkFactor * left.upper);
        } else if (p.hasRight) {
            rescale(pane, Side::Right);
        }
    }
    placeLevelLabels();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

int TimePlotStack::plotAreaLeft(int pane) const
{
    return m_plot->mapTo(this, QPoint(m_panes[std::size_t(pane)].rect->left(), 0)).x();
}

int TimePlotStack::plotAreaRight(int pane) const
{
    return m_plot->mapTo(this, QPoint(m_panes[std::size_t(pane)].rect->right(), 0)).x();
}

QString TimePlotStack::paneLabel(int pane, Side side) const
{
    return m_panes[std::size_t(pane)].label[sideIndex(side)];
}

void TimePlotStack::linkRightAxis(int pane, double offset, double factor)
{
    Pane &p = m_panes[std::size_t(pane)];
    p.linked = std::isfinite(offset) && std::isfinite(factor) && factor != 0.0;
    p.linkOffset = offset;
    p.linkFactor = factor;
}

} // namespace sare::ui
