#include "ui/plot/TimePlotStack.h"

#include "ui/plot/LiveTraceCurve.h"
#include "ui/plot/PlotTrackerPicker.h"
#include "ui/plot/SampleSeriesData.h"
#include "ui/plot/ScrollingCanvas.h"
#include "ui/plot/TimePlotStackSides.h"
#include "ui/plot/TimeScaleDraw.h"

#include <QEvent>
#include <QMouseEvent>
#include <QPen>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_layout.h>
#include <qwt_plot_magnifier.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_textlabel.h>
#include <qwt_scale_map.h>
#include <qwt_scale_widget.h>

namespace sare::ui {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// "pressure (kPa)" → "kPa": what the tracker appends to a value.
QString unitOf(const QString &label)
{
    const qsizetype open = label.lastIndexOf(QLatin1Char('(')), close = label.lastIndexOf(QLatin1Char(')'));
    return open >= 0 && close > open ? label.mid(open + 1, close - open - 1) : QString();
}
} // namespace

TimePlotStack::TimePlotStack(QWidget *parent) : QWidget(parent), m_cursorS(kNaN)
{
    setObjectName(QStringLiteral("timePlotStack"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
}

TimePlotStack::~TimePlotStack() = default;

int TimePlotStack::addPane(const QString &leftLabel, const QString &rightLabel, int stretch)
{
    Pane pane;
    pane.plot = new QwtPlot(this);
    pane.plot->setObjectName(QStringLiteral("timePlotStackPane%1").arg(m_panes.size()));
    pane.plot->setAutoReplot(false);
    // A QwtPlot asks for room for every tick label of its axes; the stack decides instead.
    pane.plot->setMinimumSize(4 * fontMetrics().height(), 2 * fontMetrics().height());
    // Heights by stretch alone: a size hint that follows the tick labels would move the panes'
    // borders from frame to frame (and every pixel with them).
    pane.plot->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Ignored);
    auto *canvas = new ScrollingCanvas; // paints only the newest strip while the view follows
    canvas->setFrameStyle(QFrame::NoFrame);
    canvas->setMouseTracking(true);
    canvas->installEventFilter(this);
    pane.plot->setCanvas(canvas);
    pane.plot->plotLayout()->setCanvasMargin(0);
    pane.plot->plotLayout()->setAlignCanvasToScales(true);
    pane.plot->setAxisVisible(QwtAxis::YRight, true); // always: its width lines the panes up
    pane.plot->setAxisScaleDraw(QwtAxis::XBottom, new TimeScaleDraw);
    for (int axis = 0; axis < QwtAxis::AxisPositions; ++axis)
        pane.plot->setAxisAutoScale(axis, false);
    pane.hasRight = !rightLabel.isEmpty();
    pane.label[0] = leftLabel;
    pane.label[1] = rightLabel;
    pane.grid = new QwtPlotGrid;
    pane.grid->attach(pane.plot);
    addTitle(pane);
    pane.cursor = new QwtPlotMarker;
    pane.cursor->setLineStyle(QwtPlotMarker::VLine);
    pane.cursor->setZ(50.0);
    pane.cursor->setVisible(false);
    pane.cursor->attach(pane.plot);

    // The time axis only: a drag pans it, the wheel zooms it (forward zooms in).
    auto *panner = new QwtPlotPanner(canvas);
    panner->setOrientations(Qt::Horizontal);
    panner->setAxisEnabled(QwtAxis::YLeft, false);
    panner->setAxisEnabled(QwtAxis::YRight, false);
    auto *magnifier = new QwtPlotMagnifier(canvas);
    for (QwtAxisId axis : {QwtAxis::YLeft, QwtAxis::YRight, QwtAxis::XTop})
        magnifier->setAxisEnabled(axis, false);
    magnifier->setMouseButton(Qt::NoButton);
    magnifier->setZoomInKey(Qt::Key_unknown, Qt::NoModifier); // + and − stay the window's
    magnifier->setZoomOutKey(Qt::Key_unknown, Qt::NoModifier);
    magnifier->setWheelFactor(1.25);
    // The tracker: the time and the left axis's value under the mouse, in the pane's unit.
    new PlotTrackerPicker(canvas, [unit = unitOf(leftLabel)](const QPointF &at) {
        const QString value =
            unit.isEmpty() ? QString() : QStringLiteral(", %1 %2").arg(at.y(), 0, 'f', 1).arg(unit);
        return QStringLiteral("%1 s%2").arg(at.x(), 0, 'f', 2).arg(value);
    });

    const int index = int(m_panes.size());
    connect(pane.plot->axisWidget(QwtAxis::XBottom), &QwtScaleWidget::scaleDivChanged, this,
            [this, index] { userChangedTime(index); });
    static_cast<QVBoxLayout *>(layout())->addWidget(pane.plot, std::max(1, stretch));
    m_panes.push_back(pane);
    setPaneTimeRange(m_panes.back());
    relabelTimeAxes();
    applyLook();
    return index;
}

int TimePlotStack::addBandPane(const QString &label)
{
    const int pane = addPane(label, {}, 1);
    Pane &p = m_panes[std::size_t(pane)];
    p.band = true;
    p.fixed[0] = true;
    relabelTimeAxes();          // its minimum height
    p.title->setVisible(false); // the intervals name themselves
    p.grid->enableY(false);
    setValueAxis(p, Side::Left, 0.0, 1.0);
    applyLook();
    return pane;
}

int TimePlotStack::addSeries(int pane, Side side, const QString &name, const QColor &color,
                             Qt::PenStyle style)
{
    auto *curve = new LiveTraceCurve(name);
    auto *data = new SampleSeriesData;
    curve->setData(data);
    curve->setPen(QPen(color, 1, style));
    curve->setYAxis(axisOf(side));
    // Consecutive samples on one pixel column drawn as first, min, max, last: a 10 s window of
    // 500 Hz samples is at most 4 points per column, however many samples it holds.
    curve->setPaintAttribute(QwtPlotCurve::FilterPointsAggressive, true);
    curve->setPaintAttribute(QwtPlotCurve::ClipPolygons, true);
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, false);
    curve->setZ(20.0);
    curve->attach(m_panes[std::size_t(pane)].plot);
    data->setView(m_fromS, m_toS);
    m_series.push_back({curve, data, pane, side});
    applyLook();
    return int(m_series.size()) - 1;
}

int TimePlotStack::addLevel(int pane, const QString &label, const QColor &color, Qt::PenStyle style,
                            bool below)
{
    Level level;
    level.line = new QwtPlotMarker;
    level.line->setLineStyle(QwtPlotMarker::HLine);
    level.line->setLinePen(QPen(color, 2, style));
    // Over the traces, and drawn every frame rather than shifted with them: a dashed line that
    // moved a pixel at a time would smear solid.
    level.line->setZ(ScrollingCanvas::kOverlayZ);
    level.text = new QwtPlotMarker; // the label on its own: it sits just right of the titles
    level.text->setLineStyle(QwtPlotMarker::NoLine);
    level.text->setZ(ScrollingCanvas::kOverlayZ + 1.0); // stays put while the traces scroll
    for (QwtPlotMarker *m : {level.line, level.text})
        m->attach(m_panes[std::size_t(pane)].plot);
    level.pane = pane;
    level.below = below;
    m_levels.push_back(level);
    const int id = int(m_levels.size()) - 1;
    setLevel(id, kNaN, label);
    applyLook();
    return id;
}

void TimePlotStack::setLevel(int id, double value, const QString &label)
{
    if (id < 0 || id >= int(m_levels.size()))
        return;
    Level &level = m_levels[std::size_t(id)];
    const bool shown = std::isfinite(value);
    if (!(value == level.value) || shown != level.line->isVisible())
        invalidateCanvases();
    level.value = value;
    level.line->setVisible(shown);
    level.text->setVisible(shown);
    QwtText text = level.text->label();
    text.setText(label);
    level.text->setLabel(text);
    if (shown)
        level.line->setYValue(value);
}

double TimePlotStack::levelValue(int id) const
{
    return id >= 0 && id < int(m_levels.size()) ? m_levels[std::size_t(id)].value : kNaN;
}

bool TimePlotStack::isLevelShown(int id) const
{
    return id >= 0 && id < int(m_levels.size()) && m_levels[std::size_t(id)].line->isVisible();
}

void TimePlotStack::setSource(int series, SampleSource source)
{
    if (validSeries(series))
        m_series[std::size_t(series)].data->setSource(std::move(source));
    invalidateCanvases();
}

void TimePlotStack::appendData(int series, std::span<const devices::LiveSample> samples)
{
    if (!validSeries(series))
        return;
    SampleSeriesData *data = m_series[std::size_t(series)].data;
    data->held().insert(data->held().end(), samples.begin(), samples.end());
}

void TimePlotStack::replaceData(int series, std::span<const devices::LiveSample> samples)
{
    if (validSeries(series))
        m_series[std::size_t(series)].data->held().assign(samples.begin(), samples.end());
    invalidateCanvases();
}

void TimePlotStack::removeDataBefore(int series, double timeS)
{
    if (!validSeries(series))
        return;
    auto &held = m_series[std::size_t(series)].data->held();
    held.erase(held.begin(),
               std::lower_bound(held.begin(), held.end(), timeS,
                                [](const devices::LiveSample &s, double t) { return s.timeS < t; }));
    invalidateCanvases();
}

void TimePlotStack::invalidateCanvases()
{
    for (Pane &p : m_panes)
        static_cast<ScrollingCanvas *>(p.plot->canvas())->invalidate();
}

int TimePlotStack::scrolledFrames() const
{
    int n = 0;
    for (const Pane &p : m_panes)
        n += static_cast<const ScrollingCanvas *>(p.plot->canvas())->scrolledFrames();
    return n;
}

int TimePlotStack::wholeFrames() const
{
    int n = 0;
    for (const Pane &p : m_panes)
        n += static_cast<const ScrollingCanvas *>(p.plot->canvas())->wholeFrames();
    return n;
}

int TimePlotStack::pointCount(int series) const
{
    if (!validSeries(series))
        return 0;
    const SampleSeriesData *data = m_series[std::size_t(series)].data;
    return data->hasSource() ? int(data->size()) : data->heldCount();
}

double TimePlotStack::valueAt(int series, double timeS) const
{
    return validSeries(series) ? m_series[std::size_t(series)].data->valueAt(timeS) : kNaN;
}

void TimePlotStack::setTimeRange(double t0S, double t1S)
{
    m_fromS = t0S;
    m_toS = t1S;
    for (Pane &p : m_panes)
        setPaneTimeRange(p);
    for (Series &s : m_series)
        s.data->setView(t0S, t1S);
}

void TimePlotStack::setPaneTimeRange(Pane &pane)
{
    auto *draw = static_cast<TimeScaleDraw *>(pane.plot->axisScaleDraw(QwtAxis::XBottom));
    if (draw->setRange(m_fromS, m_toS))
        relabelTimeAxes();
    pane.plot->setAxisScale(QwtAxis::XBottom, m_fromS, m_toS);
}

void TimePlotStack::userChangedTime(int index)
{
    // Qwt says a scale changed at every replot that changes it; only a range this class did not
    // set (the panner's or the magnifier's) is the operator's.
    const QwtInterval shown = m_panes[std::size_t(index)].plot->axisScaleDiv(QwtAxis::XBottom).interval();
    const double tolerance = 1e-9 * std::max(1.0, std::abs(m_toS - m_fromS));
    if (std::abs(shown.minValue() - m_fromS) <= tolerance && std::abs(shown.maxValue() - m_toS) <= tolerance)
        return;
    setTimeRange(shown.minValue(), shown.maxValue());
    Q_EMIT timeRangeChangedByUser(m_fromS, m_toS);
}

void TimePlotStack::setCursorTime(double timeS)
{
    m_cursorS = timeS;
    for (const Pane &p : m_panes) {
        p.cursor->setVisible(std::isfinite(timeS));
        if (std::isfinite(timeS))
            p.cursor->setXValue(timeS);
        if (isVisible())
            p.plot->replot();
    }
}

QRect TimePlotStack::plotArea(int pane) const
{
    const QWidget *c = m_panes[std::size_t(pane)].plot->canvas();
    return QRect(c->mapTo(this, QPoint(0, 0)), c->size());
}

int TimePlotStack::plotAreaLeft(int pane) const
{
    return plotArea(pane).left();
}

int TimePlotStack::plotAreaRight(int pane) const
{
    return plotArea(pane).right();
}

QWidget *TimePlotStack::canvas(int pane) const
{
    return m_panes[std::size_t(pane)].plot->canvas();
}

QString TimePlotStack::paneLabel(int pane, Side side) const
{
    return m_panes[std::size_t(pane)].label[sideIndex(side)];
}

bool TimePlotStack::eventFilter(QObject *watched, QEvent *event)
{
    if (!m_panes.empty() && watched == m_panes.back().plot->canvas() && event->type() == QEvent::Paint)
        ++m_replots;
    for (std::size_t i = 0; i < m_panes.size(); ++i) {
        if (watched != m_panes[i].plot->canvas())
            continue;
        if (event->type() == QEvent::MouseMove) {
            const double t = canvasXToTime(int(i), static_cast<QMouseEvent *>(event)->position().x());
            setCursorTime(t);
            Q_EMIT cursorMoved(t);
        } else if (event->type() == QEvent::Leave && std::isfinite(m_cursorS)) {
            setCursorTime(kNaN);
            Q_EMIT cursorMoved(kNaN);
        }
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace sare::ui
