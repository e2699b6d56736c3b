// TimePlotStack's band panes: labelled intervals (the controller state) drawn
// as coloured rectangles, each named where it is wide enough; the rest of the
// class is in TimePlotStack.cpp.

#include "ui/plot/TimePlotStack.h"

#include <algorithm>
#include <qcustomplot.h>

namespace sare::ui {

void TimePlotStack::setBand(int pane, const std::vector<BandSegment> &segments)
{
    Pane &p = m_panes[std::size_t(pane)];
    QCPAxis *time = p.rect->axis(QCPAxis::atBottom);
    QCPAxis *value = p.rect->axis(QCPAxis::atLeft);
    while (p.bandRects.size() < segments.size()) {
        auto *rect = new QCPItemRect(m_plot);
        rect->setClipAxisRect(p.rect);
        rect->setPen(Qt::NoPen);
        auto *text = new QCPItemText(m_plot);
        text->setClipAxisRect(p.rect);
        text->setFont(font());
        for (QCPItemPosition *pos : {rect->topLeft, rect->bottomRight, text->position})
            pos->setAxes(time, value);
        p.bandRects.push_back(rect);
        p.bandTexts.push_back(text);
    }
    const double span = std::max(1e-9, time->range().size());
    const double pxPerS = p.rect->width() > 0 ? p.rect->width() / span : 0.0;
    for (std::size_t i = 0; i < p.bandRects.size(); ++i) {
        const bool used = i < segments.size();
        p.bandRects[i]->setVisible(used);
        p.bandTexts[i]->setVisible(false);
        if (!used)
            continue;
        const BandSegment &s = segments[i];
        p.bandRects[i]->topLeft->setCoords(s.t0S, 1.0);
        p.bandRects[i]->bottomRight->setCoords(s.t1S, 0.0);
        p.bandRects[i]->setBrush(s.color);
        // The state's name where the interval is wide enough to hold it.
        const double t0 = std::max(s.t0S, time->range().lower), t1 = std::min(s.t1S, time->range().upper);
        if ((t1 - t0) * pxPerS > textWidth(s.text)) {
            QCPItemText *text = p.bandTexts[i];
            text->setText(s.text);
            text->setColor(s.color.lightnessF() > 0.55 ? Qt::black : Qt::white);
            text->position->setCoords(0.5 * (t0 + t1), 0.5);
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
