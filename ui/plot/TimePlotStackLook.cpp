// TimePlotStack's look (palette, font, pen widths: light or dark, any DPI) and
// the events that change it; the rest of the class is in TimePlotStack.cpp.

#include "ui/plot/TimePlotStack.h"

#include <QEvent>
#include <cmath>
#include <limits>
#include <qcustomplot.h>

namespace sare::ui {

void TimePlotStack::relabelTimeAxes()
{
    for (std::size_t i = 0; i < m_panes.size(); ++i) {
        QCPAxis *time = m_panes[i].rect->axis(QCPAxis::atBottom);
        const bool bottom = i + 1 == m_panes.size();
        time->setTickLabels(bottom);
        time->setLabel(bottom ? tr("time (s)") : QString());
    }
}

void TimePlotStack::addTitles(Pane &pane)
{
    // Both at the top left, the right axis's title after the left's with an arrow to its axis: the
    // top right corner is where a following view draws the newest samples.
    for (int side = 0; side < 2; ++side) {
        auto *title = new QCPItemText(m_plot);
        title->setLayer(QStringLiteral("axes")); // above the traces
        title->setClipToAxisRect(false);
        title->setPositionAlignment(Qt::AlignTop | Qt::AlignLeft);
        if (side == 0) {
            title->position->setType(QCPItemPosition::ptAxisRectRatio);
            title->position->setAxisRect(pane.rect);
            title->position->setCoords(0.0, 0.0);
            title->setText(pane.label[0]);
        } else {
            title->position->setType(QCPItemPosition::ptAbsolute);
            title->position->setParentAnchor(pane.title[0]->topRight);
            title->position->setCoords(0.0, 0.0);
            title->setText(tr("%1 \u2192").arg(pane.label[1])); // "flexion (°) →"
        }
        title->setVisible(!pane.label[side].isEmpty());
        title->setSelectable(false);
        pane.title[side] = title;
    }
}

void TimePlotStack::placeLevelLabels()
{
    // A label goes on the side of its line that has room for it in the pane, so a threshold near
    // an edge of the value axis keeps its words (the trial view's "end 3 %" lost its lower half).
    const int room = fontMetrics().height();
    for (Level &l : m_levels) {
        if (!l.line->visible())
            continue;
        const QCPAxisRect *rect = m_panes[std::size_t(l.pane)].rect;
        const double y = rect->axis(QCPAxis::atLeft)->coordToPixel(l.value);
        const bool below = l.below ? y + room <= rect->bottom() : y - room < rect->top();
        l.text->setPositionAlignment(Qt::AlignLeft | (below ? Qt::AlignTop : Qt::AlignBottom));
    }
}

void TimePlotStack::applyLook()
{
    m_textWidths.clear();
    // Colours and type from the widget's palette and font: light or dark, any DPI.
    const QPalette pal = palette();
    const QColor text = pal.color(QPalette::WindowText);
    // Grid half way between base and text: solid lines, as dotted ones cost a stroker pass each.
    const QColor base = pal.color(QPalette::Base);
    const QColor grid =
        QColor::fromRgbF(0.8f * base.redF() + 0.2f * text.redF(), 0.8f * base.greenF() + 0.2f * text.greenF(),
                         0.8f * base.blueF() + 0.2f * text.blueF());
    if (m_background)
        m_background->setBrush(pal.brush(QPalette::Base));
    QFont tickFont = font();
    const QFontMetrics metrics(tickFont);
    // Room for "−000.0", so the plot edge does not move with the digits (the titles are inside).
    const int leftMin = metrics.horizontalAdvance(QStringLiteral("\u2212000.0")) + metrics.height();
    QColor veil = base; // behind a title: the trace under it shows faintly, the words read
    veil.setAlphaF(0.7f);
    for (Pane &p : m_panes) {
        p.rect->setMinimumMargins(
            QMargins(leftMin, metrics.height() / 3, leftMin, 0)); // right: the same for ° and N
        for (QCPAxis *axis : p.rect->axes()) {
            axis->setBasePen(QPen(text, 1));
            axis->setTickPen(QPen(text, 1));
            axis->setSubTickPen(QPen(text, 1));
            axis->setTickLabelColor(text);
            axis->setLabelColor(text);
            axis->setTickLabelFont(tickFont);
            axis->setLabelFont(tickFont);
            axis->setTickLengthIn(metrics.height() / 4);
            axis->setSubTickLengthIn(metrics.height() / 8);
            axis->grid()->setPen(QPen(grid, 1));
            axis->grid()->setZeroLinePen(QPen(grid, 1));
        }
        p.cursor->setPen(QPen(text, 1, Qt::DashLine));
        for (QCPItemText *t : p.title) {
            t->setFont(tickFont);
            t->setColor(text);
            t->setBrush(veil);
            t->setPadding(QMargins(metrics.averageCharWidth() / 2, 0, metrics.averageCharWidth() / 2, 0));
        }
        for (QCPItemText *t : p.bandTexts)
            t->setFont(font());
    }
    // One pixel takes the raster engine's fast line path (a wider pen is stroked: 3x the cost);
    // two on a large screen whose font is large.
    const double width = tickFont.pointSizeF() >= 14.0 ? 2.0 : 1.0;
    for (Series &s : m_series) {
        QPen pen = s.graph->pen();
        pen.setWidthF(width);
        s.graph->setPen(pen);
    }
    for (Level &l : m_levels)
        l.text->setFont(tickFont);
}

void TimePlotStack::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::PaletteChange || event->type() == QEvent::FontChange ||
        event->type() == QEvent::StyleChange) {
        applyLook();
        if (isVisible())
            m_plot->replot(QCustomPlot::rpQueuedReplot);
    }
    QWidget::changeEvent(event);
}

bool TimePlotStack::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_plot && event->type() == QEvent::Leave && std::isfinite(m_cursorS)) {
        setCursorTime(std::numeric_limits<double>::quiet_NaN());
        Q_EMIT cursorMoved(std::numeric_limits<double>::quiet_NaN());
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace sare::ui
