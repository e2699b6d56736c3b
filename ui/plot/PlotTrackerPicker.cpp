#include "ui/plot/PlotTrackerPicker.h"

#include <QPen>
#include <QWidget>
#include <qwt_picker_machine.h>
#include <qwt_text.h>

namespace sare::ui {

PlotTrackerPicker::PlotTrackerPicker(QWidget *canvas, TextAt textAt)
    : QwtPlotPicker(QwtAxis::XBottom, QwtAxis::YLeft, QwtPicker::NoRubberBand, QwtPicker::AlwaysOn, canvas),
      m_textAt(std::move(textAt))
{
    // Tracking only: no click selects anything.
    setStateMachine(new QwtPickerTrackerMachine);
}

QwtText PlotTrackerPicker::trackerTextF(const QPointF &position) const
{
    QwtText text(m_textAt(position));
    if (text.isEmpty())
        return text;
    // A tooltip's colours, so the text stays readable over dots and bars in light and dark palettes.
    const QPalette palette = parentWidget() ? parentWidget()->palette() : QPalette();
    text.setColor(palette.color(QPalette::ToolTipText));
    QColor background = palette.color(QPalette::ToolTipBase);
    background.setAlpha(230);
    text.setBackgroundBrush(background);
    text.setBorderPen(QPen(palette.color(QPalette::Mid)));
    return text;
}

} // namespace sare::ui
