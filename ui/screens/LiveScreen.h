#pragma once
// The operator's live view of the suit (issue 10, "Live view"): the charts of
// LiveScreenCharts over one time axis, readouts in large type beside them and
// a spine figure bending with the measured lumbar flexion. Follows the newest
// data, or pauses to scroll back through the history (LiveHistory keeps 15
// min), zoom (wheel, drag on the time axis) and read values under the mouse.
// Reads only the LiveHistory, redraws when it has new samples, and does no
// work at all while hidden or minimised.

#include "ui/screens/LiveScreenTimeline.h"

#include <QElapsedTimer>
#include <QWidget>
#include <memory>
#include <vector>

class QComboBox;
class QLabel;
class QPushButton;
class QScrollBar;
class QTimer;

namespace sare::runtime {
class SuitSession;
}

namespace sare::ui {

class LiveHistory;
class LiveScreenCharts;
class NumericReadout;
class SpineGauge;
class LinePressureThermo;
class SuitConnection;
class TimePlotStack;
enum class LiveChannel : int;

class LiveScreen : public QWidget {
    Q_OBJECT
public:
    LiveScreen(LiveHistory &history, SuitConnection &connection, QWidget *parent = nullptr);
    ~LiveScreen() override;

    // Brings the charts and readouts up to date and queues one replot; nothing while hidden.
    void refresh();
    bool isDrawing() const; // visible and not minimised

    void setWindowS(double seconds);
    void pause();
    void follow();
    bool isFollowing() const { return m_timeline.isFollowing(); }
    TimeSpan shownSpan() const { return m_span; }
    // Values are read at this time instead of now (the mouse over the charts); NaN: now.
    void setCursorTime(double timeS);

    TimePlotStack *plot() const { return m_plot; }
    LiveScreenCharts *charts() const { return m_charts.get(); }
    SpineGauge *spineGauge() const { return m_spine; }
    LinePressureThermo *linePressureThermo() const { return m_linePressure; }
    NumericReadout *readout(LiveChannel channel) const;
    int refreshCount() const { return m_refreshes; }

    static const std::vector<double> &windowChoicesS();

protected:
    void showEvent(QShowEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    struct Readout {
        LiveChannel channel;
        NumericReadout *widget;
    };
    QWidget *buildControls();
    QWidget *buildReadouts();
    void applyFonts();
    void watchSession(runtime::SuitSession *session);
    void updateThresholds();
    void updateScrollBar(double oldestS, double newestS);
    void updateReadouts();
    void scrollTo(int value);
    double oldestS() const;

    LiveHistory &m_history;
    SuitConnection &m_connection;
    LiveScreenTimeline m_timeline;
    std::unique_ptr<LiveScreenCharts> m_charts;
    TimePlotStack *m_plot = nullptr;
    SpineGauge *m_spine = nullptr;
    LinePressureThermo *m_linePressure = nullptr;
    QPushButton *m_follow = nullptr;
    QComboBox *m_window = nullptr;
    QLabel *m_viewText = nullptr;
    QLabel *m_valuesAt = nullptr;
    QLabel *m_state = nullptr;
    QScrollBar *m_scroll = nullptr;
    std::vector<Readout> m_readouts;
    TimeSpan m_span;
    double m_cursorS;
    double m_lastNewestS = 0.0;
    QElapsedTimer m_sinceReadouts;
    QTimer *m_readoutTimer = nullptr;
    int m_refreshes = 0;
    bool m_updatingScroll = false;
};

} // namespace sare::ui
