#pragma once
// A live trace's curve: the line is broken where a value is not finite (the
// commanded stroke is NaN while the controller holds or homes), where Qwt on
// its own would draw towards a NaN point. Each finite stretch of the samples
// asked for is drawn as its own line.

#include <cmath>
#include <qwt_plot_curve.h>
#include <qwt_series_data.h>

namespace sare::ui {

class LiveTraceCurve final : public QwtPlotCurve {
public:
    explicit LiveTraceCurve(const QString &title) : QwtPlotCurve(title) {}

    void drawSeries(QPainter *painter, const QwtScaleMap &xMap, const QwtScaleMap &yMap,
                    const QRectF &canvasRect, int from, int to) const override
    {
        const QwtSeriesData<QPointF> &series = *data();
        if (to < 0)
            to = int(series.size()) - 1;
        int first = -1;
        for (int i = from; i <= to + 1; ++i) {
            const bool finite = i <= to && std::isfinite(series.sample(std::size_t(i)).y());
            if (finite && first < 0)
                first = i;
            else if (!finite && first >= 0) {
                QwtPlotCurve::drawSeries(painter, xMap, yMap, canvasRect, first, i - 1);
                first = -1;
            }
        }
    }
};

} // namespace sare::ui
