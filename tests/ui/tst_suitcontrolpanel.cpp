#include "ui/SuitControlPort.h"
#include "ui/screens/SuitControlPanel.h"

#include <QLabel>
#include <QPushButton>
#include <QTest>

namespace {
class FakePort : public sare::ui::SuitControlPort {
public:
    void requestArm() override { ++arms; }
    void requestDisarm() override { ++disarms; }
    void requestAcknowledge() override { ++acks; }
    void requestEmergencyStop() override { ++estops; }
    sare::ui::SuitStatusSnapshot status() const override { return snapshot; }
    sare::ui::SuitStatusSnapshot snapshot;
    int arms = 0, disarms = 0, acks = 0, estops = 0;
};
} // namespace

class TestSuitControlPanel : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testArmOnlyWhenBothNodesOnlineAndDisarmed()
    {
        FakePort port;
        port.snapshot.controllerState = "Disarmed";
        port.snapshot.linkUp = true;
        port.snapshot.sksOnline = true;
        port.snapshot.actuatorOnline = false;
        sare::ui::SuitControlPanel panel(port);
        auto *arm = panel.findChild<QPushButton *>("armButton");
        QVERIFY(!arm->isEnabled());
        port.snapshot.actuatorOnline = true;
        panel.refresh();
        QVERIFY(arm->isEnabled());
        QTest::mouseClick(arm, Qt::LeftButton);
        QCOMPARE(port.arms, 1);
    }
    void testEscapeStopsFromAnywhere()
    {
        FakePort port;
        port.snapshot.controllerState = "Following";
        QWidget window;
        auto *panel = new sare::ui::SuitControlPanel(port, &window);
        Q_UNUSED(panel);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QTest::keyClick(&window, Qt::Key_Escape);
        QCOMPARE(port.estops, 1);
        // the button stays enabled whatever the state
        QVERIFY(window.findChild<QPushButton *>("estopButton")->isEnabled());
    }
    void testFaultShownAndAcknowledgeEnabled()
    {
        FakePort port;
        port.snapshot.controllerState = "Fault";
        port.snapshot.faultText = "sensor silence";
        sare::ui::SuitControlPanel panel(port);
        QVERIFY(panel.findChild<QLabel *>("faultText")->text().contains("sensor silence"));
        auto *ack = panel.findChild<QPushButton *>("acknowledgeButton");
        QVERIFY(ack->isEnabled());
        QVERIFY(!panel.findChild<QPushButton *>("armButton")->isEnabled());
        QTest::mouseClick(ack, Qt::LeftButton);
        QCOMPARE(port.acks, 1);
    }
};

QTEST_MAIN(TestSuitControlPanel)
#include "tst_suitcontrolpanel.moc"
