#include "app/studio/StudioWorkstation.h"

#include "app/studio/QuitSignals.h"
#include "core/storage/StudioDatabase.h"
#include "devices/runtime/FaultHistoryRecorder.h"
#include "devices/runtime/SuitSession.h"
#include "ui/SafetyStrip.h"
#include "ui/screens/AuditTrailView.h"
#include "ui/screens/ConnectionScreen.h"
#include "ui/screens/FaultHistoryScreen.h"
#include "ui/screens/FittingScreen.h"
#include "ui/screens/LiveScreen.h"
#include "ui/screens/ParameterEditor.h"
#include "ui/screens/ParameterSetBar.h"
#include "ui/screens/ReportsScreen.h"
#include "ui/screens/ThresholdsScreen.h"
#include "ui/screens/TrialScreen.h"
#include "ui/trial/LiveTrialDriver.h"

namespace sare::studio {

StudioWorkstation::StudioWorkstation(storage::StudioDatabase *database, const control::Actor &actor)
{
    m_analysisPool.setMaxThreadCount(1);
    m_history.start();
    // A new session starts its own time base: the charts and captures must not mix two.
    QObject::connect(&m_connection, &ui::SuitConnection::sessionOpened, &m_history,
                     [this](runtime::SuitSession *) { m_history.clear(); });
    m_window.watchConnection(m_connection, &m_guard);
    // A studio working on the study server itself has nothing to push to it.
    m_window.setStudyPushSource(database && !database->isServer() ? database->path() : QString(), actor.name);
    auto *strip = new ui::SafetyStrip(m_connection);
    strip->setLiveHistory(&m_history); // where the actuator is held after an E-stop
    m_window.setSafetyStrip(strip);
    addScreens(database, actor);
}

StudioWorkstation::~StudioWorkstation()
{
    m_connection.disconnectSuit(); // stop the controller and the simulated suit before the screens go
}

void StudioWorkstation::quitForSignal(int signalNumber)
{
    m_window.quitWithoutAsking(QObject::tr("the program received %1").arg(QuitSignals::name(signalNumber)));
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
    m_thresholdsScreen->setLiveHistory(&m_history); // the what-if preview's lifts
    m_window.addScreen(QStringLiteral("thresholds"), m_thresholdsScreen, QObject::tr("Thresholds"));
    // The chain as verified at open and at every later check, on the strip (docs/architecture.md).
    if (auto *strip = m_window.findChild<ui::SafetyStrip *>()) {
        QObject::connect(&m_thresholdsScreen->auditTrail(), &ui::AuditTrailView::chainChecked, strip,
                         &ui::SafetyStrip::setAuditChain);
        strip->setAuditChain(m_thresholdsScreen->auditTrail().chainState());
    }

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

    // Faults go to the database as they happen, whichever screen is shown, and stay there
    // across reconnects: the recorder follows every session the connection opens.
    if (database) {
        m_faultRecorder = std::make_unique<runtime::FaultHistoryRecorder>(*database, actor.name);
        QObject::connect(&m_connection, &ui::SuitConnection::sessionOpened, m_faultRecorder.get(),
                         [this](runtime::SuitSession *s) {
                             m_faultRecorder->attach(*s, m_connection.connectionString());
                         });
        QObject::connect(&m_connection, &ui::SuitConnection::sessionClosing, m_faultRecorder.get(),
                         [this](runtime::SuitSession *) { m_faultRecorder->detach(); });
    }
    m_faultScreen = new ui::FaultHistoryScreen(m_connection, m_faultRecorder.get());
    m_window.addScreen(QStringLiteral("faults"), m_faultScreen, QObject::tr("Faults"));

    m_trialScreen = new ui::TrialScreen(m_connection, m_history, database);
    m_trialScreen->setOperatorName(actor.name);
    m_trialScreen->driver().setAnalysisPool(&m_analysisPool);
    m_window.addScreen(ui::TrialScreen::screenId(), m_trialScreen, QObject::tr("Trials"));
    // The controller did not hold the trial's parameter set: stage it on the Thresholds screen for
    // the operator to review and apply (never applied by the Trials screen itself).
    QObject::connect(m_trialScreen, &ui::TrialScreen::loadParameterSetRequested, m_thresholdsScreen,
                     [this](std::optional<qint64> workerId, qint64 setId) {
                         m_thresholdsScreen->setWorker(workerId);
                         QString error;
                         m_thresholdsScreen->parameterSets().loadFromDatabase(setId, &error);
                         m_window.showScreen(QStringLiteral("thresholds"));
                     });
    // Quitting or disconnecting during a trial asks first, armed or not, and stops it resumable.
    m_window.setBusyQuestion([s = m_trialScreen] { return s->busyDescription(); },
                             [s = m_trialScreen](const QString &why) { s->interruptTrial(why); });

    m_reportsScreen = new ui::ReportsScreen;
    m_reportsScreen->setDatabase(database, actor.name);
    m_reportsScreen->setAnalysisPool(&m_analysisPool);
    m_window.addScreen(ui::ReportsScreen::screenId(), m_reportsScreen, QObject::tr("Reports"));
}

} // namespace sare::studio
