#include "app/studio/StudioWorkstation.h"

#include "core/storage/StudioDatabase.h"
#include "devices/runtime/SuitSession.h"
#include "ui/SafetyStrip.h"
#include "ui/screens/ConnectionScreen.h"
#include "ui/screens/FaultHistoryScreen.h"
#include "ui/screens/FittingScreen.h"
#include "ui/screens/LiveScreen.h"
#include "ui/screens/ParameterEditor.h"
#include "ui/screens/ReportsScreen.h"
#include "ui/screens/ThresholdsScreen.h"
#include "ui/screens/TrialScreen.h"

namespace sare::studio {

StudioWorkstation::StudioWorkstation(storage::StudioDatabase *database, const control::Actor &actor)
{
    m_history.start();
    // A new session starts its own time base: the charts and captures must not mix two.
    QObject::connect(&m_connection, &ui::SuitConnection::sessionOpened, &m_history,
                     [this](runtime::SuitSession *) { m_history.clear(); });
    m_window.watchConnection(m_connection, &m_guard);
    auto *strip = new ui::SafetyStrip(m_connection);
    strip->setLiveHistory(&m_history); // where the actuator is held after an E-stop
    m_window.setSafetyStrip(strip);
    addScreens(database, actor);
}

StudioWorkstation::~StudioWorkstation()
{
    m_connection.disconnectSuit(); // stop the controller and the simulated suit before the screens go
}

void StudioWorkstation::addScreens(storage::StudioDatabase *database, const control::Actor &actor)
{
    m_connectionScreen = new ui::ConnectionScreen(m_connection, &m_guard);
    m_window.addScreen(QStringLiteral("connection"), m_connectionScreen, QObject::tr("Connection"));
    QObject::connect(&m_window, &ui::MainWindow::connectRequested, m_connectionScreen,
                     [s = m_connectionScreen] { s->focusConnection(); });

    m_liveScreen = new ui::LiveScreen(m_history, m_connection);
    m_window.addScreen(QStringLiteral("live"), m_liveScreen, QObject::tr("Live"));

    m_thresholdsScreen = new ui::ThresholdsScreen(m_connection, database);
    m_thresholdsScreen->setOperator(actor);
    m_window.addScreen(QStringLiteral("thresholds"), m_thresholdsScreen, QObject::tr("Thresholds"));

    m_fittingScreen = new ui::FittingScreen(m_history, m_connection, database);
    m_window.addScreen(ui::FittingScreen::screenId(), m_fittingScreen, QObject::tr("Fitting"));
    // A fitting's suggestions are staged for review on the thresholds screen, never applied by
    // themselves; a saved fitting makes its worker's baseline the cross-checks' reference.
    QObject::connect(m_fittingScreen, &ui::FittingScreen::reviewThresholdsRequested, m_thresholdsScreen,
                     [this](const QMap<QString, double> &values) {
                         QStringList refused;
                         m_thresholdsScreen->editor().stageMany(
                             values, QObject::tr("thresholds suggested by fitting"), &refused);
                         m_window.showScreen(QStringLiteral("thresholds"));
                     });
    QObject::connect(m_fittingScreen, &ui::FittingScreen::fittingSaved, m_thresholdsScreen,
                     [this, database](qint64 workerId, qint64) {
                         m_thresholdsScreen->setWorker(workerId);
                         if (const auto f = database ? database->latestFitting(workerId) : std::nullopt)
                             m_thresholdsScreen->setSubjectContext({f->baselineMeanKpa});
                     });

    m_faultScreen = new ui::FaultHistoryScreen(m_connection);
    m_window.addScreen(QStringLiteral("faults"), m_faultScreen, QObject::tr("Faults"));

    m_trialScreen = new ui::TrialScreen(m_connection, m_history, database);
    m_trialScreen->setOperatorName(actor.name);
    m_window.addScreen(ui::TrialScreen::screenId(), m_trialScreen, QObject::tr("Trials"));

    m_reportsScreen = new ui::ReportsScreen;
    m_reportsScreen->setDatabase(database, actor.name);
    m_window.addScreen(ui::ReportsScreen::screenId(), m_reportsScreen, QObject::tr("Reports"));
}

} // namespace sare::studio
