#pragma once
// The live view's charts: which signal goes in which pane on which axis, each
// trace reading the LiveHistory where it is (TimePlotStack::setSource: no
// copy per frame), and the controller state as a band.
//
//   pressure (kPa)       SKS pressure, activation and release thresholds
//   strain (%) | (°)     strain; the right axis reads it as lumbar flexion
//   stroke (mm)          actual and commanded
//   thrust (N) | (MPa)   thrust left, line pressure right
//   state                the controller state as coloured intervals

#include "ui/LiveHistory.h"
#include "ui/plot/TimePlotStack.h"
#include "ui/screens/LiveScreenTimeline.h"

#include <QColor>
#include <QString>
#include <array>

namespace sare::model {
struct SpineCurvatureParameters;
}

namespace sare::ui {

struct LiveTrace {
    LiveChannel channel;
    int pane;
    TimePlotStack::Side side;
    QString name;
    QColor color;
    Qt::PenStyle style;
};

class LiveScreenCharts {
public:
    explicit LiveScreenCharts(TimePlotStack &plot);

    // Points the traces at the history (once) and shows the span.
    void show(const LiveHistory &history, TimeSpan span);
    // Points the traces at the history again at the next show().
    void invalidate();
    void setThresholds(double activationKpa, double releaseKpa);
    // The subject's sensor geometry, which turns strain into flexion (the strain pane's right axis).
    void setSpine(const model::SpineCurvatureParameters &parameters);

    int seriesOf(LiveChannel channel) const; // -1 for the state channel (a band, not a series)
    const std::vector<LiveTrace> &traces() const { return m_traces; }
    int pressurePane() const { return 0; }
    int strainPane() const { return m_strainPane; }
    int statePane() const { return m_statePane; }
    int activationLevel() const { return m_activationLevel; }
    int releaseLevel() const { return m_releaseLevel; }

    // Colour and name of a controller state (control::ControllerState as a number).
    static QColor stateColor(int state);
    static QString stateName(int state);

private:
    struct Feed {
        LiveChannel channel;
        int series = -1;
    };
    void showStates(const LiveHistory &history, TimeSpan span);

    TimePlotStack &m_plot;
    std::vector<LiveTrace> m_traces;
    std::vector<Feed> m_feeds;
    const LiveHistory *m_history = nullptr; // the one the traces read
    std::array<int, kLiveChannelCount> m_seriesOf{};
    int m_statePane = -1;
    int m_strainPane = -1;
    int m_activationLevel = -1;
    int m_releaseLevel = -1;
};

} // namespace sare::ui
