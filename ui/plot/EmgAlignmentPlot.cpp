#include "ui/plot/EmgAlignmentPlot.h"

#include <QVBoxLayout>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sare::ui {

namespace {
const QColor kStrainColor(0x1f, 0x4e, 0x9c);
const QColor kEmgColor(0xc0, 0x39, 0x2b);
const QColor kLiftColor(0x2e, 0x9d, 0x4f, 45);
const QColor kInvalidLiftColor(0x80, 0x80, 0x80, 45);

QVector<double> shifted(const std::vector<double> &times, double by)
{
    QVector<double> out(qsizetype(times.size()));
    std::transform(times.begin(), times.end(), out.begin(), [by](double t) { return t + by; });
    return out;
}
} // namespace

EmgAlignmentPlot::EmgAlignmentPlot(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("emgAlignmentPlot"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_plot = new QCustomPlot(this);
    m_plot->setObjectName(QStringLiteral("emgAlignmentCustomPlot"));
    m_plot->setMinimumHeight(220);
    layout->addWidget(m_plot);
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    m_plot->axisRect()->setRangeDrag(Qt::Horizontal);
    m_plot->axisRect()->setRangeZoom(Qt::Horizontal);
    m_plot->xAxis->setLabel(tr("suit recording time (s)"));
    m_plot->yAxis->setLabel(tr("Strain (%)"));
    m_plot->yAxis->setLabelColor(kStrainColor);
    m_plot->yAxis2->setVisible(true);
    m_plot->yAxis2->setLabelColor(kEmgColor);

    m_strain = m_plot->addGraph(m_plot->xAxis, m_plot->yAxis);
    m_strain->setPen(QPen(kStrainColor, 1.5));
    m_strain->setName(tr("Strain (suit)"));
    // Strain over the EMG: a raw burst would hide it otherwise.
    m_plot->addLayer(QStringLiteral("strain"), m_plot->layer(QStringLiteral("main")), QCustomPlot::limAbove);
    m_strain->setLayer(QStringLiteral("strain"));
    m_emg = m_plot->addGraph(m_plot->xAxis, m_plot->yAxis2);
    m_emg->setPen(QPen(kEmgColor, 1.2));
    // The legend in a row of its own above the axes, so it never covers a lift or its label.
    m_plot->legend->setVisible(true);
    m_plot->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    m_plot->legend->setBorderPen(Qt::NoPen);
    m_plot->plotLayout()->insertRow(0);
    m_plot->plotLayout()->addElement(0, 0, m_plot->legend);
    m_plot->plotLayout()->setRowStretchFactor(0, 0.001);
    setEmg(nullptr);
}

void EmgAlignmentPlot::setStrain(const storage::Channel *strain)
{
    QVector<double> keys, values;
    if (strain && strain->sampleRateHz > 0) {
        keys.reserve(qsizetype(strain->samples.size()));
        for (std::size_t i = 0; i < strain->samples.size(); ++i)
            keys.append(strain->startOffsetS + double(i) / strain->sampleRateHz);
        values = QVector<double>(strain->samples.begin(), strain->samples.end());
    }
    m_strain->setData(keys, values, true);
    showAll();
}

void EmgAlignmentPlot::setLifts(const std::vector<storage::StoredLift> &lifts)
{
    for (QCPItemRect *r : m_liftAreas)
        m_plot->removeItem(r);
    for (QCPItemText *t : m_liftLabels)
        m_plot->removeItem(t);
    m_liftAreas.clear();
    m_liftLabels.clear();
    for (const storage::StoredLift &lift : lifts) {
        auto *area = new QCPItemRect(m_plot);
        // Under the graphs and the grid's lines are drawn first: the grid layer, after them.
        area->setLayer(QStringLiteral("grid"));
        area->setPen(Qt::NoPen);
        area->setBrush(lift.valid ? kLiftColor : kInvalidLiftColor);
        area->setSelectable(false);
        for (QCPItemPosition *p : {area->topLeft, area->bottomRight}) {
            p->setTypeX(QCPItemPosition::ptPlotCoords);
            p->setTypeY(QCPItemPosition::ptAxisRectRatio);
        }
        area->topLeft->setCoords(lift.startS, 0.0);
        area->bottomRight->setCoords(lift.endS, 1.0);
        m_liftAreas.push_back(area);
        auto *label = new QCPItemText(m_plot);
        label->setSelectable(false);
        label->position->setTypeX(QCPItemPosition::ptPlotCoords);
        label->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
        label->position->setCoords((lift.startS + lift.endS) / 2.0, 0.0);
        label->setPositionAlignment(Qt::AlignHCenter | Qt::AlignTop);
        label->setColor(QColor(0x40, 0x40, 0x40));
        label->setText(lift.valid ? tr("lift %1").arg(lift.index) : tr("lift %1 (invalid)").arg(lift.index));
        m_liftLabels.push_back(label);
    }
    m_plot->replot();
}

void EmgAlignmentPlot::setEmg(const storage::Channel *emg)
{
    m_envelope = emg ? displayEnvelope(*emg) : DisplayTrace{};
    m_raw = emg ? displayRaw(*emg) : DisplayTrace{};
    m_emgUnit = emg ? emg->unit : QString();
    labelEmg();
    drawEmg();
    if (m_strain->data()->isEmpty())
        showAll();
}

void EmgAlignmentPlot::setOffset(double offsetS)
{
    m_offsetS = offsetS;
    drawEmg();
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
    m_plot->yAxis2->setLabel(m_emgUnit.isEmpty() ? what : QStringLiteral("%1 (%2)").arg(what, m_emgUnit));
    m_emg->setName(m_showRaw ? tr("EMG raw (file, shifted)") : tr("EMG envelope (file, shifted)"));
}

void EmgAlignmentPlot::drawEmg()
{
    const DisplayTrace &trace = m_showRaw ? m_raw : m_envelope;
    m_emg->setData(shifted(trace.timesS, m_offsetS),
                   QVector<double>(trace.values.begin(), trace.values.end()), true);
    bool found = false;
    const QCPRange range = m_emg->getValueRange(found);
    // Headroom over the bursts for the lifts' labels; the raw signal centred on zero.
    const double top = found ? std::max(std::max(range.upper, -range.lower) * 1.25, 1e-9) : 1.0;
    m_plot->yAxis2->setRange(m_showRaw ? -top : 0.0, top);
    m_plot->replot();
}

void EmgAlignmentPlot::showAll()
{
    bool found = false;
    QCPRange keys = m_strain->getKeyRange(found);
    if (!found)
        keys = m_emg->getKeyRange(found);
    m_plot->xAxis->setRange(found ? keys : QCPRange(0.0, 10.0));
    const QCPRange values = m_strain->getValueRange(found);
    if (found) {
        const double pad = std::max(0.05 * values.size(), 0.5);
        m_plot->yAxis->setRange(values.lower - pad, values.upper + 4 * pad); // room for the labels
    } else {
        m_plot->yAxis->setRange(0.0, 1.0);
    }
    m_plot->replot();
}

} // namespace sare::ui
