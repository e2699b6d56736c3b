// TimePlotStack's band panes: labelled intervals (the controller state) drawn
// as coloured zones (QwtPlotZoneItem), each named by a marker where it is wide
// enough; the rest of the class is in TimePlotStack.cpp.

#include "ui/plot/TimePlotStack.h"

#include "ui/plot/ScrollingCanvas.h"

#include <QFontMetrics>
#include <algorithm>
#include <qwt_plot.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_text.h>

namespace sare::ui {

void TimePlotStack::setBand(int pane, const std::vector<BandSegment> &segments)
{
    Pane &p = m_panes[std::size_t(pane)];
    while (p.bandZones.size() < segments.size()) {
        auto *zone = new QwtPlotZoneItem;
        zone->setOrientation(Qt::Vertical); // an interval of time, the pane's full height
        zone->setPen(Qt::NoPen);
        zone->setZ(10.0);
        zone->attach(p.plot);
        auto *text = new QwtPlotMarker;
        text->setLineStyle(QwtPlotMarker::NoLine);
        text->setLabelAlignment(Qt::AlignCenter);
        text->setZ(ScrollingCanvas::kOverlayZ + 1.0); // centred on what is shown: drawn every frame
        text->attach(p.plot);
        QwtText label;
        label.setFont(font());
        text->setLabel(label);
        p.bandZones.push_back(zone);
        p.bandTexts.push_back(text);
    }
    // A change before the newest interval (one scrolled out, a new session) is drawn again whole;
    // the newest one grows at the right, where the canvas draws anyway, and the oldest one starts
    // wherever the window cuts it, left of the view.
    const std::size_t common = std::min(segments.size(), p.bandSegments.size());
    bool changed = segments.size() < p.bandSegments.size();
    for (std::size_t i = 0; i < common && !changed; ++i) {
        const BandSegment &a = segments[i], &b = p.bandSegments[i];
        const bool startsInView = a.t0S > m_fromS || b.t0S > m_fromS;
        const bool newest = i + 1 == segments.size();
        changed = (startsInView && a.t0S != b.t0S) || a.color != b.color || (!newest && a.t1S != b.t1S);
    }
    if (changed)
        invalidateCanvases();
    p.bandSegments = segments;
    const double span = std::max(1e-9, m_toS - m_fromS);
    const int width = p.plot->canvas()->width();
    const double pxPerS = width > 0 ? width / span : 0.0;
    for (std::size_t i = 0; i < p.bandZones.size(); ++i) {
        const bool used = i < segments.size();
        p.bandZones[i]->setVisible(used);
        p.bandTexts[i]->setVisible(false);
        if (!used)
            continue;
        const BandSegment &s = segments[i];
        p.bandZones[i]->setInterval(s.t0S, s.t1S);
        p.bandZones[i]->setBrush(s.color);
        // The state's name where the interval is wide enough to hold it.
        const double t0 = std::max(s.t0S, m_fromS), t1 = std::min(s.t1S, m_toS);
        if ((t1 - t0) * pxPerS > textWidth(s.text)) {
            QwtPlotMarker *text = p.bandTexts[i];
            QwtText label = text->label();
            label.setText(s.text);
            label.setColor(s.color.lightnessF() > 0.55 ? Qt::black : Qt::white);
            text->setLabel(label);
            text->setValue(0.5 * (t0 + t1), 0.5);
            text->setVisible(true);
        }
    }
    p.bandShown = int(segments.size());
}

int TimePlotStack::textWidth(const QString &text)
{
    // Measured once per name, not per frame: a text layout costs more than the band itself.
    const auto known = m_textWidths.constFind(text);
    if (known != m_textWidths.constEnd())
        return *known;
    const QFontMetrics metrics(font());
    const int width = metrics.horizontalAdvance(text) + metrics.averageCharWidth();
    m_textWidths.insert(text, width);
    return width;
}

int TimePlotStack::bandSegmentsShown(int pane) const
{
    return m_panes[std::size_t(pane)].bandShown;
}

} // namespace sare::ui
