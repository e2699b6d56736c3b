#include "ui/UiBenchmark.h"

#include "devices/LiveSignals.h"
#include "devices/runtime/SuitSession.h"
#include "ui/LiveHistory.h"
#include "ui/SuitConnection.h"
#include "ui/plot/TimePlotStack.h"
#include "ui/screens/LiveScreen.h"

#include <QElapsedTimer>
#include <QEventLoop>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cstdlib>
#include <sys/resource.h>

namespace sare::ui {

namespace {
double cpuSeconds(int who)
{
    rusage u{};
    getrusage(who, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
void runEventLoopFor(double seconds)
{
    QEventLoop loop;
    QTimer::singleShot(int(seconds * 1000.0), Qt::PreciseTimer, &loop, &QEventLoop::quit);
    loop.exec();
}
} // namespace

UiBenchmarkResult runUiBenchmark(QWidget &window, LiveScreen &screen, SuitConnection &connection,
                                 const UiBenchmarkOptions &options)
{
    UiBenchmarkResult result;
    result.minimised = options.minimised;
    result.size = options.size;
    if (!connection.session() && !connection.connectTo(options.connection, &result.error))
        return result;
    screen.setWindowS(options.windowS);
    window.resize(options.size);
    if (options.minimised)
        window.showMinimized();
    else
        window.show();
    runEventLoopFor(options.warmupS / 2);
    connection.session()->arm(); // the stroke and the state band move too
    runEventLoopFor(options.warmupS / 2);

    const int frames0 = screen.plot()->replotCount();
    const int scrolled0 = screen.plot()->scrolledFrames(), whole0 = screen.plot()->wholeFrames();
    const double process0 = cpuSeconds(RUSAGE_SELF), gui0 = cpuSeconds(RUSAGE_THREAD);
    QElapsedTimer wall;
    wall.start();
    runEventLoopFor(options.seconds);
    const double elapsed = double(wall.nsecsElapsed()) * 1e-9;
    result.seconds = elapsed;
    result.frames = screen.plot()->replotCount() - frames0;
    result.scrolledPaneFrames = screen.plot()->scrolledFrames() - scrolled0;
    result.wholePaneFrames = screen.plot()->wholeFrames() - whole0;
    result.fps = result.frames / elapsed;
    result.processCpuPercent = 100.0 * (cpuSeconds(RUSAGE_SELF) - process0) / elapsed;
    result.guiThreadCpuPercent = 100.0 * (cpuSeconds(RUSAGE_THREAD) - gui0) / elapsed;
    double load[1] = {-1.0};
    if (getloadavg(load, 1) == 1)
        result.loadAverage1Min = load[0];
    connection.disconnectSuit();
    return result;
}

QString describe(const UiBenchmarkResult &r)
{
    if (!r.error.isEmpty())
        return QObject::tr("bench-ui: cannot connect: %1\n").arg(r.error);
    return QObject::tr("bench-ui: live view %1x%2, %3, every live signal in a 10 s window, %4 s measured\n"
                       "  redraw rate  %5 fps (%6 frames; pane frames %12 scrolled, %13 drawn whole)\n"
                       "  process CPU  %7 % of one core (GUI thread %8 %, link and simulated suit %9 %)\n"
                       "  load average %10 over 1 min, %11 cores\n")
        .arg(r.size.width())
        .arg(r.size.height())
        .arg(r.minimised ? QObject::tr("minimised") : QObject::tr("shown"))
        .arg(r.seconds, 0, 'f', 1)
        .arg(r.fps, 0, 'f', 1)
        .arg(r.frames)
        .arg(r.processCpuPercent, 0, 'f', 1)
        .arg(r.guiThreadCpuPercent, 0, 'f', 1)
        .arg(std::max(0.0, r.processCpuPercent - r.guiThreadCpuPercent), 0, 'f', 1)
        .arg(r.loadAverage1Min, 0, 'f', 2)
        .arg(QThread::idealThreadCount())
        .arg(r.scrolledPaneFrames)
        .arg(r.wholePaneFrames);
}

} // namespace sare::ui
