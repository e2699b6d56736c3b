// Esc stops the suit from every screen, from an open modal dialog (About) and
// from an open menu, and so does the strip's button: each time the controller
// of the simulated suit reaches its E-stop state. Every dialog says so and
// cancels on Alt+C instead.

#include "StudioTestRig.h"
#include "ui/AboutDialog.h"
#include "ui/LiveHistory.h"

#include <QApplication>
#include <QFileDialog>
#include <QInputDialog>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QWindow>

using namespace sare;

namespace {
constexpr int kTimeoutMs = 5000;
}

class TestEmergencyStop : public QObject {
    Q_OBJECT
    QTemporaryDir m_settings;

    // A fresh session for each context, so each E-stop starts from a running, unstopped suit.
    static bool freshSession(testing::StudioTestRig &rig)
    {
        if (!rig.connection.connectTo(QStringLiteral("sim")))
            return false;
        return QTest::qWaitFor([&] { return rig.bothNodesOnline(); }, kTimeoutMs) &&
               rig.state() != control::ControllerState::EStop;
    }

private Q_SLOTS:
    void initTestCase() { testing::usePrivateSettings(m_settings); }

    void escStopsFromEveryScreen()
    {
        testing::StudioTestRig rig;
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        const QStringList screens = rig.window.screenIds();
        for (const char *id : {"connection", "live", "thresholds", "fitting", "faults"})
            QVERIFY2(screens.contains(QLatin1String(id)), id); // every screen the program has
        for (const QString &id : screens) {
            QVERIFY(freshSession(rig));
            QVERIFY(rig.window.showScreen(id));
            QApplication::processEvents();
            const int before = rig.estop.stopsRequested();
            // Where the key goes is where the operator's focus is on that screen.
            QWidget *target = QApplication::focusWidget() ? QApplication::focusWidget() : &rig.window;
            QTest::keyClick(target, Qt::Key_Escape);
            QCOMPARE(rig.estop.stopsRequested(), before + 1); // one press, one stop request
            QTRY_COMPARE_WITH_TIMEOUT(rig.state(), control::ControllerState::EStop, kTimeoutMs);
            if (id == QLatin1String("faults"))
                QTRY_VERIFY_WITH_TIMEOUT(rig.faultScreen->table()->rowCount() >= 1, kTimeoutMs);
            QVERIFY(rig.capture(QStringLiteral("estop-%1").arg(id)));
        }
    }

    void escStopsWhileTheAboutDialogIsOpen()
    {
        testing::StudioTestRig rig;
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        QVERIFY(freshSession(rig));
        bool stoppedWhileOpen = false;
        bool dialogStillOpen = false;
        QTimer::singleShot(300, this, [&] {
            auto *dialog = qobject_cast<ui::AboutDialog *>(QApplication::activeModalWidget());
            QVERIFY(dialog);
            QTest::keyClick(dialog, Qt::Key_Escape);
            stoppedWhileOpen =
                QTest::qWaitFor([&] { return rig.state() == control::ControllerState::EStop; }, kTimeoutMs);
            dialogStillOpen = dialog->isVisible();
            rig.capture(QStringLiteral("estop-about-dialog"));
            ui::captureWidgetToPng(dialog,
                                   testing::screenshotPath(QStringLiteral("estop-about-dialog-itself")));
            dialog->reject();
        });
        rig.window.showAbout(); // modal: returns when the timer closes it
        QVERIFY(stoppedWhileOpen);
        QVERIFY(dialogStillOpen); // Esc stopped the suit; it did not just close the dialog
    }

    void escStopsWhileAMenuIsOpen()
    {
        testing::StudioTestRig rig;
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        QVERIFY(freshSession(rig));
        auto *file = rig.window.findChild<QMenu *>(QStringLiteral("menuFile"));
        QVERIFY(file);
        file->popup(rig.window.mapToGlobal(QPoint(10, 10)));
        QTRY_VERIFY(QApplication::activePopupWidget() == file);
        QTest::keyClick(file, Qt::Key_Escape);
        QTRY_COMPARE_WITH_TIMEOUT(rig.state(), control::ControllerState::EStop, kTimeoutMs);
        QTRY_VERIFY(!file->isVisible()); // the menu got out of the way of the strip

        // Again, the key arriving through the popup's own platform window.
        QVERIFY(freshSession(rig));
        file->popup(rig.window.mapToGlobal(QPoint(10, 10)));
        QTRY_VERIFY(QApplication::activePopupWidget() == file);
        QVERIFY(file->windowHandle());
        QTest::keyClick(file->windowHandle(), Qt::Key_Escape);
        QTRY_COMPARE_WITH_TIMEOUT(rig.state(), control::ControllerState::EStop, kTimeoutMs);
        QTRY_VERIFY(!file->isVisible());
    }

    void theStripButtonStopsAndAcknowledgeClears()
    {
        testing::StudioTestRig rig;
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        QVERIFY(freshSession(rig));
        auto *button = rig.window.findChild<QPushButton *>(QStringLiteral("estopButton"));
        QVERIFY(button && button->isEnabled());
        QTest::mouseClick(button, Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(rig.state(), control::ControllerState::EStop, kTimeoutMs);
        // Arm while stopped is refused, and the strip says why while the E-stop holds...
        auto *fault = rig.window.findChild<QLabel *>(QStringLiteral("activeFault"));
        rig.connection.session()->arm();
        QTRY_VERIFY(fault->text().contains(QStringLiteral("Refused")));
        auto *acknowledge = rig.window.findChild<QPushButton *>(QStringLiteral("acknowledgeButton"));
        QTRY_VERIFY(acknowledge->isEnabled());
        QTest::mouseClick(acknowledge, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(rig.state() != control::ControllerState::EStop, kTimeoutMs);
        // ...and no longer once the controller has left it.
        QTRY_VERIFY(!fault->text().contains(QStringLiteral("Refused")));
    }

    void theStripSaysWhereTheActuatorIsHeldAndWhatAcknowledgeDoes()
    {
        testing::StudioTestRig rig;
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        auto *state = rig.window.findChild<QLabel *>(QStringLiteral("controllerState"));
        auto *fault = rig.window.findChild<QLabel *>(QStringLiteral("activeFault"));
        QCOMPARE(state->text(), QStringLiteral("No link")); // not "Disarmed": nothing answered yet
        QVERIFY(freshSession(rig));
        QTRY_COMPARE(state->text(), QStringLiteral("Disarmed"));
        // Armed, the simulated worker stoops and the actuator follows; stop it out there.
        QVERIFY(QTest::qWaitFor(
            [&] {
                if (!rig.connection.isAssistActive() && rig.state() == control::ControllerState::Disarmed)
                    rig.connection.session()->arm();
                const auto stroke = rig.workstation.history().latest(ui::LiveChannel::StrokeMm);
                return rig.connection.isAssistActive() && stroke && stroke->value > 5.0;
            },
            20000));
        rig.connection.emergencyStop();
        QTRY_COMPARE_WITH_TIMEOUT(rig.state(), control::ControllerState::EStop, kTimeoutMs);
        QTRY_VERIFY(fault->text().contains(QStringLiteral("Actuator held at")));
        QVERIFY2(fault->text().contains(QStringLiteral(" mm, ")) &&
                     fault->text().contains(QStringLiteral(" N")),
                 qPrintable(fault->text()));
        QVERIFY2(fault->text().contains(QStringLiteral("Acknowledge returns it home (Alt+K)")),
                 qPrintable(fault->text()));
        QCOMPARE(state->text(), QStringLiteral("E-stop"));
        QVERIFY(rig.capture(QStringLiteral("estop-strip")));
        rig.window.resize(1600, 1000);
        QTest::qWait(250);
        QVERIFY(ui::captureWidgetToPng(&rig.window,
                                       testing::screenshotPath(QStringLiteral("estop-strip-1600x1000")))
                    .isEmpty());
    }

    void escThroughThePlatformWindowStopsOnce()
    {
        // As a real key arrives: through the QWindow, then the focus widget and its parents.
        testing::StudioTestRig rig;
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        rig.window.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&rig.window));
        QVERIFY(freshSession(rig));
        rig.window.showScreen(QStringLiteral("live"));
        QTest::keyClick(rig.window.windowHandle(), Qt::Key_Escape);
        QCOMPARE(rig.estop.stopsRequested(), 1);
        QTRY_COMPARE_WITH_TIMEOUT(rig.state(), control::ControllerState::EStop, kTimeoutMs);
        // Other keys pass untouched.
        QTest::keyClick(rig.window.windowHandle(), Qt::Key_A);
        QCOMPARE(rig.estop.stopsRequested(), 1);
    }

    void everyDialogSaysEscIsTheEStopAndCancelsOnAltC()
    {
        testing::StudioTestRig rig; // its filter; the dialogs stand alone, so each takes the keys
        // A dialog Qt builds (the Save set name question), a message box, and the About dialog.
        QInputDialog input;
        input.setLabelText(QStringLiteral("Name of the set:"));
        input.show();
        input.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&input));
        auto *note = input.findChild<QLabel *>(QStringLiteral("escapeNote"));
        QVERIFY(note);
        QCOMPARE(note->text(), QStringLiteral("Esc is the E-stop; cancel with the Cancel button or Alt+C."));
        QVERIFY(note->isVisible());
        ui::captureWidgetToPng(&input, testing::screenshotPath(QStringLiteral("input-escape-note")));
        bool cancelled = false;
        connect(&input, &QDialog::rejected, this, [&] { cancelled = true; });
        QTest::keyClick(&input, Qt::Key_Escape);
        QVERIFY(input.isVisible()); // Esc stopped; it did not cancel
        QVERIFY(!cancelled);
        input.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&input));
        QTest::keyClick(&input, Qt::Key_C, Qt::AltModifier);
        QTRY_VERIFY(cancelled); // a mnemonic animates the click
        QVERIFY(!input.isVisible());

        QMessageBox box(QMessageBox::Question, QStringLiteral("Load"), QStringLiteral("Load the set?"),
                        QMessageBox::Ok | QMessageBox::Cancel);
        box.show();
        QVERIFY(QTest::qWaitForWindowExposed(&box));
        QVERIFY2(box.informativeText().contains(QStringLiteral("Esc is the E-stop")),
                 qPrintable(box.informativeText()));
        QCOMPARE(box.button(QMessageBox::Cancel)->text(), QStringLiteral("&Cancel"));
        box.show(); // shown again: said once
        QCOMPARE(box.informativeText().count(QStringLiteral("E-stop")), 1);
        box.close();

        QFileDialog files(nullptr, QStringLiteral("Export parameter set"));
        files.setOption(QFileDialog::DontUseNativeDialog); // as sare-studio runs (main.cpp)
        files.show();
        QVERIFY(QTest::qWaitForWindowExposed(&files));
        note = files.findChild<QLabel *>(QStringLiteral("escapeNote"));
        QVERIFY(note && note->isVisible());
        QVERIFY2(note->text().contains(QStringLiteral("Alt+C")), qPrintable(note->text()));
        ui::captureWidgetToPng(&files, testing::screenshotPath(QStringLiteral("file-dialog-escape-note")));
        files.close();

        ui::AboutDialog about;
        about.show();
        QVERIFY(QTest::qWaitForWindowExposed(&about));
        note = about.findChild<QLabel *>(QStringLiteral("escapeNote"));
        QVERIFY(note);
        QCOMPARE(note->text(),
                 QStringLiteral("Esc is the E-stop; close this window with the Close button or Alt+C."));
        ui::captureWidgetToPng(&about, testing::screenshotPath(QStringLiteral("about-escape-note")));
    }

    void withoutASessionEscIsHarmless()
    {
        testing::StudioTestRig rig;
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        QTest::keyClick(&rig.window, Qt::Key_Escape);
        QCOMPARE(rig.estop.stopsRequested(), 1);
        QVERIFY(rig.connection.session() == nullptr);
    }
};

QTEST_MAIN(TestEmergencyStop)
#include "tst_emergencystop.moc"
