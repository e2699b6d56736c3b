#include "ui/plot/CategoryScaleDraw.h"

#include <QFontMetricsF>
#include <QPainter>
#include <qwt_text.h>

#include <cmath>

namespace sare::ui {

CategoryScaleDraw::CategoryScaleDraw(QStringList names) : m_names(std::move(names))
{
    setTickLength(QwtScaleDiv::MinorTick, 0);
    setTickLength(QwtScaleDiv::MediumTick, 0);
}

QwtText CategoryScaleDraw::label(double value) const
{
    const double slot = std::round(value);
    if (std::abs(value - slot) > 1e-6 || slot < 1.0 || slot > double(m_names.size()))
        return QwtText();
    return QwtText(m_names[qsizetype(slot) - 1]);
}

double CategoryScaleDraw::extent(const QFont &font) const
{
    // Room under the last line, so its descenders are not on the widget's edge.
    return QwtScaleDraw::extent(font) + QFontMetricsF(font).descent() + 2.0;
}

void CategoryScaleDraw::drawLabel(QPainter *painter, double value) const
{
    // QwtScaleDraw::drawLabel draws the tick label with no alignment flags, which puts every
    // line of a multi-line name at the left; the same placement, centred.
    QwtText text = label(value);
    if (text.isEmpty())
        return;
    text.setRenderFlags(Qt::AlignHCenter | Qt::AlignTop);
    const QSizeF size = text.textSize(painter->font());
    painter->save();
    painter->setWorldTransform(labelTransformation(labelPosition(value), size), true);
    text.draw(painter, QRect(QPoint(0, 0), size.toSize()));
    painter->restore();
}

QwtScaleDiv CategoryScaleDraw::scaleDiv() const
{
    QList<double> positions;
    for (qsizetype i = 1; i <= m_names.size(); ++i)
        positions.append(double(i));
    return QwtScaleDiv(0.4, double(m_names.size()) + 0.6, QList<double>(), QList<double>(), positions);
}

} // namespace sare::ui
