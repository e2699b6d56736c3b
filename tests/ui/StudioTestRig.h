#pragma once
// The workstation as sare-studio composes it (app/studio/StudioWorkstation),
// for the shell's GUI tests, without a database unless given one. Settings go to a private directory so
// copies of a test can run side by side.

#include "app/studio/StudioWorkstation.h"
#include "devices/runtime/SuitSession.h"
#include "ui/MainWindow.h"
#include "ui/SuitConnection.h"
#include "ui/WindowCapture.h"
#include "ui/screens/ConnectionScreen.h"
#include "ui/screens/FaultHistoryScreen.h"

#include <QCoreApplication>
#include <QDir>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

namespace sare::testing {

// Call once per test process, before any QSettings is made.
inline void usePrivateSettings(const QTemporaryDir &dir)
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("SARE Studio Test"));
    QCoreApplication::setApplicationName(QStringLiteral("shell"));
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir.path());
}

inline QString screenshotPath(const QString &name)
{
    const QString dir = QCoreApplication::applicationDirPath() + QStringLiteral("/screenshots");
    QDir().mkpath(dir);
    return dir + QLatin1Char('/') + name + QStringLiteral(".png");
}

struct StudioTestRig {
    // database: null for the shell without one (nothing kept), or a studio database to keep.
    explicit StudioTestRig(storage::StudioDatabase *database = nullptr, const control::Actor &actor = {})
        : workstation(database, actor)
    {
    }
    studio::StudioWorkstation workstation;
    ui::SuitConnection &connection = workstation.connection();
    ui::MainWindow &window = workstation.window();
    ui::ConnectionScreen *connectionScreen = workstation.connectionScreen();
    ui::FaultHistoryScreen *faultScreen = workstation.faultScreen();
    ui::EmergencyStopFilter &estop = workstation.emergencyStopFilter();

    control::ControllerState state() const
    {
        return connection.session() ? connection.session()->status().controllerState
                                    : control::ControllerState::Disarmed;
    }
    bool bothNodesOnline() const
    {
        if (!connection.session())
            return false;
        const runtime::SessionStatus st = connection.session()->status();
        return st.statistics.online(devices::NodeId::Sks) && st.statistics.online(devices::NodeId::Actuator);
    }
    // Writes the window at 1024×640 and 1920×1080 under the build tree; false if either fails.
    bool capture(const QString &name)
    {
        bool ok = true;
        for (const QSize size : {QSize(1024, 640), QSize(1920, 1080)}) {
            window.resize(size);
            QTest::qWait(250);                // let the timers refresh the figures at the new size
            ok = ok && window.size() == size; // the screens' minimum sizes let it fit
            ok =
                ok &&
                ui::captureWidgetToPng(
                    &window,
                    screenshotPath(QStringLiteral("%1-%2x%3").arg(name).arg(size.width()).arg(size.height())))
                    .isEmpty();
        }
        return ok;
    }
};

} // namespace sare::testing
