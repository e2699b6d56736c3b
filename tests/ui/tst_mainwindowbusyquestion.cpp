// MainWindow's question before quitting or disconnecting while a trial runs (MainWindowBusy.cpp),
// as app/studio composes it: Ctrl+Q during an unassisted scenario (the suit not armed) asks
// "A trial is running (scenario 1 of 2, …) — stop it and quit?"; Cancel keeps the trial running
// and the window open; OK stops the trial, kept interrupted (resumable) in the studio database,
// and the window closes. File ▸ Disconnect asks the same.

#include "StudioTestRig.h"
#include "TrialScreenRig.h"
#include "core/storage/StudioDatabase.h"
#include "core/storage/TrialStore.h"

#include <QAction>
#include <QMessageBox>

using namespace sare;
using namespace sare::testing;

class TestMainWindowBusyQuestion : public QObject {
    Q_OBJECT
    QTemporaryDir m_settings;
    QTemporaryDir m_dir;

    // Answers the busy question the next event loop run shows; returns what it said.
    static void answer(QMessageBox::StandardButton button, QString *text)
    {
        QTimer::singleShot(50, [button, text] {
            if (auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget())) {
                *text = box->text() + QLatin1Char('\n') + box->informativeText() + QLatin1Char('\n') +
                        box->button(QMessageBox::Cancel)->text();
                box->button(button)->click();
            }
        });
    }

private Q_SLOTS:
    void initTestCase() { usePrivateSettings(m_settings); }

    void quittingOrDisconnectingDuringATrialAsksArmedOrNot()
    {
        QString error;
        auto db = storage::StudioDatabase::open(m_dir.filePath(QStringLiteral("busy.sqlite")), &error);
        QVERIFY2(db, qPrintable(error));
        studio::StudioWorkstation workstation(db.get(), {QStringLiteral("Operator A")});
        ui::MainWindow &window = workstation.window();
        ui::SuitConnection &connection = workstation.connection();
        ui::TrialScreen *screen = workstation.trialScreen();
        window.resize(1280, 800);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(connection.connectTo(QStringLiteral("sim")));
        QVERIFY(QTest::qWaitFor(
            [&] {
                const runtime::SessionStatus st = connection.session()->status();
                return st.statistics.online(devices::NodeId::Sks) &&
                       st.statistics.online(devices::NodeId::Actuator);
            },
            kTimeoutMs));
        // An unassisted scenario first: nothing is armed, so only the trial makes quitting matter.
        const QString protocol =
            writeProtocol(m_dir, QStringLiteral("busy.json"),
                          {{QStringLiteral("scenarios"), QJsonArray{QStringLiteral("unloaded-unassisted"),
                                                                    QStringLiteral("loaded-unassisted")}},
                           {QStringLiteral("baseline_s"), 0},
                           {QStringLiteral("lifts_per_scenario"), 10}});
        screen->setup().setProtocolFile(protocol);
        screen->setup().setSubject(QStringLiteral("Q01"), 1);
        screen->setup().setOutputDir(m_dir.filePath(QStringLiteral("busy")));
        QVERIFY(window.showScreen(ui::TrialScreen::screenId()));
        screen->primaryAction(); // Start trial
        QVERIFY(screen->driver().isRunning());
        QTRY_COMPARE_WITH_TIMEOUT(screen->driver().runner()->phase(), TrialPhase::Instructions, kTimeoutMs);
        screen->primaryAction(); // Begin lifting
        QTRY_COMPARE_WITH_TIMEOUT(screen->driver().runner()->phase(), TrialPhase::Lifting, kTimeoutMs);
        QVERIFY(!connection.isAssistActive());

        // Ctrl+Q, Cancel: the trial goes on, the window stays.
        QString said;
        answer(QMessageBox::Cancel, &said);
        QTest::keyClick(&window, Qt::Key_Q, Qt::ControlModifier);
        QTRY_VERIFY_WITH_TIMEOUT(!said.isEmpty(), kTimeoutMs);
        QVERIFY2(said.startsWith(QStringLiteral("A trial is running (scenario 1 of 2, lift ")) &&
                     said.contains(QStringLiteral(" of 10) — stop it and quit?")),
                 qPrintable(said));
        QVERIFY(said.contains(QStringLiteral("Esc is the E-stop; cancel with Cancel (Alt+C)")));
        QVERIFY(said.endsWith(QStringLiteral("&Cancel")));
        QTest::qWait(100);
        QVERIFY(window.isVisible());
        QVERIFY(screen->driver().isRunning());

        // File ▸ Disconnect asks too; Cancel keeps the session.
        said.clear();
        answer(QMessageBox::Cancel, &said);
        window.findChild<QAction *>(QStringLiteral("actionDisconnect"))->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(!said.isEmpty(), kTimeoutMs);
        QVERIFY2(said.contains(QStringLiteral("— stop it and disconnect?")), qPrintable(said));
        QVERIFY(connection.session() && screen->driver().isRunning());

        // Ctrl+Q, OK: stopped safely, stored interrupted (resumable), and the window closes.
        said.clear();
        answer(QMessageBox::Ok, &said);
        window.activateWindow(); // the shortcut is the active window's; the last question had it
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QTest::keyClick(&window, Qt::Key_Q, Qt::ControlModifier);
        QTRY_VERIFY_WITH_TIMEOUT(!window.isVisible(), kTimeoutMs);
        QVERIFY(!screen->driver().isRunning());
        storage::TrialStore store(*db);
        const QList<storage::StoredTrial> trials = store.trials(std::nullopt);
        QCOMPARE(trials.size(), 1);
        QCOMPARE(trials[0].state, storage::TrialState::Interrupted);
        QVERIFY2(trials[0].note.contains(QStringLiteral("quit")), qPrintable(trials[0].note));
        connection.disconnectSuit();
    }
};

QTEST_MAIN(TestMainWindowBusyQuestion)
#include "tst_mainwindowbusyquestion.moc"
