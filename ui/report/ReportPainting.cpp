#include "ui/report/ReportPainting.h"

#include "ui/report/ChartAxes.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace sare::report {

QColor scenarioColor(trial::TrialScenario scenario)
{
    switch (scenario) {
    case trial::TrialScenario::UnloadedUnassisted: return QColor(214, 120, 50);
    case trial::TrialScenario::LoadedUnassisted: return QColor(180, 60, 40);
    case trial::TrialScenario::UnloadedAssisted: return QColor(60, 140, 200);
    case trial::TrialScenario::UnloadedSham: return QColor(140, 140, 140);
    case trial::TrialScenario::LoadedSham: return QColor(90, 90, 90);
    case trial::TrialScenario::LoadedAssisted: break;
    }
    return QColor(30, 80, 160);
}

void paintEfficiencyBars(QPainter &p, const QRectF &rect, double unit, const std::vector<EfficiencyBar> &bars,
                         int groupSize)
{
    double low = 0.0;
    double high = 0.0;
    for (const EfficiencyBar &b : bars) {
        high = std::max(high, (b.paper.mean + b.paper.sd) * 100.0);
        if (b.trial) {
            const double sd = b.trial->sd.value_or(0.0);
            high = std::max(high, (b.trial->mean + sd) * 100.0);
            low = std::min(low, (b.trial->mean - sd) * 100.0);
        }
        for (double e : b.subjects) {
            high = std::max(high, e * 100.0);
            low = std::min(low, e * 100.0);
        }
    }
    const QRectF chart = rect.adjusted(0, 16 * unit, 0, 0);
    // Room above the highest bar, cap or circle for its value label (about 12 pt on a 200 pt chart).
    const Axes a =
        drawYAxis(p, chart, unit, low, high + (high - low) * 0.12, ReportText::tr("E (%)"), QString());
    p.save();
    p.setPen(QPen(QColor(60, 60, 60), 0.7 * unit));
    p.drawLine(QPointF(a.plot.left(), a.yOf(0)), QPointF(a.plot.right(), a.yOf(0)));
    const double slot = a.plot.width() / double(bars.size());
    const double barWidth = slot * 0.3;
    const QFont labelFont = chartFont(7);
    const QFont valueFont = chartFont(6.5);
    for (std::size_t i = 0; i < bars.size(); ++i) {
        const EfficiencyBar &b = bars[i];
        const double centre = a.plot.left() + slot * (double(i) + 0.5);
        const double xTrial = centre - barWidth * 0.55;
        const double xPaper = centre + barWidth * 0.55;
        const double radius = 1.8 * unit;
        // The value goes above everything drawn for its bar (the bar, its SD cap, the subjects'
        // circles, and the zero line of a negative E), on white, so nothing covers it.
        const auto label = [&](double x, double topValue, const QString &value) {
            p.setFont(valueFont);
            const QFontMetricsF fm(valueFont, p.device());
            const double w = fm.horizontalAdvance(value) + 2 * unit;
            const double h = fm.height();
            const QRectF box(x - w / 2, a.yOf(std::max(topValue, 0.0)) - radius - 1.5 * unit - h, w, h);
            p.fillRect(box, Qt::white);
            p.setPen(Qt::black);
            p.drawText(box, Qt::AlignCenter, value);
        };
        const auto bar = [&](double x, double mean, std::optional<double> sd, const QColor &color) {
            const QRectF r(QPointF(x - barWidth / 2, a.yOf(std::max(mean, 0.0))),
                           QPointF(x + barWidth / 2, a.yOf(std::min(mean, 0.0))));
            p.fillRect(r, color);
            if (sd)
                drawErrorBar(p, x, a.yOf(mean - *sd), a.yOf(mean + *sd), barWidth * 0.22, unit);
            return std::max(mean, mean + sd.value_or(0.0));
        };
        if (b.trial) {
            const auto sd = b.trial->sd ? std::optional(*b.trial->sd * 100.0) : std::nullopt;
            double top = bar(xTrial, b.trial->mean * 100.0, sd, kTrialBarColor);
            p.setPen(QPen(Qt::black, 0.5 * unit));
            p.setBrush(Qt::white);
            for (std::size_t k = 0; k < b.subjects.size(); ++k) {
                // Spread the subjects' points across the bar so equal values stay visible.
                const double spread =
                    b.subjects.size() > 1 ? double(k) / double(b.subjects.size() - 1) - 0.5 : 0.0;
                p.drawEllipse(QPointF(xTrial + spread * barWidth * 0.6, a.yOf(b.subjects[k] * 100.0)), radius,
                              radius);
                top = std::max(top, b.subjects[k] * 100.0);
            }
            p.setBrush(Qt::NoBrush);
            label(xTrial, top, ReportText::percent(b.trial->mean));
        }
        label(xPaper, bar(xPaper, b.paper.mean * 100.0, b.paper.sd * 100.0, kPaperBarColor),
              QStringLiteral("%1 %").arg(b.paper.mean * 100.0));
        p.setFont(labelFont);
        p.setPen(Qt::black);
        p.drawText(QRectF(centre - slot / 2, a.plot.bottom() + 3 * unit, slot, 22 * unit),
                   Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap,
                   ReportText::measureName(b.measure) + QLatin1Char('\n') +
                       ReportText::conditionName(b.measure));
    }
    drawLegend(
        p, QPointF(a.plot.left(), rect.top()), unit,
        {{kTrialBarColor, ReportText::tr("This trial, mean ± SD (n = %1; circles: subjects)").arg(groupSize)},
         {kPaperBarColor, ReportText::tr("Paper, mean ± SD (n = 3), for reference")}});
    p.restore();
}

void paintCyclePanel(QPainter &p, const QRectF &rect, double unit, const QString &title,
                     const std::vector<const CycleCurve *> &curves, double yMax, const QString &yLabel)
{
    const Axes a = drawYAxis(p, rect.adjusted(0, 0, 0, -12 * unit), unit, 0.0, yMax, yLabel, title);
    p.save();
    p.setClipRect(a.plot.adjusted(-unit, -unit, unit, unit));
    for (const CycleCurve *c : curves) {
        const std::size_t n = c->mean.size();
        if (n < 2)
            continue;
        const auto xOf = [&](std::size_t i) {
            return a.plot.left() + a.plot.width() * double(i) / double(n - 1);
        };
        QColor color = scenarioColor(c->scenario);
        if (c->sd.size() == n) {
            QPainterPath band;
            band.moveTo(xOf(0), a.yOf(c->mean[0] + c->sd[0]));
            for (std::size_t i = 1; i < n; ++i)
                band.lineTo(xOf(i), a.yOf(c->mean[i] + c->sd[i]));
            for (std::size_t i = n; i-- > 0;)
                band.lineTo(xOf(i), a.yOf(std::max(0.0, c->mean[i] - c->sd[i])));
            band.closeSubpath();
            QColor fill = color;
            fill.setAlphaF(0.22);
            p.fillPath(band, fill);
        }
        QPainterPath line;
        line.moveTo(xOf(0), a.yOf(c->mean[0]));
        for (std::size_t i = 1; i < n; ++i)
            line.lineTo(xOf(i), a.yOf(c->mean[i]));
        p.setPen(QPen(color, 1.2 * unit));
        p.drawPath(line);
    }
    p.setClipping(false);
    p.setPen(QPen(QColor(60, 60, 60), 0.7 * unit));
    p.drawLine(a.plot.bottomLeft(), a.plot.bottomRight());
    p.setFont(chartFont(7));
    for (int pct = 0; pct <= 100; pct += 25) {
        const double x = a.plot.left() + a.plot.width() * pct / 100.0;
        p.drawLine(QPointF(x, a.plot.bottom()), QPointF(x, a.plot.bottom() + 3 * unit));
        p.drawText(QRectF(x - 15 * unit, a.plot.bottom() + 3 * unit, 30 * unit, 10 * unit), Qt::AlignCenter,
                   QString::number(pct));
    }
    p.drawText(QRectF(a.plot.left(), a.plot.bottom() + 13 * unit, a.plot.width(), 10 * unit), Qt::AlignCenter,
               ReportText::tr("Lift cycle (%)"));
    QList<QPair<QColor, QString>> legend;
    for (const CycleCurve *c : curves)
        legend.append({scenarioColor(c->scenario),
                       ReportText::tr("%1 (n = %2)")
                           .arg(trial::isAssisted(c->scenario) ? ReportText::tr("assisted")
                                                               : ReportText::tr("unassisted"))
                           .arg(c->subjects)});
    drawLegend(p, QPointF(a.plot.left() + 4 * unit, rect.bottom() - 9 * unit), unit, legend);
    p.restore();
}

void paintLiftScatter(QPainter &p, const QRectF &rect, double unit, const QString &title,
                      const std::vector<LiftPoint> &points, const QString &yLabel)
{
    double high = 0.0;
    int maxLift = 1;
    for (const LiftPoint &pt : points) {
        high = std::max(high, pt.value);
        maxLift = std::max(maxLift, pt.lift);
    }
    const Axes a = drawYAxis(p, rect.adjusted(0, 0, 0, -6 * unit), unit, 0.0, high * 1.05, yLabel, title);
    p.save();
    // One column per scenario; within it the lifts in order from left to right.
    const double slot = a.plot.width() / double(trial::kAllScenarios.size());
    const auto slotOf = [](trial::TrialScenario s) {
        return int(std::find(trial::kAllScenarios.begin(), trial::kAllScenarios.end(), s) -
                   trial::kAllScenarios.begin());
    };
    for (const LiftPoint &pt : points) {
        const double within = maxLift > 1 ? double(pt.lift - 1) / double(maxLift - 1) - 0.5 : 0.0;
        const double x = a.plot.left() + slot * (slotOf(pt.scenario) + 0.5 + within * 0.7);
        p.setPen(QPen(scenarioColor(pt.scenario), 0.8 * unit));
        p.drawEllipse(QPointF(x, a.yOf(pt.value)), 1.6 * unit, 1.6 * unit);
    }
    p.setPen(QPen(QColor(60, 60, 60), 0.7 * unit));
    p.drawLine(a.plot.bottomLeft(), a.plot.bottomRight());
    p.setFont(chartFont(7));
    for (trial::TrialScenario s : trial::kAllScenarios) {
        const double left = a.plot.left() + slot * slotOf(s);
        p.drawText(QRectF(left, a.plot.bottom() + 3 * unit, slot, 10 * unit), Qt::AlignCenter,
                   ReportText::scenarioTitle(s));
    }
    p.drawText(QRectF(a.plot.left(), a.plot.bottom() + 13 * unit, a.plot.width(), 10 * unit), Qt::AlignCenter,
               ReportText::tr("Scenario; within each, lifts 1 to %1 from left to right").arg(maxLift));
    p.restore();
}

QColor phaseSeriesColor(int series)
{
    static const QColor colors[] = {QColor(30, 80, 160), QColor(120, 165, 215), QColor(170, 70, 30),
                                    QColor(230, 150, 90)};
    return colors[std::clamp(series, 0, 3)];
}

void paintPhaseBars(QPainter &p, const QRectF &rect, double unit, const std::vector<PhaseBar> &bars)
{
    double low = 0.0, high = 10.0;
    for (const PhaseBar &b : bars)
        for (const auto &v : b.values)
            if (v) {
                high = std::max(high, (v->mean + v->sd.value_or(0.0)) * 100.0);
                low = std::min(low, (v->mean - v->sd.value_or(0.0)) * 100.0);
            }
    const QRectF chart = rect.adjusted(0, 16 * unit, 0, 0);
    const Axes a =
        drawYAxis(p, chart, unit, low, high + (high - low) * 0.12, ReportText::tr("E (%)"), QString());
    p.save();
    p.setPen(QPen(QColor(60, 60, 60), 0.7 * unit));
    p.drawLine(QPointF(a.plot.left(), a.yOf(0)), QPointF(a.plot.right(), a.yOf(0)));
    const double slot = a.plot.width() / double(std::max<std::size_t>(1, bars.size()));
    const double barWidth = slot * 0.8 / 4.0;
    const QFont valueFont = chartFont(6);
    const QFontMetricsF fm(valueFont, p.device());
    for (std::size_t i = 0; i < bars.size(); ++i) {
        const double left = a.plot.left() + slot * (double(i) + 0.1);
        for (int k = 0; k < 4; ++k) {
            const auto &v = bars[i].values[std::size_t(k)];
            const double x = left + barWidth * (k + 0.5);
            if (!v) {
                p.setFont(valueFont);
                p.setPen(QColor(90, 90, 90));
                p.drawText(QRectF(x - barWidth / 2, a.yOf(0) - fm.height() - unit, barWidth, fm.height()),
                           Qt::AlignCenter, ReportText::dash());
                continue;
            }
            const double mean = v->mean * 100.0;
            const QRectF r(QPointF(x - barWidth * 0.42, a.yOf(std::max(mean, 0.0))),
                           QPointF(x + barWidth * 0.42, a.yOf(std::min(mean, 0.0))));
            p.fillRect(r, phaseSeriesColor(k));
            double top = std::max(mean, 0.0);
            if (v->sd) {
                drawErrorBar(p, x, a.yOf(mean - *v->sd * 100.0), a.yOf(mean + *v->sd * 100.0),
                             barWidth * 0.18, unit);
                top = std::max(top, mean + *v->sd * 100.0);
            }
            const QString value = QString::number(mean, 'f', 1);
            const QRectF box(x - barWidth / 2, a.yOf(top) - 1.5 * unit - fm.height(), barWidth, fm.height());
            p.fillRect(box.adjusted(barWidth * 0.1, 0, -barWidth * 0.1, 0), Qt::white);
            p.setFont(valueFont);
            p.setPen(Qt::black);
            p.drawText(box, Qt::AlignCenter, value);
        }
        p.setFont(chartFont(7.5));
        p.setPen(Qt::black);
        p.drawText(QRectF(a.plot.left() + slot * double(i), a.plot.bottom() + 4 * unit, slot, 12 * unit),
                   Qt::AlignCenter, LiftDetailText::phaseName(bars[i].phase));
    }
    QList<QPair<QColor, QString>> legend;
    for (int k = 0; k < 4; ++k)
        legend.append({phaseSeriesColor(k), LiftDetailText::seriesName(k)});
    drawLegend(p, QPointF(a.plot.left(), rect.top()), unit, legend);
    p.restore();
}

} // namespace sare::report
