#pragma once
// The Trials screen on the simulated suit as app/studio composes it, for the
// trial screen's GUI tests (tst_trialscreen, tst_trialscreendb): a short
// protocol file, the recordings' annotations, and a rig that presses Begin
// lifting whenever the runner waits for the operator.

#include "app/studio/StudioSessionFactory.h"
#include "core/storage/RecordingReader.h"
#include "devices/LiveSignals.h"
#include "devices/runtime/SuitSession.h"
#include "ui/LiveHistory.h"
#include "ui/MainWindow.h"
#include "ui/SafetyStrip.h"
#include "ui/SuitConnection.h"
#include "ui/WindowCapture.h"
#include "ui/screens/TrialScreen.h"
#include "ui/trial/LiveTrialDriver.h"
#include "ui/trial/TrialSetupPanel.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <functional>
#include <initializer_list>

namespace sare::testing {

using trial::TrialPhase;

inline constexpr int kTimeoutMs = 5000;
inline constexpr double kLiftPeriodS = 3.6; // the simulated worker's cadence (a lift every 3.6 s)

inline QString writeProtocol(const QTemporaryDir &dir, const QString &name, const QJsonObject &changes)
{
    QJsonObject o{{QStringLiteral("format"), QStringLiteral("sare-protocol")},
                  {QStringLiteral("version"), 1},
                  {QStringLiteral("name"), QStringLiteral("short test protocol")},
                  {QStringLiteral("scenarios"),
                   QJsonArray{QStringLiteral("unloaded-unassisted"), QStringLiteral("loaded-unassisted"),
                              QStringLiteral("unloaded-assisted"), QStringLiteral("loaded-assisted")}},
                  {QStringLiteral("order"), QStringLiteral("fixed")},
                  {QStringLiteral("load_mass_kg"), 5},
                  {QStringLiteral("lifts_per_scenario"), 2},
                  {QStringLiteral("cadence_s"), kLiftPeriodS},
                  {QStringLiteral("rest_s"), 2},
                  {QStringLiteral("relaxation_s"), 0},
                  {QStringLiteral("baseline_s"), 2},
                  {QStringLiteral("countdown_s"), 0.5},
                  {QStringLiteral("normalisation"), QStringLiteral("none")}};
    for (auto it = changes.begin(); it != changes.end(); ++it)
        o[it.key()] = it.value();
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(QJsonDocument(o).toJson()) < 0)
        return {};
    return path;
}

inline QStringList annotations(const QString &path)
{
    QStringList texts;
    const storage::Recording r = storage::RecordingReader().read(path);
    for (const storage::Event &e : r.events)
        texts << e.text;
    return texts;
}

// The workstation with the trials screen, as app/studio composes it.
struct Rig {
    devices::LiveSignals live;
    studio::StudioSessionFactory factory;
    ui::SuitConnection connection{factory, live};
    ui::LiveHistory history{live};
    ui::MainWindow window;
    ui::TrialScreen *screen = nullptr;

    explicit Rig(storage::StudioDatabase *database = nullptr)
    {
        factory.setSimulatedLiftPeriodS(kLiftPeriodS);
        history.setDrainIntervalMs(20);
        history.start();
        clearHistoryOnNewSession();
        window.watchConnection(connection, nullptr);
        window.setSafetyStrip(new ui::SafetyStrip(connection));
        screen = new ui::TrialScreen(connection, history, database);
        window.addScreen(ui::TrialScreen::screenId(), screen, QStringLiteral("Trials"));
        window.showScreen(ui::TrialScreen::screenId());
        window.resize(1280, 800);
        window.show();
    }
    ~Rig() { connection.disconnectSuit(); }
    void clearHistoryOnNewSession()
    {
        QObject::connect(&connection, &ui::SuitConnection::sessionOpened, &history,
                         [this] { history.clear(); });
    }
    bool open()
    {
        if (!connection.connectTo(QStringLiteral("sim")))
            return false;
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < kTimeoutMs) {
            const runtime::SessionStatus st = connection.session()->status();
            if (st.statistics.online(devices::NodeId::Sks) && st.statistics.online(devices::NodeId::Actuator))
                return true;
            QTest::qWait(20);
        }
        return false;
    }
    QPushButton *button(const char *name) { return window.findChild<QPushButton *>(QLatin1String(name)); }
    const trial::TrialRunner *runner() { return screen->driver().runner(); }
    TrialPhase phase() { return runner() ? runner()->phase() : TrialPhase::Prepare; }
    // Waits for done(), pressing Begin lifting whenever the runner waits for the operator.
    bool runUntil(const std::function<bool()> &done, int timeoutMs)
    {
        QElapsedTimer t;
        t.start();
        while (!done()) {
            if (t.elapsed() > timeoutMs) {
                const runtime::SessionStatus st =
                    connection.session() ? connection.session()->status() : runtime::SessionStatus{};
                const auto stroke = history.latest(ui::LiveChannel::StrokeMm);
                qWarning(
                    "timed out in phase %s of scenario %d (%s), controller %s, fault %s, last refusal: %s, "
                    "stroke %.2f mm at %.2f s",
                    qPrintable(trial::trialPhaseName(phase())), runner() ? runner()->scenarioPosition() : -1,
                    runner() ? qPrintable(runner()->record().abortReason) : "",
                    control::toString(st.controllerState), control::toString(st.latchedFault),
                    control::toString(st.lastRefusal), stroke ? stroke->value : -1.0,
                    stroke ? stroke->timeS : -1.0);
                return false;
            }
            if (phase() == TrialPhase::Instructions && button("trialStartButton")->isEnabled())
                QTest::mouseClick(button("trialStartButton"), Qt::LeftButton);
            QTest::qWait(10);
        }
        return true;
    }
    bool capture(const QString &name,
                 std::initializer_list<QSize> sizes = {QSize(1024, 640), QSize(1920, 1080)})
    {
        const QString dir = QCoreApplication::applicationDirPath() + QStringLiteral("/screenshots");
        QDir().mkpath(dir);
        bool ok = true;
        const QSize before = window.size();
        for (const QSize size : sizes) {
            window.resize(size);
            QTest::qWait(120);
            ok = ok && window.size() == size;
            ok = ok &&
                 ui::captureWidgetToPng(
                     &window,
                     QStringLiteral("%1/%2-%3x%4.png").arg(dir, name).arg(size.width()).arg(size.height()))
                     .isEmpty();
        }
        window.resize(before);
        return ok;
    }
    void prepare(const QString &protocolFile, const QString &subject, const QString &outDir)
    {
        screen->setup().setProtocolFile(protocolFile);
        screen->setup().setSubject(subject, 1);
        screen->setup().setOutputDir(outDir);
    }
};

// Answers the next modal dialog: a reason typed into an input dialog, or a button of a message box.
inline void answerNextDialog(const std::function<void(QWidget *)> &answer)
{
    QTimer::singleShot(50, [answer] {
        QWidget *modal = QApplication::activeModalWidget();
        if (modal)
            answer(modal);
    });
}
} // namespace sare::testing
