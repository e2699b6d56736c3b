#pragma once
// Live view of the suit: SKS pressure with the activation threshold, strain
// and lumbar flexion, curvature, actuator stroke (commanded and actual) and
// line pressure, each over the last 10 s. Drains the link's buffers on a
// timer, so a busy GUI only drops display frames, never control.

#include <QWidget>
#include <vector>

class QLabel;
class QTimer;

namespace sare::devices {
struct LiveSignals;
class LiveSignalBuffer;
} // namespace sare::devices

namespace sare::ui {

class StripChart;

class LiveScreen : public QWidget {
    Q_OBJECT
public:
    explicit LiveScreen(devices::LiveSignals &live, QWidget *parent = nullptr);

    void setActivationThresholdKpa(double kpa);
    void setRefreshRateHz(int hz);
    // Drains every buffer into the charts and redraws (the timer calls this).
    void refresh();

    StripChart *pressureChart() const { return m_pressure; }
    StripChart *strainChart() const { return m_strain; }
    StripChart *curvatureChart() const { return m_curvature; }
    StripChart *actuatorChart() const { return m_actuator; }

private:
    struct Feed {
        devices::LiveSignalBuffer *buffer;
        StripChart *chart;
        int series;
    };
    void addFeed(devices::LiveSignalBuffer &buffer, StripChart *chart, int series);

    StripChart *m_pressure = nullptr;
    StripChart *m_strain = nullptr;
    StripChart *m_curvature = nullptr;
    StripChart *m_actuator = nullptr;
    QLabel *m_readout = nullptr;
    QTimer *m_timer = nullptr;
    std::vector<Feed> m_feeds;
};

} // namespace sare::ui
