#include "ui/plot/PlotWidgetLook.h"

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_layout.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>

namespace sare::ui {

void applyWidgetLook(QwtPlot &plot, const QPalette &palette, const QFont &font)
{
    plot.setCanvasBackground(palette.color(QPalette::Base));
    if (auto *canvas = qobject_cast<QwtPlotCanvas *>(plot.canvas())) {
        canvas->setFrameStyle(QFrame::Box | QFrame::Plain);
        canvas->setLineWidth(1);
        QPalette framed = canvas->palette();
        framed.setColor(QPalette::WindowText, palette.color(QPalette::Mid));
        canvas->setPalette(framed);
    }
    // The canvas frame is the axis line: scales flush with it and no second line beside it.
    plot.plotLayout()->setAlignCanvasToScales(true);
    for (int axis = 0; axis < QwtAxis::AxisPositions; ++axis) {
        QwtScaleWidget *scale = plot.axisWidget(axis);
        if (!scale)
            continue;
        scale->setMargin(0);
        scale->scaleDraw()->enableComponent(QwtAbstractScaleDraw::Backbone, false);
        scale->setFont(font);
        QwtText title = scale->title();
        title.setFont(font);
        scale->setTitle(title);
    }
}

void applyWidgetLook(QwtPlotGrid &grid, const QPalette &palette)
{
    grid.setPen(palette.color(QPalette::Mid), 0.0, Qt::DotLine);
}

} // namespace sare::ui
