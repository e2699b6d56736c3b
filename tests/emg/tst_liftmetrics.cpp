#include "core/emg/LiftMetrics.h"

#include <QTest>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace sare::emg;

class TestLiftMetrics : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testIemgIsTrapezoidalOverTheLift()
    {
        // Lift = samples 1..4 of {9, 1, 2, 3, 4, 9}: (1+2)/2 + (2+3)/2 + (3+4)/2 = 7.5, / 2 Hz = 3.75 V*s
        const std::vector<double> rectified{9, 1, 2, 3, 4, 9};
        const LiftMetrics m = measureLift(rectified, rectified, 2.0, {1, 5});
        QCOMPARE(m.iemg, 3.75);
        QCOMPARE(m.peak, 4.0);
        QCOMPARE(m.durationS, 2.0);
        QCOMPARE(measureLift(rectified, rectified, 2.0, {2, 3}).iemg, 0.0); // one sample: no interval
        // 1 V rectified for 1 s at 10 kHz: 10001 samples span exactly 1 s.
        const std::vector<double> ones(10001, 1.0);
        QVERIFY(std::fabs(measureLift(ones, ones, 10000.0, {0, 10001}).iemg - 1.0) < 1e-12);
    }
    void testResamplesToHundredAndOnePoints()
    {
        const std::vector<double> ramp{0, 1, 2, 3, 4};
        const auto r = resampleToCycle(ramp);
        QCOMPARE(r.size(), std::size_t(101));
        for (std::size_t k = 0; k < r.size(); ++k)
            QVERIFY(std::fabs(r[k] - 4.0 * double(k) / 100.0) < 1e-12);
        const auto tent = resampleToCycle(std::vector<double>{0, 1, 0});
        QCOMPARE(tent[0], 0.0);
        QCOMPARE(tent[25], 0.5);
        QCOMPARE(tent[50], 1.0);
        QCOMPARE(tent[75], 0.5);
        QCOMPARE(tent[100], 0.0);
        const auto flat = resampleToCycle(std::vector<double>{7.0});
        QCOMPARE(flat.size(), std::size_t(101));
        QCOMPARE(flat[100], 7.0);
    }
    void testMeasuresOneLift()
    {
        std::vector<double> rectified(1000, 0.0), envelope(1000, 0.0);
        for (std::size_t i = 200; i < 400; ++i) {
            rectified[i] = 0.002;
            envelope[i] = 0.001 + 0.00001 * double(i - 200);
        }
        const LiftMetrics m = measureLift(rectified, envelope, 1000.0, {200, 400});
        QVERIFY(std::fabs(m.peak - (0.001 + 0.00001 * 199)) < 1e-15);
        QVERIFY(std::fabs(m.iemg - 0.002 * 199 / 1000.0) < 1e-15); // 200 samples, 199 intervals
        QCOMPARE(m.durationS, 0.2);
        QCOMPARE(m.cycleEnvelope.size(), kCyclePoints);
        QVERIFY(std::fabs(m.cycleEnvelope.front() - 0.001) < 1e-15);
        QVERIFY(std::fabs(m.cycleEnvelope.back() - m.peak) < 1e-15);
        QVERIFY(std::fabs(m.cycleEnvelope[50] - (0.001 + 0.00001 * 99.5)) < 1e-15);
    }
    void testRejectsEmptyOrOutOfRangeLift()
    {
        const std::vector<double> x(100, 1.0);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, measureLift(x, x, 1000.0, {50, 50}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, measureLift(x, x, 1000.0, {50, 101}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 measureLift(x, std::vector<double>(99, 1.0), 1000.0, {0, 10}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, peakOf(std::vector<double>{}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, measureLift(x, x, 0.0, {0, 10}));
        std::vector<double> bad = x;
        bad[5] = NAN;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, measureLift(bad, x, 1000.0, {0, 10}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, resampleToCycle(x, 1));
    }
};

QTEST_APPLESS_MAIN(TestLiftMetrics)
#include "tst_liftmetrics.moc"
