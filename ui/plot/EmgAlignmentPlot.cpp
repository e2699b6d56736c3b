#include "ui/plot/EmgAlignmentPlot.h"

#include "ui/plot/AlignmentPlotItems.h"
#include "ui/plot/AlignmentPlotTools.h"

#include <QEvent>
#include <QPen>
#include <QVBoxLayout>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_layout.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_text.h>

#include <algorithm>
#include <cmath>

namespace sare::ui {

namespace {
// Stacking, bottom to top: grid, lifts, EMG, strain (a raw burst would hide it otherwise), labels.
constexpr double kGridZ = 4, kLiftZ = 5, kEmgZ = 20, kStrainZ = 21, kLabelZ = 30;

struct Look {
    QColor strain, emg, lift, invalidLift, text;
};

// The series' hues as before, lighter on a dark base so they keep their contrast.
Look lookFor(const QPalette &palette)
{
    const bool dark = palette.color(QPalette::Base).lightnessF() < 0.5;
    Look look;
    look.strain = dark ? QColor(0x6c, 0xa6, 0xf0) : QColor(0x1f, 0x4e, 0x9c);
    look.emg = dark ? QColor(0xf0, 0x7a, 0x6a) : QColor(0xc0, 0x39, 0x2b);
    look.lift = QColor(0x2e, 0x9d, 0x4f, dark ? 70 : 45);
    look.invalidLift = QColor(0x80, 0x80, 0x80, dark ? 70 : 45);
    look.text = palette.color(QPalette::WindowText);
    return look;
}

QwtText coloured(const QString &words, const QColor &colour, const QFont &font)
{
    QwtText text(words);
    text.setColor(colour);
    text.setFont(font);
    return text;
}
} // namespace

EmgAlignmentPlot::EmgAlignmentPlot(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("emgAlignmentPlot"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_plot = new QwtPlot(this);
    m_plot->setObjectName(QStringLiteral("emgAlignmentQwtPlot"));
    m_plot->setMinimumHeight(220);
    layout->addWidget(m_plot);
    auto *canvas = new QwtPlotCanvas;
    canvas->setFrameStyle(QFrame::NoFrame);
    m_plot->setCanvas(canvas);
    m_plot->plotLayout()->setAlignCanvasToScales(true);
    m_plot->setAxisVisible(QwtAxis::YRight, true);
    m_plot->setAxisScaleDraw(QwtAxis::XBottom, new SecondsScaleDraw);

    m_grid = new QwtPlotGrid;
    m_grid->setZ(kGridZ);
    m_grid->attach(m_plot);
    m_strain = new GappedCurve(tr("Strain (suit)"));
    m_strain->setZ(kStrainZ);
    m_emg = new GappedCurve(QString());
    m_emg->setZ(kEmgZ);
    m_emg->setYAxis(QwtAxis::YRight);
    for (GappedCurve *curve : {m_strain, m_emg}) {
        curve->setRenderHint(QwtPlotItem::RenderAntialiased);
        curve->setPaintAttribute(QwtPlotCurve::FilterPointsAggressive); // an hour of raw EMG stays quick
        curve->setLegendAttribute(QwtPlotCurve::LegendShowLine);
        curve->attach(m_plot);
    }
    // The legend in a row of its own above the axes, so it never covers a lift or its label.
    m_plot->insertLegend(new QwtLegend, QwtPlot::TopLegend);

    // Magnifier and panner rather than a zoomer: the operator walks along the lifts at the
    // time scale they chose, and a rubber band would take the drag that pans.
    m_magnifier = new TimeAxisMagnifier(canvas);
    m_panner = new QwtPlotPanner(canvas);
    for (const QwtAxisId axis : {QwtAxis::YLeft, QwtAxis::YRight, QwtAxis::XTop})
        m_panner->setAxisEnabled(axis, false);
    m_panner->setOrientations(Qt::Horizontal);
    m_picker = new AlignmentPicker(canvas);
    applyLook();
    setEmg(nullptr);
}

QwtPlotCurve *EmgAlignmentPlot::strainGraph() const
{
    return m_strain;
}

QwtPlotCurve *EmgAlignmentPlot::emgGraph() const
{
    return m_emg;
}

void EmgAlignmentPlot::setStrain(const storage::Channel *strain)
{
    QVector<double> keys, values;
    m_strainLow = 0.0;
    m_strainHigh = -1.0;
    if (strain && strain->sampleRateHz > 0) {
        keys.reserve(qsizetype(strain->samples.size()));
        for (std::size_t i = 0; i < strain->samples.size(); ++i)
            keys.append(strain->startOffsetS + double(i) / strain->sampleRateHz);
        values = QVector<double>(strain->samples.begin(), strain->samples.end());
        bool any = false;
        for (double v : strain->samples)
            if (std::isfinite(v)) {
                m_strainLow = any ? std::min(m_strainLow, v) : v;
                m_strainHigh = any ? std::max(m_strainHigh, v) : v;
                any = true;
            }
    }
    m_strain->setSamples(keys, values);
    showAll();
}

void EmgAlignmentPlot::setLifts(const std::vector<storage::StoredLift> &lifts)
{
    for (QwtPlotZoneItem *area : m_liftAreas)
        delete area; // detaches it
    for (QwtPlotMarker *label : m_liftLabels)
        delete label;
    m_liftAreas.clear();
    m_liftLabels.clear();
    m_liftValid.clear();
    for (const storage::StoredLift &lift : lifts) {
        auto *area = new QwtPlotZoneItem;
        area->setOrientation(Qt::Vertical); // an interval of the time axis, the canvas' full height
        area->setInterval(lift.startS, lift.endS);
        area->setPen(QPen(Qt::NoPen));
        area->setZ(kLiftZ);
        area->attach(m_plot);
        m_liftAreas.push_back(area);
        // A vertical marker's label is placed against the canvas' top: it stays there however
        // the axes move. Its line is not drawn.
        auto *label = new QwtPlotMarker;
        label->setLineStyle(QwtPlotMarker::VLine);
        label->setLinePen(QPen(Qt::NoPen));
        label->setXValue((lift.startS + lift.endS) / 2.0);
        label->setLabel(lift.valid ? tr("lift %1").arg(lift.index) : tr("lift %1 (invalid)").arg(lift.index));
        label->setLabelAlignment(Qt::AlignTop | Qt::AlignHCenter);
        label->setZ(kLabelZ);
        label->attach(m_plot);
        m_liftLabels.push_back(label);
        m_liftValid.push_back(lift.valid);
    }
    applyLook();
    m_plot->replot();
}

void EmgAlignmentPlot::setEmg(const storage::Channel *emg)
{
    m_envelope = emg ? displayEnvelope(*emg) : DisplayTrace{};
    m_raw = emg ? displayRaw(*emg) : DisplayTrace{};
    m_emgUnit = emg ? emg->unit : QString();
    m_picker->setEmg(emg != nullptr, m_emgUnit);
    labelEmg();
    drawEmg();
    if (m_strain->dataSize() == 0)
        showAll();
}

void EmgAlignmentPlot::setOffset(double offsetS)
{
    m_offsetS = offsetS;
    m_emgData->setOffset(offsetS);
    m_emg->itemChanged();
    m_plot->replot();
}

void EmgAlignmentPlot::setShowRaw(bool raw)
{
    m_showRaw = raw;
    labelEmg();
    drawEmg();
}

void EmgAlignmentPlot::labelEmg()
{
    const QString what = m_showRaw ? tr("EMG") : tr("EMG envelope");
    const QString title = m_emgUnit.isEmpty() ? what : QStringLiteral("%1 (%2)").arg(what, m_emgUnit);
    m_plot->setAxisTitle(QwtAxis::YRight, coloured(title, lookFor(palette()).emg, font()));
    m_emg->setTitle(m_showRaw ? tr("EMG raw (file, shifted)") : tr("EMG envelope (file, shifted)"));
}

void EmgAlignmentPlot::drawEmg()
{
    // A new reader over the trace shown (the curve deletes the one before); its value extent is
    // found once here, so an offset change costs only the redraw.
    m_emgData = new ShiftedTraceData(m_showRaw ? &m_raw : &m_envelope);
    m_emgData->setOffset(m_offsetS);
    m_emg->setData(m_emgData);
    const QRectF extent = m_emgData->boundingRect();
    const bool found = extent.height() >= 0.0;
    // Headroom over the bursts for the lifts' labels; the raw signal centred on zero.
    const double top = found ? std::max(std::max(extent.bottom(), -extent.top()) * 1.25, 1e-9) : 1.0;
    m_plot->setAxisScale(QwtAxis::YRight, m_showRaw ? -top : 0.0, top);
    m_plot->replot();
}

void EmgAlignmentPlot::showAll()
{
    const size_t n = m_strain->dataSize();
    const QRectF emg = m_emgData ? m_emgData->boundingRect() : QRectF(0, 0, -1, -1);
    if (n > 0)
        m_plot->setAxisScale(QwtAxis::XBottom, m_strain->sample(0).x(), m_strain->sample(n - 1).x());
    else if (emg.width() >= 0.0)
        m_plot->setAxisScale(QwtAxis::XBottom, emg.left(), emg.right());
    else
        m_plot->setAxisScale(QwtAxis::XBottom, 0.0, 10.0);
    if (m_strainHigh >= m_strainLow) {
        const double pad = std::max(0.05 * (m_strainHigh - m_strainLow), 0.5);
        m_plot->setAxisScale(QwtAxis::YLeft, m_strainLow - pad,
                             m_strainHigh + 4 * pad); // room for the labels
    } else {
        m_plot->setAxisScale(QwtAxis::YLeft, 0.0, 1.0);
    }
    m_plot->replot();
}

void EmgAlignmentPlot::applyLook()
{
    // Colours and type from the widget's palette and font: light or dark, any DPI.
    const QPalette pal = palette();
    const Look look = lookFor(pal);
    const QColor base = pal.color(QPalette::Base);
    // The whole plot on the base colour, as a view is; axes and legend take the text colours.
    QPalette plotPalette = pal;
    plotPalette.setColor(QPalette::Window, base);
    m_plot->setPalette(plotPalette);
    m_plot->setAutoFillBackground(true);
    m_plot->setCanvasBackground(base);
    for (const QwtAxisId axis : {QwtAxis::XBottom, QwtAxis::YLeft, QwtAxis::YRight})
        m_plot->setAxisFont(axis, font());
    m_plot->setAxisTitle(QwtAxis::XBottom, coloured(tr("suit recording time (s)"), look.text, font()));
    m_plot->setAxisTitle(QwtAxis::YLeft, coloured(tr("Strain (%)"), look.strain, font()));
    QwtText emgTitle = m_plot->axisTitle(QwtAxis::YRight);
    emgTitle.setColor(look.emg);
    emgTitle.setFont(font());
    m_plot->setAxisTitle(QwtAxis::YRight, emgTitle);
    // Grid a fifth of the way from base to text: seen, never louder than the traces.
    const QColor text = look.text;
    m_grid->setPen(QColor::fromRgbF(0.8f * base.redF() + 0.2f * text.redF(),
                                    0.8f * base.greenF() + 0.2f * text.greenF(),
                                    0.8f * base.blueF() + 0.2f * text.blueF()),
                   1.0, Qt::DotLine);
    m_strain->setPen(look.strain, 1.5);
    m_emg->setPen(look.emg, 1.2);
    const QFontMetrics metrics(font());
    for (GappedCurve *curve : {m_strain, m_emg})
        curve->setLegendIconSize(QSize(metrics.height() * 3 / 2, metrics.height() / 2));
    for (std::size_t i = 0; i < m_liftAreas.size(); ++i) {
        m_liftAreas[i]->setBrush(m_liftValid[i] ? look.lift : look.invalidLift);
        QwtText label = m_liftLabels[i]->label();
        label.setColor(text);
        label.setFont(font());
        m_liftLabels[i]->setLabel(label);
    }
    m_picker->setTrackerPen(QPen(text));
    m_picker->setTrackerFont(font());
}

void EmgAlignmentPlot::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::PaletteChange || event->type() == QEvent::FontChange ||
        event->type() == QEvent::StyleChange) {
        applyLook();
        m_plot->replot();
    }
    QWidget::changeEvent(event);
}

} // namespace sare::ui
