#include "core/emg/OnsetDetector.h"

#include <QTest>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace sare::emg;

namespace {

constexpr double kFs = 1000.0;

// Quiet envelope: 0.01 with a deterministic ripple (SD ~ 0.0007).
std::vector<double> quiet(double seconds)
{
    std::vector<double> x(std::size_t(seconds * kFs));
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = 0.01 + 0.001 * std::sin(0.37 * double(i));
    return x;
}

void addBurst(std::vector<double> &x, double startS, double endS, double level)
{
    for (auto i = std::size_t(std::llround(startS * kFs)); i < std::size_t(std::llround(endS * kFs)); ++i)
        x[i] += level;
}

OnsetSettings settings(double minActiveS, double mergeGapS)
{
    OnsetSettings s;
    s.baselineWindowS = 0.5;
    s.sdMultiplier = 3.0;
    s.minActiveDurationS = minActiveS;
    s.mergeGapS = mergeGapS;
    return s;
}

} // namespace

class TestOnsetDetector : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testFindsBurstStartAndEnd()
    {
        std::vector<double> x = quiet(5.0);
        addBurst(x, 1.0, 2.0, 0.5);
        addBurst(x, 3.0, 3.6, 0.3);
        const OnsetDetection d = OnsetDetector(settings(0.1, 0.05)).analyse(x, kFs);
        QCOMPARE(d.bursts.size(), std::size_t(2));
        QCOMPARE(d.bursts[0], (SampleRange{1000, 2000}));
        QCOMPARE(d.bursts[1], (SampleRange{3000, 3600}));
        QVERIFY(std::fabs(d.baselineMean - 0.01) < 2e-4);
        QVERIFY(d.baselineSd > 0.0005 && d.baselineSd < 0.001);
        QVERIFY(d.threshold > 0.011 && d.threshold < 0.0135);
    }
    void testRampOnsetWithinTolerance()
    {
        // Linear rise 0 -> 0.4 over 1.0..1.4 s, plateau, fall over 2.6..3.0 s.
        std::vector<double> x = quiet(4.0);
        for (std::size_t i = 1000; i < 3000; ++i) {
            const double t = double(i) / kFs;
            x[i] += 0.4 * std::min({1.0, (t - 1.0) / 0.4, (3.0 - t) / 0.4});
        }
        const OnsetDetection d = OnsetDetector(settings(0.1, 0.05)).analyse(x, kFs);
        QCOMPARE(d.bursts.size(), std::size_t(1));
        // The ramp passes threshold - 0.01 (about 0.002) within 2.5 ms of its foot.
        QVERIFY(std::fabs(double(d.bursts[0].begin) / kFs - 1.0) < 0.005);
        QVERIFY(std::fabs(double(d.bursts[0].end) / kFs - 3.0) < 0.005);
    }
    void testQuietestWindowIgnoresActiveStart()
    {
        // Activity from the very first sample: the first window would set a useless threshold.
        std::vector<double> x = quiet(4.0);
        addBurst(x, 0.0, 1.0, 0.5);
        addBurst(x, 2.0, 3.0, 0.5);
        const OnsetDetection d = OnsetDetector(settings(0.1, 0.05)).analyse(x, kFs);
        QCOMPARE(d.bursts.size(), std::size_t(2));
        QCOMPARE(d.bursts[0], (SampleRange{0, 1000}));
        QVERIFY(d.baselineRange.begin >= 1000 && d.baselineRange.end <= 2000);

        OnsetSettings first = settings(0.1, 0.05);
        first.baselineWindow = OnsetSettings::BaselineWindow::First;
        QVERIFY(OnsetDetector(first).analyse(x, kFs).bursts.empty());
    }
    void testMergesShortGaps()
    {
        std::vector<double> x = quiet(4.0);
        addBurst(x, 1.0, 1.5, 0.5);
        addBurst(x, 1.52, 2.0, 0.5); // 20 ms gap
        const auto merged = OnsetDetector(settings(0.1, 0.05)).detect(x, kFs);
        QCOMPARE(merged.size(), std::size_t(1));
        QCOMPARE(merged[0], (SampleRange{1000, 2000}));
        const auto separate = OnsetDetector(settings(0.1, 0.01)).detect(x, kFs);
        QCOMPARE(separate.size(), std::size_t(2));
        QCOMPARE(separate[1], (SampleRange{1520, 2000}));
    }
    void testMinimumDurationRejectsBlips()
    {
        std::vector<double> x = quiet(4.0);
        addBurst(x, 1.0, 1.03, 0.5); // 30 ms blip
        addBurst(x, 2.0, 2.5, 0.5);
        const auto bursts = OnsetDetector(settings(0.1, 0.05)).detect(x, kFs);
        QCOMPARE(bursts.size(), std::size_t(1));
        QCOMPARE(bursts[0], (SampleRange{2000, 2500}));
        QCOMPARE(OnsetDetector(settings(0.0, 0.05)).detect(x, kFs).size(), std::size_t(2));
    }
    void testPeakFractionRule()
    {
        std::vector<double> x = quiet(4.0);
        addBurst(x, 1.0, 1.5, 1.0);
        addBurst(x, 2.0, 2.5, 0.05); // 5 % of the peak: below a 10 % threshold
        OnsetSettings s = settings(0.1, 0.05);
        s.rule = OnsetSettings::ThresholdRule::PeakFraction;
        s.peakFraction = 0.1;
        const OnsetDetection d = OnsetDetector(s).analyse(x, kFs);
        QVERIFY(std::fabs(d.threshold - (d.baselineMean + 0.1 * (1.011 - d.baselineMean))) < 2e-3);
        QCOMPARE(d.bursts.size(), std::size_t(1));
        QCOMPARE(d.bursts[0], (SampleRange{1000, 1500}));
    }
    void testRejectsBadInput()
    {
        const OnsetDetector detector(settings(0.1, 0.05));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, detector.detect(std::vector<double>{}, kFs));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, detector.detect(quiet(1.0), 0.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 detector.detect(quiet(0.2), kFs)); // < baseline window
        std::vector<double> x = quiet(1.0);
        x[10] = NAN;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, detector.detect(x, kFs));
    }
    void testRejectsBadSettings()
    {
        OnsetSettings s;
        s.baselineWindowS = 0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, OnsetDetector{s});
        s = {};
        s.peakFraction = 1.5;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, OnsetDetector{s});
        s = {};
        s.sdMultiplier = -1;
        try {
            OnsetDetector{s};
            QFAIL("expected std::invalid_argument");
        } catch (const std::invalid_argument &e) {
            QVERIFY(QString::fromUtf8(e.what()).contains("sdMultiplier"));
        }
    }
};

QTEST_APPLESS_MAIN(TestOnsetDetector)
#include "tst_onsetdetector.moc"
