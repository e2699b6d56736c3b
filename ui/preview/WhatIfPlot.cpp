#include "ui/preview/WhatIfPlot.h"

#include "ui/plot/AlignmentPlotTools.h"
#include "ui/plot/PlotTrackerPicker.h"
#include "ui/plot/PlotWidgetLook.h"

#include <QEvent>
#include <QVBoxLayout>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_textlabel.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <algorithm>

namespace sare::ui {

namespace {

constexpr double kSpanZ = 5, kThresholdZ = 10, kPressureZ = 20, kMarkZ = 30;

// The staged set's colour: orange, lighter on a dark base (the calibration plot's fitted curve).
QColor stagedColour(const QPalette &pal)
{
    return pal.color(QPalette::Base).lightness() < 128 ? QColor(240, 150, 60) : QColor(200, 90, 20);
}

QwtPlotCurve *markCurve(QwtPlot *plot, const QString &title, bool inLegend)
{
    auto *curve = new QwtPlotCurve(title);
    curve->setStyle(QwtPlotCurve::NoCurve);
    curve->setZ(kMarkZ);
    curve->setItemAttribute(QwtPlotItem::Legend, inLegend);
    curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    curve->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
    curve->setLegendIconSize(QSize(20, 10));
    curve->attach(plot);
    return curve;
}

QwtPlotMarker *thresholdLine(QwtPlot *plot)
{
    auto *line = new QwtPlotMarker;
    line->setLineStyle(QwtPlotMarker::HLine);
    line->setZ(kThresholdZ);
    line->setItemAttribute(QwtPlotItem::Legend, false);
    line->attach(plot);
    return line;
}

} // namespace

WhatIfPlot::WhatIfPlot(QWidget *parent)
    : QWidget(parent), m_plot(new QwtPlot(this)), m_referenceName(tr("active")), m_changedName(tr("staged"))
{
    m_plot->setObjectName(QStringLiteral("whatIfPlot"));
    m_plot->setAxisTitle(QwtAxis::YLeft, tr("kPa")); // the legend names the curve: one line, not two
    // No time axis title: the height is scarce at 1024x640; the cursor and the table say "s".
    m_plot->setAxisScaleDraw(QwtAxis::XBottom, new SecondsScaleDraw);
    m_grid = new QwtPlotGrid;
    m_grid->attach(m_plot);
    m_pressure = new QwtPlotCurve(tr("SKS pressure"));
    m_pressure->setZ(kPressureZ);
    m_pressure->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    m_pressure->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    m_pressure->setLegendIconSize(QSize(20, 10));
    m_pressure->attach(m_plot);
    m_activeOn = thresholdLine(m_plot);
    m_activeOff = thresholdLine(m_plot);
    m_stagedOn = thresholdLine(m_plot);
    m_stagedOff = thresholdLine(m_plot);
    m_activeActivation = markCurve(m_plot, QString(), true);
    m_activeRelease = markCurve(m_plot, QString(), false);
    m_stagedActivation = markCurve(m_plot, QString(), true);
    m_stagedRelease = markCurve(m_plot, QString(), false);
    m_empty = new QwtPlotTextLabel;
    m_empty->setItemAttribute(QwtPlotItem::Legend, false);
    m_empty->attach(m_plot);
    nameSets(WhatIfOutcome{});
    m_plot->insertLegend(new QwtLegend, QwtPlot::TopLegend); // a row of its own: never over a lift

    QWidget *canvas = m_plot->canvas();
    new TimeAxisMagnifier(canvas);
    auto *panner = new QwtPlotPanner(canvas);
    for (const QwtAxisId axis : {QwtAxis::YLeft, QwtAxis::YRight, QwtAxis::XTop})
        panner->setAxisEnabled(axis, false);
    panner->setOrientations(Qt::Horizontal);
    auto *picker = new PlotTrackerPicker(canvas, [](const QPointF &p) {
        return tr("%1 s, %2 kPa").arg(p.x(), 0, 'f', 2).arg(p.y(), 0, 'f', 1);
    });
    picker->setObjectName(QStringLiteral("whatIfPicker"));

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);
    // Below Qwt's own minimum (legend, axes and canvas, about 160 px): at 1024x640 the Thresholds
    // screen has about 200 px for the whole preview, and a plot taller than its room is cut off.
    m_plot->setMinimumSize(300, 130);
    setMinimumSize(300, 130);
    m_built = true;
    restyle();
}

void WhatIfPlot::changeEvent(QEvent *event)
{
    QWidget::changeEvent(event);
    if (m_built && (event->type() == QEvent::PaletteChange || event->type() == QEvent::FontChange))
        restyle();
}

void WhatIfPlot::restyle()
{
    const QPalette pal = palette();
    applyWidgetLook(*m_plot, pal, font());
    applyWidgetLook(*m_grid, pal);
    m_pressure->setPen(pal.color(QPalette::Text), 1.5);
    const QColor active = pal.color(QPalette::Highlight), staged = stagedColour(pal);
    const auto styleSet = [this](const QColor &colour, QwtPlotCurve *on, QwtPlotCurve *off,
                                 QwtPlotMarker *onLine, QwtPlotMarker *offLine, int size) {
        on->setPen(colour, 2.0);
        on->setSymbol(new QwtSymbol(QwtSymbol::DTriangle, colour, QPen(colour), QSize(size, size)));
        off->setSymbol(new QwtSymbol(QwtSymbol::UTriangle, colour, QPen(colour), QSize(size, size)));
        onLine->setLinePen(colour, 1.5, Qt::SolidLine);
        offLine->setLinePen(colour, 1.5, Qt::DashLine);
    };
    // The staged marks a little smaller, so an active mark at the same place still shows round them.
    styleSet(active, m_activeActivation, m_activeRelease, m_activeOn, m_activeOff, 13);
    styleSet(staged, m_stagedActivation, m_stagedRelease, m_stagedOn, m_stagedOff, 9);
    QwtText hint = m_empty->text();
    hint.setRenderFlags(Qt::AlignCenter | Qt::TextWordWrap);
    hint.setColor(pal.color(QPalette::PlaceholderText));
    hint.setFont(font());
    m_empty->setText(hint);
    const QColor span = pal.color(QPalette::AlternateBase);
    for (QwtPlotZoneItem *zone : m_spans)
        zone->setBrush(span);
    for (QwtPlotMarker *label : m_spanLabels) {
        QwtText text = label->label();
        text.setColor(pal.color(QPalette::PlaceholderText));
        text.setFont(font());
        label->setLabel(text);
    }
    m_plot->replot();
}

void WhatIfPlot::showThresholds(const WhatIfThresholds *t, QwtPlotMarker *activation, QwtPlotMarker *release)
{
    activation->setVisible(t != nullptr);
    release->setVisible(t != nullptr);
    if (!t)
        return;
    activation->setYValue(t->activationKpa);
    release->setYValue(t->releaseKpa);
}

void WhatIfPlot::nameSets(const WhatIfOutcome &outcome)
{
    // Short entries: the legend is one row even at 1024 px (the values are in the status line).
    const auto title = [](const QString &name, const WhatIfThresholds *t) {
        return t ? tr("%1 ▼ %2 ▲ %3 kPa")
                       .arg(name, control::formatNumber(t->activationKpa),
                            control::formatNumber(t->releaseKpa))
                 : name;
    };
    const bool any = !outcome.lifts.empty();
    m_activeActivation->setTitle(title(m_referenceName, any ? &outcome.active : nullptr));
    m_stagedActivation->setTitle(title(m_changedName, any && outcome.staged ? &*outcome.staged : nullptr));
}

void WhatIfPlot::setSetNames(const QString &reference, const QString &changed)
{
    m_referenceName = reference;
    m_changedName = changed;
    nameSets(WhatIfOutcome{});
}

void WhatIfPlot::setEmptyText(const QString &text)
{
    QwtText hint = m_empty->text();
    hint.setText(text);
    m_empty->setText(hint);
    m_plot->replot();
}

void WhatIfPlot::clear()
{
    setOutcome(WhatIfOutcome{});
}

void WhatIfPlot::setOutcome(const WhatIfOutcome &outcome)
{
    m_pressure->setSamples(outcome.pressure);
    QVector<QPointF> activeOn, activeOff, stagedOn, stagedOff;
    const bool any = !outcome.lifts.empty();
    for (const WhatIfLift &lift : outcome.lifts) {
        if (lift.active.activationS)
            activeOn.append(QPointF(*lift.active.activationS, outcome.active.activationKpa));
        if (lift.active.releaseS)
            activeOff.append(QPointF(*lift.active.releaseS, outcome.active.releaseKpa));
        if (lift.staged && outcome.staged) {
            if (lift.staged->activationS)
                stagedOn.append(QPointF(*lift.staged->activationS, outcome.staged->activationKpa));
            if (lift.staged->releaseS)
                stagedOff.append(QPointF(*lift.staged->releaseS, outcome.staged->releaseKpa));
        }
    }
    m_activeActivation->setSamples(activeOn);
    m_activeRelease->setSamples(activeOff);
    m_stagedActivation->setSamples(stagedOn);
    m_stagedRelease->setSamples(stagedOff);
    showThresholds(any ? &outcome.active : nullptr, m_activeOn, m_activeOff);
    showThresholds(any && outcome.staged ? &*outcome.staged : nullptr, m_stagedOn, m_stagedOff);
    nameSets(outcome);

    for (QwtPlotZoneItem *zone : m_spans)
        delete zone; // detaches it
    for (QwtPlotMarker *label : m_spanLabels)
        delete label;
    m_spans.clear();
    m_spanLabels.clear();
    for (const WhatIfLift &lift : outcome.lifts) {
        auto *zone = new QwtPlotZoneItem;
        zone->setOrientation(Qt::Vertical);
        zone->setInterval(lift.startS, lift.endS);
        zone->setPen(QPen(Qt::NoPen));
        zone->setZ(kSpanZ);
        zone->setItemAttribute(QwtPlotItem::Legend, false);
        zone->attach(m_plot);
        m_spans.push_back(zone);
        auto *label = new QwtPlotMarker;
        label->setLineStyle(QwtPlotMarker::VLine);
        label->setLinePen(QPen(Qt::NoPen));
        label->setXValue((lift.startS + lift.endS) / 2.0);
        label->setLabel(QwtText(tr("lift %1").arg(lift.index)));
        label->setLabelAlignment(Qt::AlignTop | Qt::AlignHCenter); // upright above a lift: free
        label->setItemAttribute(QwtPlotItem::Legend, false);
        label->setZ(kSpanZ);
        label->attach(m_plot);
        m_spanLabels.push_back(label);
    }
    // No lift: no axes of nothing, the reason in the canvas' middle.
    m_empty->setVisible(!any);
    m_grid->setVisible(any);
    m_plot->setAxisVisible(QwtAxis::YLeft, any);
    m_plot->setAxisVisible(QwtAxis::XBottom, any);
    if (any) {
        double lo = outcome.active.activationKpa, hi = outcome.active.releaseKpa;
        if (outcome.staged) {
            lo = std::min(lo, outcome.staged->activationKpa);
            hi = std::max(hi, outcome.staged->releaseKpa);
        }
        for (const QPointF &p : outcome.pressure) {
            lo = std::min(lo, p.y());
            hi = std::max(hi, p.y());
        }
        m_plot->setAxisScale(QwtAxis::YLeft, lo - 5.0, hi + 5.0);
        m_plot->setAxisScale(QwtAxis::XBottom, outcome.fromS, outcome.toS);
    }
    restyle(); // the new spans and labels in the palette; replots
}

int WhatIfPlot::activationMarks(bool staged) const
{
    return int((staged ? m_stagedActivation : m_activeActivation)->dataSize());
}

} // namespace sare::ui
