#include "ui/trial/TrialLivePlot.h"

#include "ui/LiveHistory.h"
#include "ui/plot/TimePlotStack.h"

#include <QVBoxLayout>
#include <cmath>
#include <utility>

namespace sare::ui {

namespace {
using Side = TimePlotStack::Side;
} // namespace

TrialLivePlot::TrialLivePlot(LiveHistory &history, QWidget *parent) : QWidget(parent), m_history(history)
{
    setObjectName(QStringLiteral("trialLivePlot"));
    m_plot = new TimePlotStack(this);
    const int pane = m_plot->addPane(tr("strain (%)"), tr("thrust (N)"), 6);
    // The Live screen's colours, so a trace reads the same on both screens.
    m_strain = m_plot->addSeries(pane, Side::Left, tr("Strain"), QColor(46, 166, 70));
    m_thrust = m_plot->addSeries(pane, Side::Right, tr("Thrust"), QColor(20, 160, 170), Qt::DashLine);
    m_plot->setMinimumSpan(pane, Side::Left, 10.0); // a subject standing still stays a flat line
    // 0 to beyond the actuator's 1055 N: a steady axis, and no magnified noise while unassisted.
    m_plot->setValueRange(pane, Side::Right, -50.0, 1150.0);
    m_upperLevel = m_plot->addLevel(pane, {}, QColor(214, 60, 60), Qt::DashLine);
    m_lowerLevel = m_plot->addLevel(pane, {}, QColor(214, 140, 40), Qt::DotLine, true);
    // Both traces read the history where it is: nothing is copied per frame.
    for (const auto &[series, channel] :
         {std::pair{m_strain, LiveChannel::StrainPct}, std::pair{m_thrust, LiveChannel::ThrustN}})
        m_plot->setSource(
            series, {[this, channel](double t0, double t1) { return m_history.window(channel, t0, t1); },
                     [this] { return m_history.revision(); }});
    setMinimumHeight(140);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);
    connect(&m_history, &LiveHistory::appended, this, [this] {
        if (isVisible() && !window()->isMinimized())
            refresh();
    });
}

void TrialLivePlot::setLiftLevels(double upperPct, double lowerPct)
{
    m_plot->setLevel(m_upperLevel, upperPct, tr("lift %1 %").arg(upperPct));
    m_plot->setLevel(m_lowerLevel, lowerPct, tr("end %1 %").arg(lowerPct));
}

void TrialLivePlot::refresh()
{
    const double toS = m_history.latestTimeS();
    m_plot->setTimeRange(toS - spanS(), toS);
    m_plot->redraw();
}

} // namespace sare::ui
