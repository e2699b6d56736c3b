#pragma once
// `sare-studio --bench-ui SECONDS` (issue 10, "Performance"): the live view
// with every live signal on screen in a 10 s window, fed by a real session
// (the simulated suit, armed), measured for its redraw rate and the process's
// CPU time over wall time (getrusage), normally or minimised. Goal: 60 fps
// under 30 % of one core, under 5 % minimised.

#include <QSize>
#include <QString>

class QWidget;

namespace sare::ui {

class LiveScreen;
class SuitConnection;

struct UiBenchmarkOptions {
    QString connection = QStringLiteral("sim");
    double seconds = 10.0;
    double warmupS = 1.5; // connect, arm, fill the first window before measuring
    double windowS = 10.0;
    bool minimised = false;
    QSize size{1280, 800};
};

struct UiBenchmarkResult {
    QString error; // empty on success
    double seconds = 0.0;
    int frames = 0;             // replots of the live charts
    int scrolledPaneFrames = 0; // pane frames drawn by shifting the last one (ScrollingCanvas)
    int wholePaneFrames = 0;    // pane frames drawn whole
    double fps = 0.0;
    double processCpuPercent = 0.0;   // of one core, every thread (GUI, link, writer, simulated suit)
    double guiThreadCpuPercent = 0.0; // of one core, the GUI thread alone
    double loadAverage1Min = -1.0;
    bool minimised = false;
    QSize size;
};

// Connects `connection` (options.connection) unless it is connected, arms, shows `window` (which
// holds `screen`, the live screen on show) at options.size or minimised, and measures.
UiBenchmarkResult runUiBenchmark(QWidget &window, LiveScreen &screen, SuitConnection &connection,
                                 const UiBenchmarkOptions &options);
QString describe(const UiBenchmarkResult &result);

} // namespace sare::ui
