// TimePlotStack's value axes: fixed or following the data in view (with
// hysteresis), a right axis linked to the left, and canvases lined up across
// panes; the rest of the class is in TimePlotStack.cpp.

#include "ui/plot/TimePlotStack.h"

#include "ui/plot/SampleSeriesData.h"
#include "ui/plot/TimePlotStackSides.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <qwt_interval.h>
#include <qwt_plot.h>
#include <qwt_plot_textlabel.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_map.h>

namespace sare::ui {

void TimePlotStack::setValueRange(int pane, Side side, double lower, double upper)
{
    m_panes[std::size_t(pane)].fixed[sideIndex(side)] = true;
    setValueAxis(m_panes[std::size_t(pane)], side, lower, upper);
}

void TimePlotStack::setValueAxis(Pane &pane, Side side, double lower, double upper)
{
    pane.lower[sideIndex(side)] = lower;
    pane.upper[sideIndex(side)] = upper;
    pane.plot->setAxisScale(axisOf(side), lower, upper);
}

void TimePlotStack::setMinimumSpan(int pane, Side side, double span)
{
    m_panes[std::size_t(pane)].minSpan[sideIndex(side)] = std::max(1e-9, span);
}

void TimePlotStack::rescale(int pane, Side side)
{
    Pane &p = m_panes[std::size_t(pane)];
    const int i = sideIndex(side);
    if (p.fixed[i])
        return;
    bool found = false;
    double lower = 0.0, upper = 0.0;
    for (const Series &s : m_series) {
        double lo = 0.0, hi = 0.0;
        if (s.pane != pane || s.side != side || !s.data->valueRange(m_fromS, m_toS, lo, hi))
            continue;
        lower = found ? std::min(lower, lo) : lo;
        upper = found ? std::max(upper, hi) : hi;
        found = true;
    }
    if (!found)
        return;
    const QwtInterval current(p.lower[i], p.upper[i]);
    const double wanted = std::max(p.minSpan[i], (upper - lower) * 1.16);
    // The titles take the top of the pane: the data stay below them.
    const int height = p.plot->canvas()->height();
    const double titled = p.title->isVisible() && height > 0
                              ? std::min(0.35, 1.2 * fontMetrics().height() / double(height))
                              : 0.0;
    const double usableUpper = current.maxValue() - titled * current.width();
    // Hysteresis: keep the axis while the data fit and fill a fair part of it, so ticks
    // (and the tick labels' width) do not change every frame.
    if (lower >= current.minValue() && upper <= usableUpper && current.width() <= 2.5 * wanted / (1 - titled))
        return;
    const double from = 0.5 * (lower + upper) - wanted / 2;
    setValueAxis(p, side, from, from + wanted / (1.0 - titled));
}

void TimePlotStack::redraw()
{
    // Value labels never crowd a short pane, and a short pane still gets three of them: Qwt's
    // step is the first 1, 2 or 5 that makes at most this many intervals.
    const double tickSpacing = 1.6 * fontMetrics().height();
    for (int pane = 0; pane < paneCount(); ++pane) {
        Pane &p = m_panes[std::size_t(pane)];
        const int ticks = std::clamp(int(p.plot->canvas()->height() / tickSpacing), 3, 8);
        if (!p.band)
            for (QwtAxisId axis : {QwtAxis::YLeft, QwtAxis::YRight})
                if (p.plot->axisMaxMajor(axis) != ticks)
                    p.plot->setAxisMaxMajor(axis, ticks);
        rescale(pane, Side::Left);
        if (p.linked) {
            setValueAxis(p, Side::Right, p.linkOffset + p.linkFactor * p.lower[0],
                         p.linkOffset + p.linkFactor * p.upper[0]);
        } else if (p.hasRight) {
            rescale(pane, Side::Right);
        }
    }
    alignCanvases();
    placeLevelLabels();
    for (Pane &p : m_panes)
        p.plot->replot();
}

void TimePlotStack::alignCanvases()
{
    // The value axes' extents are fixed (applyLook), but Qwt's layout also gives the bottom pane's
    // time labels and an axis's wider labels their room: widen the narrower axes until every
    // canvas starts and ends at the same x. Extents only grow, so this settles at once.
    if (m_panes.size() < 2 || !isVisible())
        return;
    int left = std::numeric_limits<int>::min(), right = std::numeric_limits<int>::max();
    for (int i = 0; i < paneCount(); ++i) {
        left = std::max(left, plotAreaLeft(i));
        right = std::min(right, plotAreaRight(i));
    }
    for (int i = 0; i < paneCount(); ++i) {
        QwtPlot *plot = m_panes[std::size_t(i)].plot;
        const int grow[2] = {left - plotAreaLeft(i), plotAreaRight(i) - right};
        bool changed = false;
        for (Side side : {Side::Left, Side::Right}) {
            if (grow[sideIndex(side)] <= 0)
                continue;
            QwtScaleDraw *draw = plot->axisScaleDraw(axisOf(side));
            draw->setMinimumExtent(draw->minimumExtent() + grow[sideIndex(side)]);
            changed = true;
        }
        if (changed)
            plot->updateLayout();
    }
}

double TimePlotStack::valueLower(int pane, Side side) const
{
    return m_panes[std::size_t(pane)].lower[sideIndex(side)];
}

double TimePlotStack::valueUpper(int pane, Side side) const
{
    return m_panes[std::size_t(pane)].upper[sideIndex(side)];
}

double TimePlotStack::valueToCanvasY(int pane, Side side, double value) const
{
    return m_panes[std::size_t(pane)].plot->canvasMap(axisOf(side)).transform(value);
}

double TimePlotStack::canvasXToTime(int pane, double x) const
{
    return m_panes[std::size_t(pane)].plot->canvasMap(QwtAxis::XBottom).invTransform(x);
}

void TimePlotStack::linkRightAxis(int pane, double offset, double factor)
{
    Pane &p = m_panes[std::size_t(pane)];
    p.linked = std::isfinite(offset) && std::isfinite(factor) && factor != 0.0;
    p.linkOffset = offset;
    p.linkFactor = factor;
}

} // namespace sare::ui
