// The connection screen: connects to the simulated suit and shows both nodes
// come online, shows why a connection failed in the window (and the status bar
// does not stay green), remembers the last connection, and lists the SocketCAN
// interfaces the kernel reports.

#include "StudioTestRig.h"
#include "ui/screens/ConnectionChoices.h"

#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QTableWidget>
#include <QTcpServer>
#include <QToolButton>

using namespace sare;

class TestConnectionScreen : public QObject {
    Q_OBJECT
    QTemporaryDir m_settings;

private Q_SLOTS:
    void initTestCase() { testing::usePrivateSettings(m_settings); }

    void connectsToTheSimulatedSuitAndBothNodesComeOnline()
    {
        testing::StudioTestRig rig;
        rig.window.showScreen(QStringLiteral("connection"));
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        auto *edit = rig.window.findChild<QLineEdit *>(QStringLiteral("connectionEdit"));
        auto *nodes = rig.window.findChild<QTableWidget *>(QStringLiteral("nodeTable"));
        auto *status = rig.window.findChild<QLabel *>(QStringLiteral("connectionStatus"));
        QVERIFY(edit && nodes && status);
        QVERIFY(status->text().contains(QStringLiteral("not connected")));
        QCOMPARE(nodes->item(0, 1)->text(), QStringLiteral("—"));

        edit->setText(QStringLiteral("sim"));
        QTest::mouseClick(rig.window.findChild<QPushButton *>(QStringLiteral("connectButton")),
                          Qt::LeftButton);
        QVERIFY(rig.connection.session() != nullptr);
        QTRY_COMPARE_WITH_TIMEOUT(nodes->item(0, 1)->text(), QStringLiteral("Online"), 5000);
        QTRY_COMPARE_WITH_TIMEOUT(nodes->item(1, 1)->text(), QStringLiteral("Online"), 5000);
        QVERIFY(rig.bothNodesOnline());
        QTRY_VERIFY_WITH_TIMEOUT(nodes->item(0, 2)->text().toDouble() > 100.0, 3000); // SKS sends at 500 Hz
        QTRY_VERIFY_WITH_TIMEOUT(nodes->item(1, 2)->text().toDouble() > 50.0, 3000);
        auto *link = rig.window.findChild<QLabel *>(QStringLiteral("linkState"));
        QVERIFY2(link->text().startsWith(QStringLiteral("Connected")), qPrintable(link->text()));
        QVERIFY(rig.window.findChild<QLabel *>(QStringLiteral("busFigures"))
                    ->text()
                    .contains(QStringLiteral("Bus load")));
        QVERIFY(status->text().contains(QStringLiteral("connected")));
        // Developer figures stay off the operator's view until asked for.
        auto *diagnostics = rig.window.findChild<QLabel *>(QStringLiteral("diagnosticsText"));
        QVERIFY(!diagnostics->isVisible());
        QVERIFY(rig.capture(QStringLiteral("connection-online")));
        QTest::mouseClick(rig.window.findChild<QToolButton *>(QStringLiteral("diagnostics")), Qt::LeftButton);
        QVERIFY(diagnostics->isVisible());
        QTRY_VERIFY(diagnostics->text().contains(QStringLiteral("Host stalls")));
        // The simulated suit's link thread does not ask for real time; a hardware one says what it got.
        QVERIFY(
            diagnostics->text().contains(QStringLiteral("Link thread: real-time scheduling not requested")));

        // Disconnect: the table and the status bar say so.
        QTest::mouseClick(rig.window.findChild<QPushButton *>(QStringLiteral("disconnectButton")),
                          Qt::LeftButton);
        QVERIFY(rig.connection.session() == nullptr);
        QCOMPARE(nodes->item(0, 1)->text(), QStringLiteral("—"));
        QVERIFY(status->text().contains(QStringLiteral("not connected")));
    }

    void aFailingConnectionShowsItsReasonInTheWindow()
    {
        testing::StudioTestRig rig;
        rig.window.showScreen(QStringLiteral("connection"));
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        auto *error = rig.window.findChild<QLabel *>(QStringLiteral("connectionError"));
        QVERIFY(error && !error->isVisible());
        rig.connectionScreen->setConnectionText(QStringLiteral("nosuchplugin:xyz"));
        QTest::mouseClick(rig.window.findChild<QPushButton *>(QStringLiteral("connectButton")),
                          Qt::LeftButton);
        QVERIFY(rig.connection.session() == nullptr);
        QVERIFY(error->isVisible());
        QVERIFY2(error->text().contains(QStringLiteral("nosuchplugin")), qPrintable(error->text()));
        QVERIFY2(error->text().contains(QStringLiteral("no CAN bus plugin")), qPrintable(error->text()));
        QCOMPARE(rig.connectionScreen->lastFailure().isEmpty(), false);
        auto *status = rig.window.findChild<QLabel *>(QStringLiteral("connectionStatus"));
        QVERIFY(status->text().contains(QStringLiteral("failed")));
        QVERIFY(!status->styleSheet().contains(QStringLiteral("#1b7f3b"))); // not green
        QVERIFY(rig.capture(QStringLiteral("connection-failed")));

        // The next good connection clears the message.
        rig.connectionScreen->setConnectionText(QStringLiteral("sim"));
        rig.connectionScreen->connectSuit();
        QVERIFY(!error->isVisible());
    }

    void aBusWithoutTheSuitIsNotShownAsConnected()
    {
        quint16 port = 0;
        {
            QTcpServer probe; // a port nobody serves: the link opens the bus, no suit answers
            QVERIFY(probe.listen(QHostAddress::LocalHost, 0));
            port = probe.serverPort();
        }
        testing::StudioTestRig rig;
        rig.window.showScreen(QStringLiteral("connection"));
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        const QString target = QStringLiteral("virtualcan:tcp://127.0.0.1:%1/can0").arg(port);
        QString error;
        QVERIFY2(rig.connection.connectTo(target, &error), qPrintable(error));
        auto *status = rig.window.findChild<QLabel *>(QStringLiteral("connectionStatus"));
        auto *nodes = rig.window.findChild<QTableWidget *>(QStringLiteral("nodeTable"));
        QTRY_VERIFY_WITH_TIMEOUT(status->text().contains(QStringLiteral("not answering")), 5000);
        QVERIFY(!status->styleSheet().contains(QStringLiteral("#1b7f3b"))); // not green
        QCOMPARE(nodes->item(0, 1)->text(), QStringLiteral("OFFLINE"));
        QCOMPARE(nodes->item(1, 1)->text(), QStringLiteral("OFFLINE"));
        QVERIFY(rig.window.findChild<QLabel *>(QStringLiteral("stripLink"))
                    ->text()
                    .contains(QStringLiteral("OFFLINE")));
        QVERIFY(rig.capture(QStringLiteral("connection-no-suit")));
    }

    void theLastConnectionIsOfferedNextTime()
    {
        const QString remembered = QStringLiteral("virtualcan:tcp://127.0.0.1:9/can0");
        QSettings().setValue(ui::ConnectionScreen::lastConnectionKey(), remembered);
        {
            testing::StudioTestRig rig;
            QCOMPARE(rig.connectionScreen->connectionText(), remembered);
            QVERIFY(
                rig.window.findChild<QLabel *>(QStringLiteral("choiceDetail"))->text().contains(remembered));
            // A failed connection is not remembered; a good one is.
            QVERIFY(!rig.connection.connectTo(QStringLiteral("nosuchplugin:xyz")));
            QCOMPARE(QSettings().value(ui::ConnectionScreen::lastConnectionKey()).toString(), remembered);
            QVERIFY(rig.connection.connectTo(QStringLiteral("sim")));
        }
        testing::StudioTestRig rig;
        QCOMPARE(rig.connectionScreen->connectionText(), QStringLiteral("sim"));
    }

    void choosingAnEntryFillsTheConnection()
    {
        testing::StudioTestRig rig;
        auto *list = rig.window.findChild<QListWidget *>(QStringLiteral("connectionChoices"));
        QVERIFY(list && list->count() >= 1);
        QCOMPARE(list->item(0)->data(Qt::UserRole).toString(), QStringLiteral("sim"));
        for (int i = 0; i < list->count(); ++i) {
            list->setCurrentRow(i);
            QCOMPARE(rig.connectionScreen->connectionText(), list->item(i)->data(Qt::UserRole).toString());
        }
    }

    void socketCanInterfacesAreThoseOfLinkTypeCan()
    {
        QTemporaryDir net;
        auto write = [&](const QString &name, const QByteArray &type) {
            QDir(net.path()).mkpath(name);
            QFile f(net.filePath(name + QStringLiteral("/type")));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(type);
        };
        write(QStringLiteral("can0"), "280\n");
        write(QStringLiteral("vcan1"), "280\n");
        write(QStringLiteral("eth0"), "1\n");
        write(QStringLiteral("garbage"), "not a number\n");
        QDir(net.path()).mkpath(QStringLiteral("notype"));
        QCOMPARE(ui::socketCanInterfaces(net.path()), (QStringList{"can0", "vcan1"}));
        QCOMPARE(ui::socketCanInterfaces(net.filePath(QStringLiteral("missing"))), QStringList{});
    }
};

QTEST_MAIN(TestConnectionScreen)
#include "tst_connectionscreen.moc"
