#include "ui/plot/StripChart.h"

#include <QTest>
#include <cmath>

using sare::ui::SeriesPoint;
using sare::ui::StripChart;

class TestStripChart : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testKeepsOnlyTheWindow()
    {
        StripChart chart("kPa");
        const int s = chart.addSeries("pressure", Qt::blue);
        chart.setWindowSeconds(2.0);
        std::vector<SeriesPoint> points;
        for (int i = 0; i < 5000; ++i)
            points.push_back({i / 500.0, 300.0 - i * 0.01});
        chart.append(s, points);
        chart.refresh();
        // 10 s of data, 2 s window + 0.5 s slack kept
        QVERIFY(chart.pointCount(s) <= int(2.5 * 500) + 2);
        QVERIFY(chart.pointCount(s) >= int(2.0 * 500));
        QCOMPARE(chart.lastValue(s), 300.0 - 4999 * 0.01);
    }
    void testIgnoresUnknownSeries()
    {
        StripChart chart("kPa");
        chart.append(3, {{0.0, 1.0}});
        QCOMPARE(chart.pointCount(3), 0);
        QVERIFY(std::isnan(chart.lastValue(0)));
    }
};

QTEST_MAIN(TestStripChart)
#include "tst_stripchart.moc"
