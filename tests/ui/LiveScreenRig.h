#pragma once
// A LiveScreen on hand-pushed samples (no suit), for the live view's GUI tests
// (tst_livescreen, tst_livescreenscrollback), and where their screenshots go.

#include "app/studio/StudioSessionFactory.h"
#include "devices/LiveSignals.h"
#include "devices/runtime/SuitSession.h"
#include "ui/LiveHistory.h"
#include "ui/SuitConnection.h"
#include "ui/WindowCapture.h"
#include "ui/plot/TimePlotStack.h"
#include "ui/screens/LiveScreen.h"
#include "ui/screens/LiveScreenCharts.h"
#include "ui/widgets/NumericReadout.h"
#include "ui/widgets/SpineGauge.h"

#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QPushButton>
#include <QScrollBar>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>
#include <QVBoxLayout>

using namespace sare;
using ui::LiveChannel;

namespace live_rig {

// A screen on hand-pushed samples: every channel at rateHz from 0 to untilS, value = f(t).
struct Rig {
    studio::StudioSessionFactory factory;
    devices::LiveSignals live;
    ui::SuitConnection connection{factory, live};
    ui::LiveHistory history{live};
    QWidget window;
    ui::LiveScreen *screen = nullptr;

    Rig()
    {
        auto *layout = new QVBoxLayout(&window);
        screen = new ui::LiveScreen(history, connection, &window);
        layout->addWidget(screen);
        window.resize(1024, 640);
    }
    void push(double fromS, double untilS, double rateHz)
    {
        for (double t = fromS; t <= untilS; t += 1.0 / rateHz) {
            live.pressureKpa.push(t, 300.0 - t / 10.0);
            live.strainPct.push(t, t / 100.0);
            live.curvaturePerM.push(t, 0.1);
            live.lumbarFlexionDeg.push(t, 20.0);
            live.strokeMm.push(t, 10.0);
            live.strokeCommandMm.push(t, 11.0);
            live.thrustN.push(t, 500.0);
            live.linePressureMpa.push(t, 2.0);
            live.controllerState.push(t, t < untilS / 2 ? 0.0 : 2.0);
        }
        history.drain();
    }
    // The top pane's canvas: where the mouse zooms, pans and points.
    QWidget *canvas() const { return screen->plot()->canvas(0); }
    bool showAndWait()
    {
        window.show();
        return QTest::qWaitForWindowExposed(&window);
    }
    void settle() // lets the queued replot run
    {
        QCoreApplication::processEvents();
        QCoreApplication::processEvents();
    }
};

inline QString screenshotPath(const QString &name)
{
    const QString dir = QCoreApplication::applicationDirPath() + QStringLiteral("/screenshots");
    QDir().mkpath(dir);
    return dir + QLatin1Char('/') + name + QStringLiteral(".png");
}

} // namespace live_rig

using namespace live_rig;
