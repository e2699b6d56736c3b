#pragma once
// An axis of named categories at 1, 2, ... n (a bar chart's slots): labels
// only at those values, ticks only there (QwtScaleDraw). A name may have
// several lines; they are centred under the tick.

#include <QStringList>
#include <qwt_scale_div.h>
#include <qwt_scale_draw.h>

namespace sare::ui {

class CategoryScaleDraw : public QwtScaleDraw {
public:
    explicit CategoryScaleDraw(QStringList names);

    QwtText label(double value) const override;
    double extent(const QFont &font) const override;
    // The division to set with QwtPlot::setAxisScaleDiv: the slots, half a slot of room at each end.
    QwtScaleDiv scaleDiv() const;

protected:
    void drawLabel(QPainter *painter, double value) const override;

private:
    QStringList m_names;
};

} // namespace sare::ui
