#include "ui/screens/LiveScreen.h"

#include "devices/LiveSignals.h"
#include "ui/plot/StripChart.h"

#include <QLabel>
#include <QTimer>
#include <QVBoxLayout>
#include <cmath>

namespace sare::ui {

LiveScreen::LiveScreen(devices::LiveSignals &live, QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("liveScreen"));
    auto *layout = new QVBoxLayout(this);
    m_readout = new QLabel(this);
    m_readout->setObjectName(QStringLiteral("liveReadout"));
    m_readout->setTextFormat(Qt::RichText);
    layout->addWidget(m_readout);

    m_pressure = new StripChart(tr("SKS pressure (kPa)"), this);
    addFeed(live.pressureKpa, m_pressure, m_pressure->addSeries(tr("pressure"), QColor(31, 119, 180)));
    m_strain = new StripChart(tr("strain (%) / flexion (°)"), this);
    addFeed(live.strainPct, m_strain, m_strain->addSeries(tr("strain %"), QColor(44, 160, 44)));
    addFeed(live.lumbarFlexionDeg, m_strain,
            m_strain->addSeries(tr("lumbar flexion °"), QColor(148, 103, 189)));
    m_curvature = new StripChart(tr("curvature (1/m)"), this);
    addFeed(live.curvaturePerM, m_curvature, m_curvature->addSeries(tr("curvature"), QColor(140, 86, 75)));
    m_actuator = new StripChart(tr("stroke (mm)"), this);
    addFeed(live.strokeMm, m_actuator, m_actuator->addSeries(tr("actuator stroke"), QColor(214, 39, 40)));
    m_actuator->setValueRange(-1.0,
                              42.0); // 0 to beyond the 40 mm hardware limit: a still actuator reads as still
    for (StripChart *chart : {m_pressure, m_strain, m_curvature, m_actuator})
        layout->addWidget(chart, 1);

    m_timer = new QTimer(this);
    connect(m_timer, &QTimer::timeout, this, &LiveScreen::refresh);
    setRefreshRateHz(30);
    m_timer->start();
}

void LiveScreen::addFeed(devices::LiveSignalBuffer &buffer, StripChart *chart, int series)
{
    m_feeds.push_back({&buffer, chart, series});
}

void LiveScreen::setActivationThresholdKpa(double kpa)
{
    m_pressure->setReferenceLine(kpa, tr("activation %1 kPa").arg(kpa, 0, 'f', 0));
}

void LiveScreen::setRefreshRateHz(int hz)
{
    m_timer->setInterval(1000 / std::max(1, hz));
}

void LiveScreen::refresh()
{
    std::vector<devices::LiveSample> drained;
    std::vector<SeriesPoint> points;
    for (const Feed &feed : m_feeds) {
        drained.clear();
        if (feed.buffer->drainInto(drained) == 0)
            continue;
        points.clear();
        points.reserve(drained.size());
        for (const auto &s : drained)
            points.push_back({s.timeS, s.value});
        feed.chart->append(feed.series, points);
    }
    for (StripChart *chart : {m_pressure, m_strain, m_curvature, m_actuator})
        chart->refresh();

    auto fmt = [](double v, int decimals) {
        return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("–");
    };
    m_readout->setText(
        tr("<span style='font-size:14pt'>Pressure <b>%1</b> kPa &nbsp;&nbsp; Strain <b>%2</b> %"
           " &nbsp;&nbsp; Flexion <b>%3</b>° &nbsp;&nbsp; Curvature <b>%4</b> 1/m"
           " &nbsp;&nbsp; Stroke <b>%5</b> mm</span>")
            .arg(fmt(m_pressure->lastValue(0), 1), fmt(m_strain->lastValue(0), 1),
                 fmt(m_strain->lastValue(1), 0), fmt(m_curvature->lastValue(0), 2),
                 fmt(m_actuator->lastValue(0), 1)));
}

} // namespace sare::ui
