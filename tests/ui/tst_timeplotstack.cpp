// TimePlotStack on its own: panes share the time range, data in and out,
// levels shown and hidden, bad ids ignored, a right axis linked to the left.

#include "ui/plot/TimePlotStack.h"

#include <QTest>
#include <cmath>
#include <qwt_plot.h>
#include <qwt_text.h>
#include <vector>

using sare::devices::LiveSample;
using sare::ui::TimePlotStack;

class TestTimePlotStack : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void panesShareTheTimeRangeAndOneTimeLabel()
    {
        TimePlotStack plot;
        const int a = plot.addPane(QStringLiteral("kPa"));
        const int b = plot.addPane(QStringLiteral("%"), QStringLiteral("°"));
        QCOMPARE(plot.paneCount(), 2);
        QCOMPARE(plot.paneLabel(b, TimePlotStack::Side::Right), QStringLiteral("°"));
        plot.setTimeRange(3.0, 8.0);
        QCOMPARE(plot.timeFromS(), 3.0);
        QCOMPARE(plot.timeToS(), 8.0);
        plot.resize(600, 400);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        plot.redraw();
        QTRY_VERIFY(plot.replotCount() > 0);
        QCOMPARE(plot.plotAreaLeft(a), plot.plotAreaLeft(b));
        QCOMPARE(plot.plotAreaRight(a), plot.plotAreaRight(b));
    }

    void aLinkedRightAxisReadsTheLeftInItsOwnUnit()
    {
        TimePlotStack plot;
        const int pane = plot.addPane(QStringLiteral("strain (%)"), QStringLiteral("flexion (°)"));
        const int s = plot.addSeries(pane, TimePlotStack::Side::Left, QStringLiteral("strain"), Qt::green);
        plot.linkRightAxis(pane, 1.0, 2.865);
        std::vector<LiveSample> samples;
        for (int i = 0; i <= 100; ++i)
            samples.push_back({i * 0.01, i * 0.2}); // 0 .. 20 %
        plot.replaceData(s, samples);
        plot.setTimeRange(0.0, 1.0);
        plot.resize(600, 300);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        plot.redraw();
        QTRY_VERIFY(plot.replotCount() > 0);
        using Side = TimePlotStack::Side;
        const double lower = plot.valueLower(pane, Side::Left), upper = plot.valueUpper(pane, Side::Left);
        QVERIFY(lower <= 0.0 && upper >= 20.0);
        QVERIFY(qAbs(plot.valueLower(pane, Side::Right) - (1.0 + 2.865 * lower)) < 1e-9);
        QVERIFY(qAbs(plot.valueUpper(pane, Side::Right) - (1.0 + 2.865 * upper)) < 1e-9);
        // The titles sit inside the pane, level, over room the data leave free at the top.
        auto *qwt = plot.findChild<QwtPlot *>();
        QVERIFY(qwt->axisTitle(QwtAxis::YLeft).isEmpty());
        QCOMPARE(plot.paneLabel(pane, TimePlotStack::Side::Left), QStringLiteral("strain (%)"));
        QVERIFY(plot.valueToCanvasY(pane, Side::Left, 20.0) > plot.fontMetrics().height());
    }

    void dataInAndOut()
    {
        TimePlotStack plot;
        const int pane = plot.addPane(QStringLiteral("kPa"));
        const int s = plot.addSeries(pane, TimePlotStack::Side::Left, QStringLiteral("p"), Qt::blue);
        std::vector<LiveSample> samples;
        for (int i = 0; i < 100; ++i)
            samples.push_back({i * 0.1, double(i)});
        plot.replaceData(s, samples);
        QCOMPARE(plot.pointCount(s), 100);
        QCOMPARE(plot.valueAt(s, 5.05), 50.0);
        QVERIFY(std::isnan(plot.valueAt(s, -0.1)));
        QVERIFY(std::isnan(plot.valueAt(s, std::nan(""))));
        plot.removeDataBefore(s, 5.0);
        QCOMPARE(plot.pointCount(s), 50);
        plot.appendData(s, std::vector<LiveSample>{{10.0, 7.0}});
        QCOMPARE(plot.valueAt(s, 99.0), 7.0);
        // Unknown series: ignored, never a crash.
        plot.appendData(7, samples);
        plot.replaceData(-1, samples);
        plot.removeDataBefore(9, 1.0);
        QCOMPARE(plot.pointCount(7), 0);
        QVERIFY(std::isnan(plot.valueAt(7, 1.0)));
    }

    void levelsShowAndHide()
    {
        TimePlotStack plot;
        const int pane = plot.addPane(QStringLiteral("kPa"));
        const int level = plot.addLevel(pane, QStringLiteral("activation"), Qt::red, Qt::DashLine);
        QVERIFY(!plot.isLevelShown(level)); // no value yet
        plot.setLevel(level, 280.0, QStringLiteral("activation 280 kPa"));
        QVERIFY(plot.isLevelShown(level));
        QCOMPARE(plot.levelValue(level), 280.0);
        plot.setLevel(level, std::nan(""), QString());
        QVERIFY(!plot.isLevelShown(level));
        plot.setLevel(5, 1.0, QString()); // unknown: ignored
        QVERIFY(!plot.isLevelShown(5));
        QVERIFY(std::isnan(plot.levelValue(5)));
    }

    void bandSegments()
    {
        TimePlotStack plot;
        plot.addPane(QStringLiteral("kPa"));
        const int band = plot.addBandPane(QStringLiteral("state"));
        plot.setTimeRange(0.0, 10.0);
        plot.setBand(band, {{0.0, 4.0, Qt::gray, QStringLiteral("Disarmed")},
                            {4.0, 9.0, Qt::green, QStringLiteral("Armed")}});
        QCOMPARE(plot.bandSegmentsShown(band), 2);
        plot.setBand(band, {});
        QCOMPARE(plot.bandSegmentsShown(band), 0);
    }
};

QTEST_MAIN(TestTimePlotStack)
#include "tst_timeplotstack.moc"
