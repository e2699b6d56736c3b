#include "ui/report/FatigueFigure.h"

#include "ui/report/ChartAxes.h"
#include "ui/report/ReportPainting.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sare::report {

namespace {

struct Range {
    double low = 0.0;
    double high = 0.0;
    int maxLift = 1;
};

Range rangeOf(const std::vector<FatigueCurve> &curves)
{
    Range r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), 1};
    for (const FatigueCurve &c : curves)
        for (std::size_t i = 0; i < c.mean.size(); ++i) {
            const double sd = std::isfinite(c.sd[i]) ? c.sd[i] : 0.0;
            r.low = std::min(r.low, c.mean[i] - sd);
            r.high = std::max(r.high, c.mean[i] + sd);
            r.maxLift = std::max(r.maxLift, c.lift[i]);
        }
    if (!std::isfinite(r.low)) // no curves: an empty axis of a plausible MDF range
        return {50.0, 150.0, 1};
    const double margin = std::max(2.0, (r.high - r.low) * 0.08);
    r.low -= margin;
    r.high += margin;
    return r;
}

void paintPanel(QPainter &p, const QRectF &rect, double unit, const QString &title,
                const std::vector<const FatigueCurve *> &curves, const Range &range)
{
    const Axes a = drawYAxis(p, rect.adjusted(0, 0, 0, -12 * unit), unit, range.low, range.high,
                             ReportText::tr("MDF (Hz)"), title);
    // Lift 1 at the left edge, the last at the right; one lift: in the middle.
    const double span = std::max(1, range.maxLift - 1);
    const auto xOf = [&](double lift) {
        return range.maxLift > 1 ? a.plot.left() + a.plot.width() * (lift - 1.0) / span : a.plot.center().x();
    };
    p.save();
    p.setClipRect(a.plot.adjusted(-3 * unit, -3 * unit, 3 * unit, 3 * unit));
    for (const FatigueCurve *c : curves) {
        const QColor color = scenarioColor(c->scenario);
        const std::size_t n = c->mean.size();
        // The band only where a point has an SD (two subjects or more).
        QPainterPath band;
        bool open = false;
        const auto closeBand = [&](std::size_t end, std::size_t begin) {
            for (std::size_t k = end; k-- > begin;)
                band.lineTo(xOf(c->lift[k]), a.yOf(c->mean[k] - c->sd[k]));
            band.closeSubpath();
        };
        std::size_t begin = 0;
        for (std::size_t i = 0; i <= n; ++i) {
            const bool has = i < n && std::isfinite(c->sd[i]);
            if (has && !open) {
                band.moveTo(xOf(c->lift[i]), a.yOf(c->mean[i] + c->sd[i]));
                open = true;
                begin = i;
            } else if (has) {
                band.lineTo(xOf(c->lift[i]), a.yOf(c->mean[i] + c->sd[i]));
            } else if (open) {
                closeBand(i, begin);
                open = false;
            }
        }
        QColor fill = color;
        fill.setAlphaF(0.2);
        p.fillPath(band, fill);
        QPainterPath line;
        for (std::size_t i = 0; i < n; ++i) {
            const QPointF pt(xOf(c->lift[i]), a.yOf(c->mean[i]));
            if (i == 0)
                line.moveTo(pt);
            else
                line.lineTo(pt);
        }
        p.setPen(QPen(color, 1.2 * unit));
        p.drawPath(line);
        p.setBrush(color);
        for (std::size_t i = 0; i < n; ++i)
            p.drawEllipse(QPointF(xOf(c->lift[i]), a.yOf(c->mean[i])), 1.3 * unit, 1.3 * unit);
        p.setBrush(Qt::NoBrush);
    }
    p.setClipping(false);
    p.setPen(QPen(QColor(60, 60, 60), 0.7 * unit));
    p.drawLine(a.plot.bottomLeft(), a.plot.bottomRight());
    p.setFont(chartFont(7));
    // Every lift labelled up to 12 of them; beyond, steps of 2, 5, 10...
    const double step = range.maxLift <= 12 ? 1.0 : std::max(1.0, niceStep(double(range.maxLift - 1), 6));
    for (double lift = 1.0; lift <= range.maxLift + 1e-9; lift += step) {
        const double x = xOf(lift);
        p.drawLine(QPointF(x, a.plot.bottom()), QPointF(x, a.plot.bottom() + 3 * unit));
        p.drawText(QRectF(x - 15 * unit, a.plot.bottom() + 3 * unit, 30 * unit, 10 * unit), Qt::AlignCenter,
                   QString::number(lift, 'f', 0));
    }
    p.drawText(QRectF(a.plot.left(), a.plot.bottom() + 13 * unit, a.plot.width(), 10 * unit), Qt::AlignCenter,
               ReportText::tr("Lift number"));
    QList<QPair<QColor, QString>> legend;
    for (const FatigueCurve *c : curves)
        legend.append({scenarioColor(c->scenario),
                       ReportText::tr("%1 (n = %2)")
                           .arg(trial::isAssisted(c->scenario) ? ReportText::tr("assisted")
                                                               : ReportText::tr("unassisted"))
                           .arg(c->subjects)});
    if (legend.isEmpty())
        legend.append({QColor(200, 200, 200), ReportText::tr("no lifts with MDF")});
    drawLegend(p, QPointF(a.plot.left() + 4 * unit, rect.bottom() - 9 * unit), unit, legend);
    p.restore();
}

} // namespace

void paintFatigueFigure(QPainter &p, const QRectF &rect, double unit, const std::vector<FatigueCurve> &curves)
{
    const Range range = rangeOf(curves);
    const double gap = 14 * unit;
    const double w = (rect.width() - gap) / 2;
    for (int loaded = 0; loaded < 2; ++loaded) {
        std::vector<const FatigueCurve *> panel;
        for (const FatigueCurve &c : curves)
            if (trial::isLoaded(c.scenario) == bool(loaded))
                panel.push_back(&c);
        const QRectF pr(rect.left() + loaded * (w + gap), rect.top(), w, rect.height());
        paintPanel(p, pr, unit, loaded ? ReportText::tr("Loaded") : ReportText::tr("Unloaded"), panel, range);
    }
}

} // namespace sare::report
