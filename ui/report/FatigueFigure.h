#pragma once
// The fatigue figure (docs/reports.md, "Fatigue"): MDF by lift number, one panel per load
// condition (unloaded, loaded), each with its unassisted and assisted runs as the mean across
// subjects ± SD (a band; one subject: its own line). One look for 1 and for 10 subjects, where a
// line per subject would tangle. Drawn with QPainter as vectors for the PDF and the Reports
// screen's "Fatigue" tab alike; `unit` is device units per point.

#include "ui/report/FatigueTables.h"

#include <QRectF>

class QPainter;

namespace sare::report {

// Both panels side by side in `rect`, on one MDF range so the conditions compare by eye.
void paintFatigueFigure(QPainter &painter, const QRectF &rect, double unit,
                        const std::vector<FatigueCurve> &curves);

} // namespace sare::report
