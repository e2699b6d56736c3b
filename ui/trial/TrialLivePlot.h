#pragma once
// The Trials screen's live view beside the cues (docs/trials.md): the last
// 20 s of the SKS strain with the protocol's lift-detection levels, the
// actuator's thrust (the assist force) on the right axis, so the operator
// sees the subject's lifts while cueing (the controller state is in the
// window's state tile above). Drawn by the Live screen's TimePlotStack from
// the LiveHistory, only while it is on screen. LiveHistory holds no EMG.

#include <QWidget>

namespace sare::ui {

class LiveHistory;
class TimePlotStack;

class TrialLivePlot : public QWidget {
    Q_OBJECT
public:
    explicit TrialLivePlot(LiveHistory &history, QWidget *parent = nullptr);

    // The strain a lift must exceed to start and fall below to end (NaN hides them).
    void setLiftLevels(double upperPct, double lowerPct);
    static constexpr double spanS() { return 20.0; }

    TimePlotStack &plot() { return *m_plot; }
    int strainSeries() const { return m_strain; }
    int thrustSeries() const { return m_thrust; }

    void refresh(); // the history's newest span (the history calls it as it drains)

private:
    LiveHistory &m_history;
    TimePlotStack *m_plot = nullptr;
    int m_strain = -1;
    int m_thrust = -1;
    int m_upperLevel = -1;
    int m_lowerLevel = -1;
};

} // namespace sare::ui
