#pragma once
// A QwtPlotPicker that shows, under the cursor, the text its owner makes of
// the plot coordinates there (a value, or the bar under it): the plots say
// what a position means, Qwt tracks the mouse and draws the text.

#include <QString>
#include <qwt_plot_picker.h>

#include <functional>

namespace sare::ui {

class PlotTrackerPicker : public QwtPlotPicker {
    Q_OBJECT
public:
    using TextAt = std::function<QString(const QPointF &plotPosition)>;
    // `canvas` is the QwtPlot's canvas; an empty text shows nothing.
    PlotTrackerPicker(QWidget *canvas, TextAt textAt);

protected:
    QwtText trackerTextF(const QPointF &position) const override;

private:
    TextAt m_textAt;
};

} // namespace sare::ui
