#include "ui/screens/LiveScreenCharts.h"

#include "core/control/ControllerState.h"
#include "core/model/SpineCurvature.h"
#include "ui/SuitStateText.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sare::ui {

namespace {
using Side = TimePlotStack::Side;
QString trLive(const char *text)
{
    return QCoreApplication::translate("sare::ui::LiveScreen", text);
}
// One sample before the span, so each trace reaches the left edge.
constexpr double kLeadS = 0.1;
} // namespace

LiveScreenCharts::LiveScreenCharts(TimePlotStack &plot) : m_plot(plot)
{
    m_seriesOf.fill(-1);
    const int pressure = plot.addPane(trLive("pressure (kPa)"), {}, 5);
    // Flexion and curvature are strain times a per-subject constant (κ = ε/h, flexion κL): three
    // plots of them drew one shape three times, and the dashed flexion hid the strain under it.
    // One trace, strain, with flexion read off the right axis; curvature is in the readouts.
    const int strain = plot.addPane(trLive("strain (%)"), trLive("flexion (°)"), 5);
    m_strainPane = strain;
    const int stroke = plot.addPane(trLive("stroke (mm)"), {}, 4);
    const int thrust = plot.addPane(trLive("thrust (N)"), trLive("line (MPa)"), 4);
    m_statePane = plot.addBandPane(trLive("state"));
    // Mid-tone colours that read on a light and on a dark base.
    m_traces = {
        {LiveChannel::PressureKpa, pressure, Side::Left, trLive("SKS pressure"), QColor(52, 124, 214),
         Qt::SolidLine},
        {LiveChannel::StrainPct, strain, Side::Left, trLive("Strain"), QColor(46, 166, 70), Qt::SolidLine},
        {LiveChannel::StrokeMm, stroke, Side::Left, trLive("Stroke"), QColor(222, 64, 60), Qt::SolidLine},
        {LiveChannel::StrokeCommandMm, stroke, Side::Left, trLive("Commanded"), QColor(240, 150, 40),
         Qt::DashLine},
        {LiveChannel::ThrustN, thrust, Side::Left, trLive("Thrust"), QColor(20, 160, 170), Qt::SolidLine},
        {LiveChannel::LinePressureMpa, thrust, Side::Right, trLive("Line pressure"), QColor(200, 90, 170),
         Qt::DashLine}, // line pressure is thrust over the piston area: the lines coincide
    };
    for (const LiveTrace &t : m_traces) {
        const int series = plot.addSeries(t.pane, t.side, t.name, t.color, t.style);
        m_seriesOf[std::size_t(t.channel)] = series;
        m_feeds.push_back({t.channel, series});
    }
    // Spans that keep a still signal still on screen, not magnified noise.
    plot.setMinimumSpan(pressure, Side::Left, 20.0);
    plot.setMinimumSpan(strain, Side::Left, 2.0);
    plot.setValueRange(stroke, Side::Left, -2.0, 42.0); // 0 to beyond the 40 mm hardware limit
    plot.setMinimumSpan(thrust, Side::Left, 50.0);
    plot.setMinimumSpan(thrust, Side::Right, 0.5);
    m_activationLevel = plot.addLevel(pressure, {}, QColor(214, 60, 60), Qt::DashLine, true);
    m_releaseLevel = plot.addLevel(pressure, {}, QColor(214, 140, 40), Qt::DotLine);
    setSpine({});
}

void LiveScreenCharts::setSpine(const model::SpineCurvatureParameters &parameters)
{
    // Flexion is linear in strain: its axis is the strain axis relabelled.
    try {
        const model::SpineCurvature spine(parameters);
        const double offset = spine.lumbarFlexionDeg(0.0);
        m_plot.linkRightAxis(m_strainPane, offset, spine.lumbarFlexionDeg(1.0) - offset);
    } catch (const std::invalid_argument &) {
        m_plot.linkRightAxis(m_strainPane, 0.0, 0.0); // no usable geometry: no flexion scale
    }
}

int LiveScreenCharts::seriesOf(LiveChannel channel) const
{
    return m_seriesOf[std::size_t(channel)];
}

void LiveScreenCharts::setThresholds(double activationKpa, double releaseKpa)
{
    m_plot.setLevel(m_activationLevel, activationKpa,
                    trLive("activation %1 kPa").arg(activationKpa, 0, 'f', 1));
    m_plot.setLevel(m_releaseLevel, releaseKpa, trLive("release %1 kPa").arg(releaseKpa, 0, 'f', 1));
}

void LiveScreenCharts::invalidate()
{
    m_history = nullptr;
    m_plot.invalidateCanvases(); // the history was cleared: what was drawn is gone
}

void LiveScreenCharts::show(const LiveHistory &history, TimeSpan span)
{
    if (m_history != &history) {
        // Every trace reads the history where it is: nothing is copied per frame.
        for (const Feed &f : m_feeds) {
            const LiveChannel channel = f.channel;
            m_plot.setSource(f.series, {[&history, channel](double t0, double t1) {
                                            return history.window(channel, t0, t1);
                                        },
                                        [&history] { return history.revision(); }});
        }
        m_history = &history;
    }
    m_plot.setTimeRange(span.fromS, span.toS);
    showStates(history, span);
}

void LiveScreenCharts::showStates(const LiveHistory &history, TimeSpan span)
{
    std::vector<BandSegment> segments;
    const auto states = history.window(LiveChannel::ControllerState, span.fromS - kLeadS, span.toS);
    for (std::size_t i = 0; i < states.size();) {
        std::size_t j = i + 1;
        while (j < states.size() && states[j].value == states[i].value)
            ++j;
        const double end = j < states.size() ? states[j].timeS : states.back().timeS;
        const int state = int(states[i].value);
        segments.push_back({states[i].timeS, end, stateColor(state), stateName(state)});
        i = j;
    }
    m_plot.setBand(m_statePane, segments);
}

QColor LiveScreenCharts::stateColor(int state)
{
    return stateColour(control::ControllerState(state)); // the strip's badge and the band agree
}

QString LiveScreenCharts::stateName(int state)
{
    return displayName(control::ControllerState(state));
}
} // namespace sare::ui
