#include "ui/fitting/CalibrationPlot.h"

#include "core/model/SksCalibration.h"
#include "ui/plot/PlotTrackerPicker.h"
#include "ui/plot/PlotWidgetLook.h"

#include <QEvent>
#include <QVBoxLayout>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_textlabel.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <algorithm>

namespace sare::ui {

namespace {
const QColor kSampleColor(30, 90, 180, 110);
const QColor kSampleColorOnDark(110, 160, 240, 140); // the same blue, lighter, to stand out on a dark base
const QColor kAcceptedColor(200, 90, 20);
const QColor kRefusedColor(190, 30, 30);
} // namespace

CalibrationPlot::CalibrationPlot(QWidget *parent) : QWidget(parent)
{
    m_plot = new QwtPlot(this);
    m_plot->setObjectName(QStringLiteral("calibrationPlot"));
    m_plot->setAxisTitle(QwtAxis::XBottom, tr("SKS pressure (kPa)"));
    m_plot->setAxisTitle(QwtAxis::YLeft, tr("strain (%)"));

    m_grid = new QwtPlotGrid;
    m_grid->attach(m_plot);
    m_zeroStrain = new QwtPlotMarker;
    m_zeroStrain->setLineStyle(QwtPlotMarker::HLine);
    m_zeroStrain->setYValue(0.0);
    m_zeroStrain->setItemAttribute(QwtPlotItem::Legend, false);
    m_zeroStrain->attach(m_plot);

    // Thousands of dots: not antialiased, so a replot during the capture stays cheap.
    m_samples = new QwtPlotCurve(tr("captured"));
    m_samples->setStyle(QwtPlotCurve::NoCurve);
    m_samples->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
    m_samples->setLegendIconSize(QSize(8, 8));
    m_samples->attach(m_plot);
    m_curve = new QwtPlotCurve(tr("fitted cubic"));
    m_curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    m_curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    m_curve->setLegendIconSize(QSize(24, 8));
    m_curve->attach(m_plot);

    // Top right: the data run from top left (deep stoop, low pressure) to bottom right (upright).
    m_legend = new QwtPlotLegendItem;
    m_legend->setAlignmentInCanvas(Qt::AlignRight | Qt::AlignTop);
    m_legend->setBorderRadius(0.0);
    m_legend->setMargin(4);
    m_legend->setMaxColumns(1); // one entry a row, as narrow as it can be
    m_legend->attach(m_plot);

    m_rSquared = new QwtPlotTextLabel;
    m_rSquared->setMargin(12);
    m_rSquared->setItemAttribute(QwtPlotItem::Legend, false);
    m_rSquared->attach(m_plot);
    m_hint = new QwtPlotTextLabel;
    m_hint->setItemAttribute(QwtPlotItem::Legend, false);
    m_hint->attach(m_plot);

    m_picker = new PlotTrackerPicker(m_plot->canvas(), &CalibrationPlot::valueText);
    m_picker->setObjectName(QStringLiteral("calibrationPicker"));

    m_plot->setAxisScale(QwtAxis::XBottom, 200, 310);
    m_plot->setAxisScale(QwtAxis::YLeft, -2, 22);
    restyle();

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);
    setMinimumSize(280, 200);
}

QString CalibrationPlot::valueText(const QPointF &pressureStrain)
{
    return tr("%1 kPa, %2 %").arg(pressureStrain.x(), 0, 'f', 1).arg(pressureStrain.y(), 0, 'f', 1);
}

void CalibrationPlot::changeEvent(QEvent *event)
{
    QWidget::changeEvent(event);
    // m_picker is made last: before it, the constructor is still building what restyle() styles.
    if (m_picker && (event->type() == QEvent::PaletteChange || event->type() == QEvent::FontChange))
        restyle();
}

void CalibrationPlot::restyle()
{
    const QPalette pal = palette();
    applyWidgetLook(*m_plot, pal, font());
    applyWidgetLook(*m_grid, pal);
    m_zeroStrain->setLinePen(pal.color(QPalette::Mid), 1.0);
    const QColor dot = pal.color(QPalette::Base).lightness() < 128 ? kSampleColorOnDark : kSampleColor;
    m_samples->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, dot, QPen(dot), QSize(4, 4)));
    m_legend->setFont(font());
    m_legend->setTextPen(pal.color(QPalette::Text));
    m_legend->setBorderPen(pal.color(QPalette::WindowText));
    m_legend->setBackgroundBrush(pal.color(QPalette::Base));
    QwtText hint(tr("Pressure and strain pairs appear here\nwhile the stoops are captured."));
    hint.setRenderFlags(Qt::AlignCenter);
    hint.setColor(pal.color(QPalette::PlaceholderText));
    hint.setFont(font());
    m_hint->setText(hint);
    styleCurve();
    m_plot->replot();
}

void CalibrationPlot::styleCurve()
{
    const QColor colour = m_accepted ? kAcceptedColor : kRefusedColor;
    m_curve->setPen(QPen(colour, 2, m_accepted ? Qt::SolidLine : Qt::DashLine));
    QwtText label = m_rSquared->text();
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 1.3);
    f.setBold(true);
    label.setFont(f);
    label.setColor(colour);
    label.setRenderFlags(Qt::AlignLeft | Qt::AlignTop);
    m_rSquared->setText(label);
}

void CalibrationPlot::addSamples(const std::vector<double> &pressureKpa, const std::vector<double> &strainPct)
{
    // Pressure is not monotone in time: the dots are kept in capture order, unsorted.
    const std::size_t n = std::min(pressureKpa.size(), strainPct.size());
    m_points.reserve(m_points.size() + qsizetype(n));
    for (std::size_t i = 0; i < n; ++i)
        m_points.append(QPointF(pressureKpa[i], strainPct[i]));
    m_samples->setSamples(m_points);
}

void CalibrationPlot::setCurve(const model::SksCalibration &calibration, bool accepted)
{
    if (!calibration.isValid()) {
        clearCurve();
        return;
    }
    QVector<QPointF> points;
    constexpr int kPoints = 120;
    const double lo = calibration.minPressureKpa(), hi = calibration.maxPressureKpa();
    for (int i = 0; i <= kPoints; ++i) {
        const double p = lo + (hi - lo) * i / kPoints;
        points.append(QPointF(p, calibration.strainPctAt(p)));
    }
    m_curve->setSamples(points);
    m_accepted = accepted;
    QwtText label(accepted ? tr("R² = %1").arg(calibration.rSquared(), 0, 'f', 4)
                           : tr("R² = %1 (refused)").arg(calibration.rSquared(), 0, 'f', 4));
    m_rSquared->setText(label);
    styleCurve();
}

void CalibrationPlot::clearCurve()
{
    m_curve->setSamples(QVector<QPointF>());
    m_rSquared->setText(QwtText());
}

void CalibrationPlot::clear()
{
    m_points.clear();
    m_samples->setSamples(m_points);
    clearCurve();
}

void CalibrationPlot::replot()
{
    m_hint->setVisible(m_points.isEmpty());
    if (!m_points.isEmpty()) {
        const QRectF box = m_samples->boundingRect();
        m_plot->setAxisScale(QwtAxis::XBottom, box.left() - 5.0, box.right() + 5.0);
        m_plot->setAxisScale(QwtAxis::YLeft, std::min(-2.0, box.top() - 1.0),
                             std::max(5.0, box.bottom() + 2.0));
    }
    // The canvas repaints at the next event loop pass (QwtPlotCanvas without ImmediatePaint).
    m_plot->replot();
}

int CalibrationPlot::sampleCount() const
{
    return int(m_samples->dataSize());
}

int CalibrationPlot::curvePointCount() const
{
    return int(m_curve->dataSize());
}

QString CalibrationPlot::rSquaredText() const
{
    return m_rSquared->text().text();
}

bool CalibrationPlot::hintShown() const
{
    return m_hint->isVisible();
}

} // namespace sare::ui
