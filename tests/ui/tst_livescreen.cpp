#include "devices/LiveSignals.h"
#include "ui/plot/StripChart.h"
#include "ui/screens/LiveScreen.h"

#include <QLabel>
#include <QTest>

class TestLiveScreen : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testShowsWhatTheLinkPublished()
    {
        sare::devices::LiveSignals live;
        sare::ui::LiveScreen screen(live);
        screen.resize(1000, 800);
        screen.show();
        QVERIFY(QTest::qWaitForWindowExposed(&screen));
        for (int i = 0; i < 1000; ++i) {
            const double t = i / 500.0;
            live.pressureKpa.push(t, 300.0 - 0.05 * i);
            live.strainPct.push(t, 0.01 * i);
            live.strokeMm.push(t, 0.02 * i);
        }
        screen.refresh();
        QCOMPARE(screen.pressureChart()->pointCount(0), 1000);
        QCOMPARE(screen.pressureChart()->lastValue(0), 300.0 - 0.05 * 999);
        QCOMPARE(screen.actuatorChart()->lastValue(0), 0.02 * 999);
        auto *readout = screen.findChild<QLabel *>("liveReadout");
        QVERIFY(readout->text().contains(QString::number(300.0 - 0.05 * 999, 'f', 1)));
    }
    void testTimerDrainsWithoutExplicitRefresh()
    {
        sare::devices::LiveSignals live;
        sare::ui::LiveScreen screen(live);
        screen.show();
        live.pressureKpa.push(0.1, 299.0);
        QTRY_COMPARE(screen.pressureChart()->pointCount(0), 1);
    }
};

QTEST_MAIN(TestLiveScreen)
#include "tst_livescreen.moc"
