#include "ui/plot/AlignmentPlotItems.h"

#include <qwt_scale_map.h>

#include <algorithm>
#include <cmath>

namespace sare::ui {

ShiftedTraceData::ShiftedTraceData(const DisplayTrace *trace) : m_trace(trace)
{
    bool any = false;
    for (double v : trace->values)
        if (std::isfinite(v)) {
            m_low = any ? std::min(m_low, v) : v;
            m_high = any ? std::max(m_high, v) : v;
            any = true;
        }
}

QRectF ShiftedTraceData::boundingRect() const
{
    if (m_trace->timesS.empty() || m_high < m_low)
        return QRectF(0.0, 0.0, -1.0, -1.0); // Qwt's "no extent"
    const double first = m_trace->timesS.front() + m_offsetS;
    return QRectF(first, m_low, m_trace->timesS.back() + m_offsetS - first, m_high - m_low);
}

void GappedCurve::drawSeries(QPainter *painter, const QwtScaleMap &xMap, const QwtScaleMap &yMap,
                             const QRectF &canvasRect, int from, int to) const
{
    const QwtSeriesData<QPointF> &series = *data();
    if (to < 0)
        to = int(series.size()) - 1;
    if (from > to)
        return;
    // The first sample left of the view and the first right of it, so lines reach the edges.
    const double left = std::min(xMap.s1(), xMap.s2()), right = std::max(xMap.s1(), xMap.s2());
    const auto firstAtOrAfter = [&series](int lo, int hi, double t) {
        while (lo < hi) {
            const int mid = lo + (hi - lo) / 2;
            if (series.sample(size_t(mid)).x() < t)
                lo = mid + 1;
            else
                hi = mid;
        }
        return lo;
    };
    from = std::max(from, firstAtOrAfter(from, to + 1, left) - 1);
    to = std::min(to, firstAtOrAfter(from, to + 1, right));
    for (const auto &[first, last] : m_finiteRuns)
        if (last >= from && first <= to)
            QwtPlotCurve::drawSeries(painter, xMap, yMap, canvasRect, std::max(first, from),
                                     std::min(last, to));
}

void GappedCurve::dataChanged()
{
    m_finiteRuns.clear();
    const QwtSeriesData<QPointF> &series = *data();
    int run = -1; // first sample of the finite stretch being gathered
    const int n = int(series.size());
    for (int i = 0; i < n; ++i) {
        const bool finite = std::isfinite(series.sample(size_t(i)).y());
        if (finite && run < 0)
            run = i;
        if (!finite && run >= 0) {
            m_finiteRuns.emplace_back(run, i - 1);
            run = -1;
        }
    }
    if (run >= 0)
        m_finiteRuns.emplace_back(run, n - 1);
    QwtPlotCurve::dataChanged();
}

} // namespace sare::ui
