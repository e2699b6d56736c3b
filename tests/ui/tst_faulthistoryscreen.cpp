// The fault history lists every fault of the session with its time, code,
// sentence, value and limit, newest first, updates when one is raised, and
// acknowledges the latched one.

#include "StudioTestRig.h"
#include "core/control/FaultCode.h"
#include "core/storage/FaultLog.h"
#include "core/storage/StudioDatabase.h"
#include "ui/SuitStateText.h"

#include <QLabel>
#include <QPushButton>
#include <QTableWidget>

using namespace sare;

namespace {
constexpr int kTimeoutMs = 5000;
}

class TestFaultHistoryScreen : public QObject {
    Q_OBJECT
    QTemporaryDir m_settings;

private Q_SLOTS:
    void initTestCase() { testing::usePrivateSettings(m_settings); }

    void listsEachFaultWithItsSentenceAndAcknowledges()
    {
        testing::StudioTestRig rig;
        rig.window.showScreen(QStringLiteral("faults"));
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        QTableWidget *table = rig.faultScreen->table();
        auto *summary = rig.window.findChild<QLabel *>(QStringLiteral("faultSummary"));
        auto *acknowledge = rig.window.findChild<QPushButton *>(QStringLiteral("faultsAcknowledgeButton"));
        QVERIFY(summary->text().contains(QStringLiteral("Not connected")));
        QVERIFY(!acknowledge->isEnabled());

        QVERIFY(rig.connection.connectTo(QStringLiteral("sim")));
        QTRY_VERIFY_WITH_TIMEOUT(rig.bothNodesOnline(), kTimeoutMs);
        QCOMPARE(table->rowCount(), 0);
        QVERIFY(summary->text().contains(QStringLiteral("No fault")));

        rig.connection.emergencyStop();
        QTRY_COMPARE_WITH_TIMEOUT(table->rowCount(), 1, kTimeoutMs); // faultRaised, no polling
        QCOMPARE(int(rig.connection.session()->faults().size()), 1);
        QCOMPARE(table->item(0, 2)->text(), QStringLiteral("e-stop"));
        QCOMPARE(table->item(0, 3)->text(),
                 QString::fromLatin1(control::describe(control::FaultCode::EStop)));
        QCOMPARE(table->item(0, 4)->text(), QStringLiteral("operator")); // who pressed it
        QVERIFY(table->item(0, 1)->text().endsWith(QStringLiteral(" s")));
        QVERIFY(!table->item(0, 0)->text().isEmpty());
        QTRY_VERIFY(acknowledge->isEnabled());
        QVERIFY(summary->text().contains(QStringLiteral("Latched now")));
        QVERIFY(rig.capture(QStringLiteral("faults-estop")));

        QTest::mouseClick(acknowledge, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(rig.state() != control::ControllerState::EStop, kTimeoutMs);
        QTRY_VERIFY(!acknowledge->isEnabled());
        QCOMPARE(table->rowCount(), 1); // history, not just the latched fault

        // A second fault goes on top.
        rig.connection.emergencyStop();
        QTRY_COMPARE_WITH_TIMEOUT(table->rowCount(), 2, kTimeoutMs);
        const double newest = table->item(0, 1)->text().chopped(2).toDouble();
        const double older = table->item(1, 1)->text().chopped(2).toDouble();
        QVERIFY2(newest > older, qPrintable(QStringLiteral("%1 vs %2").arg(newest).arg(older)));

        // The rows stay readable after the session closes.
        rig.connection.disconnectSuit();
        QCOMPARE(table->rowCount(), 2);
        QVERIFY(summary->text().contains(QStringLiteral("last session")));
    }

    void aSensorFaultShowsItsValueAndLimit()
    {
        testing::StudioTestRig rig;
        rig.window.showScreen(QStringLiteral("faults"));
        rig.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        QVERIFY(rig.connection.connectTo(QStringLiteral("sim")));
        QTRY_VERIFY_WITH_TIMEOUT(rig.bothNodesOnline(), kTimeoutMs);
        // The upright worker's ~300 kPa is below a valid range that starts at 340 kPa.
        control::ControllerSettings tight = rig.connection.session()->activeSettings();
        tight.sensorValidMinKpa = 340.0;
        tight.sensorValidMaxKpa = 400.0;
        rig.connection.session()->applySettings(tight);
        QTableWidget *table = rig.faultScreen->table();
        QTRY_VERIFY_WITH_TIMEOUT(table->rowCount() >= 1, kTimeoutMs);
        QCOMPARE(table->item(0, 2)->text(), QStringLiteral("sensor-out-of-range"));
        QVERIFY2(table->item(0, 4)->text().endsWith(QStringLiteral(" kPa")),
                 qPrintable(table->item(0, 4)->text()));
        QCOMPARE(table->item(0, 5)->text(), QStringLiteral("340.0 kPa"));
        const double value = table->item(0, 4)->text().chopped(4).toDouble();
        QVERIFY2(value > 250.0 && value < 340.0, qPrintable(table->item(0, 4)->text()));
        auto *strip = rig.window.findChild<QLabel *>(QStringLiteral("activeFault"));
        QTRY_VERIFY(strip->text().contains(QStringLiteral("outside the valid sensor range")));
        QVERIFY(rig.capture(QStringLiteral("faults-sensor-range")));
    }

    // With the studio database the history outlives the session: a reconnect, and another
    // workstation on the same file (a restart), show the earlier fault with who acknowledged it.
    void theStoredHistoryOutlivesAReconnectAndARestart()
    {
        QTemporaryDir dir;
        QString error;
        auto db = storage::StudioDatabase::open(dir.filePath(QStringLiteral("studio.sqlite")), &error);
        QVERIFY2(db, qPrintable(error));
        const control::Actor anna{QStringLiteral("anna"), control::ParameterRole::Operator};
        {
            testing::StudioTestRig rig(db.get(), anna);
            rig.window.showScreen(QStringLiteral("faults"));
            rig.window.show();
            QTableWidget *table = rig.faultScreen->table();
            auto *acknowledge =
                rig.window.findChild<QPushButton *>(QStringLiteral("faultsAcknowledgeButton"));
            QVERIFY(rig.connection.connectTo(QStringLiteral("sim")));
            QTRY_VERIFY_WITH_TIMEOUT(rig.bothNodesOnline(), kTimeoutMs);
            rig.connection.emergencyStop();
            QTRY_COMPARE_WITH_TIMEOUT(table->rowCount(), 1, kTimeoutMs);
            QTRY_COMPARE(table->item(0, 6)->text(), QStringLiteral("not yet"));
            QVERIFY(table->item(0, 7)->text().startsWith(QStringLiteral("sim, opened ")));
            QTRY_VERIFY(acknowledge->isEnabled());
            QTest::mouseClick(acknowledge, Qt::LeftButton);
            QTRY_VERIFY_WITH_TIMEOUT(table->item(0, 6)->text().endsWith(QStringLiteral(" by anna")),
                                     kTimeoutMs);

            rig.connection.disconnectSuit();
            QCOMPARE(table->rowCount(), 1);
            QVERIFY(rig.connection.connectTo(QStringLiteral("sim")));
            QTRY_VERIFY_WITH_TIMEOUT(rig.bothNodesOnline(), kTimeoutMs);
            // The earlier session's fault is still listed, and is not counted as this session's.
            QCOMPARE(table->rowCount(), 1);
            auto *summary = rig.window.findChild<QLabel *>(QStringLiteral("faultSummary"));
            QTRY_VERIFY(summary->text().contains(QStringLiteral("No fault in this session")));
            QVERIFY2(summary->text().contains(QStringLiteral("1 from earlier suit sessions")),
                     qPrintable(summary->text()));
            rig.connection.emergencyStop();
            QTRY_COMPARE_WITH_TIMEOUT(table->rowCount(), 2, kTimeoutMs);
            QCOMPARE(table->item(0, 6)->text(), QStringLiteral("not yet"));
            QVERIFY(table->item(1, 6)->text().endsWith(QStringLiteral(" by anna")));
            QVERIFY(rig.capture(QStringLiteral("faults-stored-history")));
        }
        // A restart: a new workstation on the file lists both, the second unacknowledged (the
        // program closed with it latched).
        testing::StudioTestRig again(db.get(), anna);
        QTableWidget *table = again.faultScreen->table();
        QCOMPARE(table->rowCount(), 2);
        QCOMPARE(table->item(0, 2)->text(), QStringLiteral("e-stop"));
        QCOMPARE(table->item(0, 6)->text(), QStringLiteral("not yet"));
        const auto stored = storage::FaultLog(db->connection()).recent(10, &error);
        QCOMPARE(stored.size(), 2);
        QVERIFY(stored[0].suitSessionId != stored[1].suitSessionId);
        QCOMPARE(stored[1].acknowledgedBy, QStringLiteral("anna"));
    }

    void valuesAndLimitsCarryTheirUnits()
    {
        QCOMPARE(ui::faultQuantity(control::FaultCode::SensorSilence, 412.4), QStringLiteral("412 ms"));
        QCOMPARE(ui::faultQuantity(control::FaultCode::OverPressure, 3.2), QStringLiteral("3.20 MPa"));
        QCOMPARE(ui::faultQuantity(control::FaultCode::TrackingError, 5.26), QStringLiteral("5.3 mm"));
        QCOMPARE(ui::faultQuantity(control::FaultCode::ActuatorFault, 5), QStringLiteral("bits 0x05"));
        for (int c = 1; c < control::kFaultCodeCount; ++c)
            QVERIFY(!ui::faultSentence(control::FaultCode(c)).isEmpty());
    }
};

QTEST_MAIN(TestFaultHistoryScreen)
#include "tst_faulthistoryscreen.moc"
