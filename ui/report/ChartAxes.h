#pragma once
// The axes, error bars and legends the report's QPainter figures share (ReportPainting,
// FatigueFigure): a y axis with "nice" ticks (steps of 1, 2 or 5 x 10^k) and its label, sized in
// points through `unit` (device units per point) so figures read the same at any resolution.

#include <QColor>
#include <QFont>
#include <QList>
#include <QPair>
#include <QRectF>
#include <QString>

class QPainter;

namespace sare::report {

QFont chartFont(double sizePt, bool bold = false);
double niceStep(double range, int ticks);
QString tickLabel(double v, double step);

// The plot area inside a figure's rectangle after the axis labels, and the y mapping.
struct Axes {
    QRectF plot;
    double yLow = 0.0;
    double yHigh = 1.0;
    double step = 0.1;
    double yOf(double v) const { return plot.bottom() - (v - yLow) / (yHigh - yLow) * plot.height(); }
};

// Draws the y axis (grid, ticks, rotated label) and the title; leaves 26 pt below for an x axis.
Axes drawYAxis(QPainter &p, const QRectF &rect, double unit, double low, double high, const QString &label,
               const QString &title);
void drawErrorBar(QPainter &p, double x, double yLow, double yHigh, double halfWidth, double unit);
void drawLegend(QPainter &p, QPointF at, double unit, const QList<QPair<QColor, QString>> &items);

} // namespace sare::report
