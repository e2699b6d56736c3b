#pragma once
// A QwtPlot drawn in its widget's palette and font: Qwt sets fixed fonts on
// its axes (10 pt scales, 12 pt bold titles) and a sunken grey canvas, which
// neither follow the desktop's font nor a dark palette. Call again on
// QEvent::PaletteChange / FontChange.

#include <QFont>
#include <QPalette>

class QwtPlot;
class QwtPlotGrid;

namespace sare::ui {

// Canvas on the palette's Base, scales and axis titles in `font`, a flat frame.
void applyWidgetLook(QwtPlot &plot, const QPalette &palette, const QFont &font);
// Dotted grid lines in the palette's Mid.
void applyWidgetLook(QwtPlotGrid &grid, const QPalette &palette);

} // namespace sare::ui
