#include "ui/plot/AlignmentPlotTools.h"

#include <QLocale>
#include <QPen>
#include <QWheelEvent>
#include <qwt_plot.h>
#include <qwt_scale_div.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>

#include <algorithm>
#include <cmath>

namespace sare::ui {

namespace {
// Decimals that show a step exactly (0.25 -> 2, 5 -> 0), at most 3 (1 ms, the offset's unit).
int decimalsFor(double step)
{
    step = std::abs(step);
    int decimals = 0;
    while (decimals < 3 && std::abs(step - std::round(step)) > 1e-6 * std::max(1.0, step)) {
        step *= 10.0;
        ++decimals;
    }
    return decimals;
}

// Decimals that tell one pixel from the next on a scale map.
int decimalsForPixel(const QwtScaleMap &map)
{
    const double perPixel = std::abs(map.sDist() / std::max(1.0, std::abs(map.pDist())));
    if (!(perPixel > 0.0))
        return 0;
    return std::clamp(int(std::ceil(-std::log10(perPixel))), 0, 3);
}
} // namespace

QwtText SecondsScaleDraw::label(double value) const
{
    const QList<double> ticks = scaleDiv().ticks(QwtScaleDiv::MajorTick);
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
    if (std::abs(value) < 1e-9 * std::max(1.0, std::abs(step)))
        value = 0.0; // a tick at zero reached by adding steps: not "-0"
    return QLocale().toString(value, 'f', decimalsFor(step));
}

TimeAxisMagnifier::TimeAxisMagnifier(QWidget *canvas) : QwtPlotMagnifier(canvas)
{
    for (const QwtAxisId axis : {QwtAxis::YLeft, QwtAxis::YRight, QwtAxis::XTop})
        setAxisEnabled(axis, false);
    // Qwt's wheel factor is the range's ratio per step away from the user; this zooms in there,
    // as the wheel did before.
    setWheelFactor(1.0 / 0.85);
}

void TimeAxisMagnifier::widgetWheelEvent(QWheelEvent *event)
{
    m_anchorPx = event->position().x();
    QwtPlotMagnifier::widgetWheelEvent(event);
    m_anchorPx = std::numeric_limits<double>::quiet_NaN();
}

void TimeAxisMagnifier::rescale(double factor)
{
    QwtPlot *p = plot();
    factor = std::abs(factor);
    if (!p || std::isnan(m_anchorPx) || factor == 1.0 || factor == 0.0) {
        QwtPlotMagnifier::rescale(factor); // keys and the mouse: about the middle
        return;
    }
    const QwtScaleMap map = p->canvasMap(QwtAxis::XBottom);
    const double at = map.invTransform(m_anchorPx);
    p->setAxisScale(QwtAxis::XBottom, at - (at - map.s1()) * factor, at + (map.s2() - at) * factor);
    p->replot();
}

AlignmentPicker::AlignmentPicker(QWidget *canvas)
    : QwtPlotPicker(QwtAxis::XBottom, QwtAxis::YLeft, QwtPicker::NoRubberBand, QwtPicker::AlwaysOn, canvas)
{
}

void AlignmentPicker::setEmg(bool showsEmg, const QString &unit)
{
    m_showsEmg = showsEmg;
    m_emgUnit = unit;
}

QString AlignmentPicker::readout(const QPoint &canvasPos) const
{
    const QwtPlot *p = plot();
    if (!p)
        return {};
    const QwtScaleMap time = p->canvasMap(QwtAxis::XBottom);
    const QwtScaleMap strain = p->canvasMap(QwtAxis::YLeft);
    const QLocale locale;
    QString text = tr("%1 s, %2 %")
                       .arg(locale.toString(time.invTransform(canvasPos.x()), 'f', decimalsForPixel(time)),
                            locale.toString(strain.invTransform(canvasPos.y()), 'f', 1));
    if (m_showsEmg) {
        const double emg = p->canvasMap(QwtAxis::YRight).invTransform(canvasPos.y());
        const QString value = locale.toString(emg, 'g', 3);
        text += QStringLiteral(", ") + (m_emgUnit.isEmpty() ? value : tr("%1 %2").arg(value, m_emgUnit));
    }
    return text;
}

QwtText AlignmentPicker::trackerText(const QPoint &canvasPos) const
{
    QwtText text(readout(canvasPos));
    // Readable over the traces: the canvas' own colour behind the words.
    QColor veil = parentWidget() ? parentWidget()->palette().color(QPalette::Base) : QColor(Qt::white);
    veil.setAlphaF(0.8f);
    text.setBackgroundBrush(veil);
    text.setColor(trackerPen().color());
    text.setFont(trackerFont());
    return text;
}

} // namespace sare::ui
