// TimePlotStack's look (palette, font, pen widths: light or dark, any DPI) and
// the events that change it; the rest of the class is in TimePlotStack.cpp.

#include "ui/plot/TimePlotStack.h"

#include "ui/plot/ScrollingCanvas.h"
#include "ui/plot/TimeScaleDraw.h"

#include <QEvent>
#include <QPen>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_textlabel.h>
#include <qwt_scale_widget.h>

namespace sare::ui {

void TimePlotStack::relabelTimeAxes()
{
    for (std::size_t i = 0; i < m_panes.size(); ++i) {
        QwtPlot *plot = m_panes[i].plot;
        const bool bottom = i + 1 == m_panes.size();
        plot->setAxisVisible(QwtAxis::XBottom, bottom);
        // Room for two lines of the pane's own (a band: three, its names in the middle), and the
        // bottom one's time axis under them: a minimum, as a QwtPlot asks for room for every tick.
        const int lines = (m_panes[i].band ? 3 : 2) * fontMetrics().height();
        plot->setMinimumHeight(bottom ? lines + plot->axisWidget(QwtAxis::XBottom)->sizeHint().height()
                                      : lines);
        const auto *draw = static_cast<const TimeScaleDraw *>(plot->axisScaleDraw(QwtAxis::XBottom));
        plot->setAxisTitle(QwtAxis::XBottom, !bottom              ? QString()
                                             : draw->showsClock() ? tr("time (min:s)")
                                                                  : tr("time (s)"));
    }
}

void TimePlotStack::addTitle(Pane &pane)
{
    // At the top left, the right axis's title after the left's with an arrow to its axis: the top
    // right corner is where a following view draws the newest samples.
    pane.title = new QwtPlotTextLabel;
    QString text = pane.label[0];
    if (!pane.label[1].isEmpty())
        text += QStringLiteral("  ") + tr("%1 \u2192").arg(pane.label[1]); // "flexion (°) →"
    QwtText title(text);
    title.setRenderFlags(Qt::AlignLeft | Qt::AlignTop);
    pane.title->setText(title);
    pane.title->setZ(ScrollingCanvas::kOverlayZ + 2.0); // above the traces and the levels
    pane.title->setVisible(!text.isEmpty());
    pane.title->attach(pane.plot);
}

int TimePlotStack::titleWidth(const Pane &pane) const
{
    return pane.title->isVisible() ? int(pane.title->text().textSize(font()).width()) : 0;
}

void TimePlotStack::placeLevelLabels()
{
    // The label just right of the pane's titles, on the side of its line that has room for it in
    // the pane, so a threshold near an edge of the value axis keeps its words (the trial view's
    // "end 3 %" lost its lower half).
    const int room = fontMetrics().height();
    for (Level &l : m_levels) {
        if (!l.line->isVisible())
            continue;
        // From the ranges about to be drawn: Qwt's own maps follow only at the replot.
        const Pane &p = m_panes[std::size_t(l.pane)];
        const QSize canvas = p.plot->canvas()->size();
        const double span = p.upper[0] - p.lower[0];
        const double y = span > 0.0 ? (p.upper[0] - l.value) / span * canvas.height() : 0.0;
        const bool below = l.below ? y + room <= canvas.height() : y - room < 0;
        const double x = titleWidth(p) + fontMetrics().averageCharWidth();
        const double t = m_fromS + (canvas.width() > 0 ? x / canvas.width() : 0.0) * (m_toS - m_fromS);
        l.text->setValue(t, l.value);
        l.text->setLabelAlignment(Qt::AlignRight | (below ? Qt::AlignBottom : Qt::AlignTop));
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
    const QFont tickFont = font();
    const QFontMetrics metrics(tickFont);
    // Room for "−000.0", so the plot edge does not move with the digits (the titles are inside),
    // on both sides of every pane: the same for ° and N, and the canvases line up.
    m_leftExtent = metrics.horizontalAdvance(QStringLiteral("\u2212000.0")) + metrics.height();
    m_rightExtent = m_leftExtent;
    QColor veil = base; // behind a title: the trace under it shows faintly, the words read
    veil.setAlphaF(0.7f);
    for (Pane &p : m_panes) {
        QPalette plotPalette = p.plot->palette();
        plotPalette.setColor(QPalette::WindowText, text);
        plotPalette.setColor(QPalette::Text, text);
        p.plot->setPalette(plotPalette);
        p.plot->setCanvasBackground(pal.brush(QPalette::Base));
        p.plot->setContentsMargins(0, metrics.height() / 3, 0, 0);
        for (QwtAxisId axis : {QwtAxis::YLeft, QwtAxis::YRight, QwtAxis::XBottom}) {
            p.plot->setAxisFont(axis, tickFont);
            QwtScaleWidget *scale = p.plot->axisWidget(axis);
            scale->setPalette(plotPalette);
            QwtText title = scale->title();
            title.setFont(tickFont);
            scale->setTitle(title);
            QwtScaleDraw *draw = p.plot->axisScaleDraw(axis);
            draw->setTickLength(QwtScaleDiv::MajorTick, metrics.height() / 4.0);
            draw->setTickLength(QwtScaleDiv::MediumTick, metrics.height() / 6.0);
            draw->setTickLength(QwtScaleDiv::MinorTick, metrics.height() / 8.0);
            if (axis != QwtAxis::XBottom)
                draw->setMinimumExtent(axis == QwtAxis::YLeft ? m_leftExtent : m_rightExtent);
            // Room at both ends for half a label, always: Qwt otherwise reserves it only while a
            // tick label sits at the end, and the canvas grew and shrank by it from frame to frame.
            const int half = axis == QwtAxis::XBottom
                                 ? metrics.horizontalAdvance(QStringLiteral("00:00.0")) / 2 + 1
                                 : metrics.height() / 2 + 1;
            scale->setMinBorderDist(half, half);
        }
        // A pane without a right axis keeps the axis's width, without its scale.
        QwtScaleDraw *right = p.plot->axisScaleDraw(QwtAxis::YRight);
        for (auto component : {QwtAbstractScaleDraw::Ticks, QwtAbstractScaleDraw::Labels})
            right->enableComponent(component, p.hasRight);
        QwtScaleDraw *left = p.plot->axisScaleDraw(QwtAxis::YLeft);
        for (auto component : {QwtAbstractScaleDraw::Ticks, QwtAbstractScaleDraw::Labels})
            left->enableComponent(component, !p.band);
        p.grid->setPen(QPen(grid, 1));
        p.cursor->setLinePen(QPen(text, 1, Qt::DashLine));
        QwtText title = p.title->text();
        title.setFont(tickFont);
        title.setColor(text);
        title.setBackgroundBrush(veil);
        title.setBorderRadius(0);
        p.title->setText(title);
        p.title->setMargin(0);
        for (QwtPlotMarker *m : p.bandTexts) {
            QwtText label = m->label();
            label.setFont(font());
            m->setLabel(label);
        }
    }
    // One pixel takes the raster engine's fast line path (a wider pen is stroked: 3x the cost);
    // two on a large screen whose font is large.
    const double width = tickFont.pointSizeF() >= 14.0 ? 2.0 : 1.0;
    for (Series &s : m_series) {
        QPen pen = s.curve->pen();
        pen.setWidthF(width);
        s.curve->setPen(pen);
    }
    for (Level &l : m_levels) {
        QwtText label = l.text->label();
        label.setFont(tickFont);
        label.setColor(l.line->linePen().color());
        l.text->setLabel(label);
    }
}

void TimePlotStack::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::PaletteChange || event->type() == QEvent::FontChange ||
        event->type() == QEvent::StyleChange) {
        applyLook();
        if (isVisible())
            redraw();
    }
    QWidget::changeEvent(event);
}

} // namespace sare::ui
