// Quitting (Ctrl+Q, closing the window) or disconnecting while the suit is
// armed asks first; "keep assisting" leaves everything as it was, "disarm"
// disarms and only then quits or disconnects; an E-stop while asking turns
// the question into whether to go ahead.

#include "StudioTestRig.h"

#include <QAbstractButton>
#include <QApplication>
#include <QMessageBox>
#include <QPushButton>
#include <QTimer>
#include <QWindow>

using namespace sare;

namespace {
constexpr int kTimeoutMs = 8000;

// Answers the next assist question with the button of the given role; records that it was asked.
void answerNextQuestion(QMessageBox::StandardButton answer, bool *asked)
{
    QTimer::singleShot(200, [answer, asked] {
        for (QWidget *w : QApplication::topLevelWidgets()) {
            auto *box = qobject_cast<QMessageBox *>(w);
            if (box && box->objectName() == QLatin1String("assistActiveQuestion") && box->isVisible()) {
                *asked = true;
                QTest::mouseClick(box->button(answer), Qt::LeftButton);
                return;
            }
        }
    });
}
} // namespace

class TestAssistGuard : public QObject {
    Q_OBJECT
    QTemporaryDir m_settings;

    static bool arm(testing::StudioTestRig &rig)
    {
        if (!rig.connection.connectTo(QStringLiteral("sim")))
            return false;
        // The simulated worker stoops now and then; arming is refused until they stand upright.
        return QTest::qWaitFor(
            [&] {
                if (!rig.connection.isAssistActive() && rig.bothNodesOnline())
                    rig.connection.session()->arm();
                QTest::qWait(100);
                return rig.connection.isAssistActive();
            },
            kTimeoutMs);
    }

private Q_SLOTS:
    void initTestCase() { testing::usePrivateSettings(m_settings); }

    void quitWhileArmedAsksAndKeepsAssistingOnNo()
    {
        testing::StudioTestRig rig;
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        QVERIFY(arm(rig));
        bool asked = false;
        answerNextQuestion(QMessageBox::No, &asked);
        rig.window.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&rig.window));
        QTest::keyClick(&rig.window, Qt::Key_Q, Qt::ControlModifier);
        QVERIFY(asked);
        QVERIFY(rig.window.isVisible());
        QVERIFY(rig.connection.isAssistActive());
        QVERIFY(rig.connection.session() != nullptr);
    }

    void quitWhileArmedAsksThenDisarmsAndQuits()
    {
        testing::StudioTestRig rig;
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        QVERIFY(arm(rig));
        QVERIFY(rig.capture(QStringLiteral("armed-live")));
        rig.window.resize(1280, 800);
        bool asked = false;
        answerNextQuestion(QMessageBox::Yes, &asked);
        rig.window.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&rig.window));
        QTest::keyClick(&rig.window, Qt::Key_Q, Qt::ControlModifier);
        QVERIFY(asked);
        QTRY_VERIFY_WITH_TIMEOUT(!rig.window.isVisible(), kTimeoutMs);
        QVERIFY(!rig.connection.isAssistActive());
        const control::ControllerState s = rig.state();
        QVERIFY2(s == control::ControllerState::Disarmed || s == control::ControllerState::ReturningHome,
                 control::toString(s));
    }

    void closingTheWindowWhileArmedAsksToo()
    {
        testing::StudioTestRig rig;
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        QVERIFY(arm(rig));
        bool asked = false;
        answerNextQuestion(QMessageBox::No, &asked);
        QVERIFY(!rig.window.close()); // refused: the operator kept assisting
        QVERIFY(asked);
        QVERIFY(rig.connection.isAssistActive());
    }

    void disconnectWhileArmedAsksThenDisarms()
    {
        testing::StudioTestRig rig;
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        QVERIFY(arm(rig));
        bool asked = false;
        answerNextQuestion(QMessageBox::Yes, &asked);
        QTest::mouseClick(rig.window.findChild<QPushButton *>(QStringLiteral("disconnectButton")),
                          Qt::LeftButton);
        QVERIFY(asked);
        QTRY_VERIFY_WITH_TIMEOUT(rig.connection.session() == nullptr, kTimeoutMs);
    }

    void anEStopWhileAskingChangesTheQuestion()
    {
        testing::StudioTestRig rig;
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        QVERIFY(arm(rig));
        QString askedFirst, askedAfter, cancelText, noteText;
        QTimer::singleShot(200, this, [&] {
            auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
            if (!box)
                return;
            askedFirst = box->text();
            cancelText = box->button(QMessageBox::No)->text();
            noteText = box->informativeText();
            QTest::keyClick(box, Qt::Key_Escape); // the E-stop, from inside the question
            if (!QTest::qWaitFor([&] { return !box->text().contains(QStringLiteral("armed")); }, kTimeoutMs))
                return box->reject();
            askedAfter = box->text();
            ui::captureWidgetToPng(box,
                                   testing::screenshotPath(QStringLiteral("assist-question-after-estop")));
            QTest::mouseClick(box->button(QMessageBox::Yes), Qt::LeftButton);
        });
        bool ran = false;
        QVERIFY(rig.workstation.assistGuard().runSafely(&rig.window, QStringLiteral("disconnect"),
                                                        [&] { ran = true; }));
        QVERIFY2(askedFirst.contains(QStringLiteral("Disarm the suit")), qPrintable(askedFirst));
        QCOMPARE(cancelText, QStringLiteral("&Cancel: keep assisting"));
        QVERIFY2(
            noteText.contains(QStringLiteral("Esc is the E-stop; cancel with the Cancel button or Alt+C")),
            qPrintable(noteText));
        QVERIFY2(askedAfter.contains(QStringLiteral("no longer assists (E-stop)")), qPrintable(askedAfter));
        QVERIFY(ran); // no disarm to wait for: the stopped suit is disconnected at once
        QCOMPARE(rig.state(), control::ControllerState::EStop);
    }

    void quitWhileDisarmedDoesNotAsk()
    {
        testing::StudioTestRig rig;
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        QVERIFY(rig.connection.connectTo(QStringLiteral("sim")));
        QVERIFY(!rig.connection.isAssistActive());
        QVERIFY(rig.window.close());
    }
};

QTEST_MAIN(TestAssistGuard)
#include "tst_assistguard.moc"
