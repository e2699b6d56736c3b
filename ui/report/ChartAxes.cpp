#include "ui/report/ChartAxes.h"

#include <QFontMetricsF>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace sare::report {

// Point sizes scale with the device's resolution by themselves.
QFont chartFont(double sizePt, bool bold)
{
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setStyleHint(QFont::SansSerif);
    f.setPointSizeF(sizePt);
    f.setBold(bold);
    return f;
}

double niceStep(double range, int ticks)
{
    const double raw = range / std::max(1, ticks);
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    // No 2.5: its labels would need a decimal more than the step's magnitude gives (tickLabel),
    // and an axis read 0, 3, 5, 8, 10.
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (raw <= m * magnitude)
            return m * magnitude;
    return 10.0 * magnitude;
}

QString tickLabel(double v, double step)
{
    const int decimals = std::max(0, int(-std::floor(std::log10(step) + 1e-9)));
    return QString::number(v, 'f', decimals);
}

Axes drawYAxis(QPainter &p, const QRectF &rect, double unit, double low, double high, const QString &label,
               const QString &title)
{
    Axes a;
    if (!(high > low))
        high = low + 1.0;
    a.step = niceStep(high - low, 5);
    a.yLow = std::floor(low / a.step) * a.step;
    a.yHigh = std::ceil(high / a.step) * a.step;
    const QFont tickFont = chartFont(7);
    const QFontMetricsF fm(tickFont, p.device());
    double labelWidth = 0.0;
    for (double v = a.yLow; v <= a.yHigh + a.step / 2; v += a.step)
        labelWidth = std::max(labelWidth, fm.horizontalAdvance(tickLabel(v, a.step)));
    const double titleHeight = title.isEmpty() ? 0.0 : 14 * unit;
    a.plot = rect.adjusted(labelWidth + 18 * unit, titleHeight + 6 * unit, -4 * unit, -26 * unit);
    p.save();
    if (!title.isEmpty()) {
        p.setFont(chartFont(8.5, true));
        p.setPen(Qt::black);
        p.drawText(QRectF(rect.left(), rect.top(), rect.width(), titleHeight),
                   Qt::AlignLeft | Qt::AlignVCenter, title);
    }
    p.setFont(tickFont);
    for (double v = a.yLow; v <= a.yHigh + a.step / 2; v += a.step) {
        const double y = a.yOf(v);
        p.setPen(QPen(QColor(225, 225, 225), 0.5 * unit));
        p.drawLine(QPointF(a.plot.left(), y), QPointF(a.plot.right(), y));
        p.setPen(QColor(60, 60, 60));
        p.drawText(QRectF(rect.left() + 12 * unit, y - 6 * unit, labelWidth + 2 * unit, 12 * unit),
                   Qt::AlignRight | Qt::AlignVCenter, tickLabel(v, a.step));
    }
    p.setPen(QPen(QColor(60, 60, 60), 0.7 * unit));
    p.drawLine(a.plot.bottomLeft(), a.plot.topLeft());
    p.translate(rect.left() + 6 * unit, a.plot.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-a.plot.height() / 2, -6 * unit, a.plot.height(), 12 * unit), Qt::AlignCenter, label);
    p.restore();
    return a;
}

void drawErrorBar(QPainter &p, double x, double yLow, double yHigh, double halfWidth, double unit)
{
    p.setPen(QPen(Qt::black, 0.8 * unit));
    p.drawLine(QPointF(x, yLow), QPointF(x, yHigh));
    p.drawLine(QPointF(x - halfWidth, yLow), QPointF(x + halfWidth, yLow));
    p.drawLine(QPointF(x - halfWidth, yHigh), QPointF(x + halfWidth, yHigh));
}

void drawLegend(QPainter &p, QPointF at, double unit, const QList<QPair<QColor, QString>> &items)
{
    p.save();
    p.setFont(chartFont(7.5));
    const QFontMetricsF fm(p.font(), p.device());
    for (const auto &[color, text] : items) {
        p.fillRect(QRectF(at.x(), at.y() + 2 * unit, 10 * unit, 7 * unit), color);
        p.setPen(Qt::black);
        p.drawText(QPointF(at.x() + 14 * unit, at.y() + 8.5 * unit), text);
        at.rx() += 14 * unit + fm.horizontalAdvance(text) + 14 * unit;
    }
    p.restore();
}

} // namespace sare::report
