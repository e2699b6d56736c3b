#include "core/emg/EmgLiftAnalysis.h"

#include <QTest>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

using namespace sare::emg;

namespace {

constexpr double kFs = 2000.0;

struct Burst {
    double startS;
    double endS;
};

// Uniform noise (+-1, 64-bit LCG) scaled by 0.02 at rest and 1.0 inside bursts.
std::vector<double> burstyEmg(double seconds, const std::vector<Burst> &bursts, std::uint64_t seed = 7)
{
    std::vector<double> x(std::size_t(seconds * kFs));
    std::uint64_t s = seed;
    for (std::size_t i = 0; i < x.size(); ++i) {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        const double u = double(s >> 11) * 0x1.0p-53;
        const double t = double(i) / kFs;
        double amplitude = 0.02;
        for (const Burst &b : bursts) {
            if (t >= b.startS && t < b.endS)
                amplitude = 1.0;
        }
        x[i] = amplitude * (2 * u - 1);
    }
    return x;
}

const std::vector<Burst> kBursts{{1.0, 2.0}, {3.5, 4.5}, {6.0, 7.0}};

} // namespace

class TestEmgLiftAnalysis : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testFindsLiftsFromEnvelope()
    {
        const EmgLiftAnalysis analysis(EmgPipelineSettings{}, LiftSegmenter{});
        const ChannelLiftAnalysis a = analysis.analyse(burstyEmg(8.0, kBursts), kFs, 0.0);
        QCOMPARE(a.lifts.size(), kBursts.size());
        for (std::size_t k = 0; k < kBursts.size(); ++k) {
            QCOMPARE(a.lifts[k].index, k + 1);
            QVERIFY2(std::fabs(a.lifts[k].window.startS - kBursts[k].startS) < 0.1,
                     qPrintable(QString::number(a.lifts[k].window.startS)));
            QVERIFY2(std::fabs(a.lifts[k].window.endS - kBursts[k].endS) < 0.1,
                     qPrintable(QString::number(a.lifts[k].window.endS)));
            QVERIFY(a.lifts[k].metrics.peak <= a.processed.peak.value);
            QVERIFY(a.lifts[k].metrics.iemg > 0);
        }
        // Nearly all the rectified area lies in the lifts.
        double liftIemg = 0;
        for (const MeasuredLift &l : a.lifts)
            liftIemg += l.metrics.iemg;
        QVERIFY(liftIemg < a.processed.iemg);
        QVERIFY(liftIemg > 0.9 * a.processed.iemg);
        QCOMPARE(a.peakAcrossLifts->n, std::size_t(3));
        QVERIFY(a.peakAcrossLifts->sd.has_value());
        QCOMPARE(a.cycleMean.size(), kCyclePoints);
        QCOMPARE(a.cycleSd.size(), kCyclePoints);
        // Mid-cycle the envelope is high; the mean curve is the mean of the lifts' curves.
        const double mid = (a.lifts[0].metrics.cycleEnvelope[50] + a.lifts[1].metrics.cycleEnvelope[50] +
                            a.lifts[2].metrics.cycleEnvelope[50]) /
                           3;
        QVERIFY(std::fabs(a.cycleMean[50] - mid) < 1e-15);
        QVERIFY(a.cycleMean[50] > 10 * a.cycleMean[0] || a.cycleMean[50] > 0.1);
    }
    void testUsesGivenLiftsMappedByTime()
    {
        const EmgLiftAnalysis analysis(EmgPipelineSettings{}, LiftSegmenter{});
        // Channel starts 0.5 s into the recording; lifts are in recording time.
        const std::vector<LiftWindow> lifts{
            {1.5, 2.5}, {4.0, 5.0}, {20.0, 21.0}}; // the last is past the channel
        const ChannelLiftAnalysis a = analysis.analyse(burstyEmg(8.0, kBursts), kFs, 0.5, lifts);
        QCOMPARE(a.lifts.size(), std::size_t(2));
        QCOMPARE(a.lifts[0].samples, (SampleRange{2000, 4000}));
        QCOMPARE(a.lifts[1].samples, (SampleRange{7000, 9000}));
        QCOMPARE(a.lifts[1].index, std::size_t(2));
        QVERIFY(std::fabs(a.lifts[0].window.startS - 1.5) < 1e-12);
        QCOMPARE(a.lifts[0].metrics.durationS, 1.0);
    }
    void testSingleLiftHasNoSpread()
    {
        const EmgLiftAnalysis analysis(EmgPipelineSettings{}, LiftSegmenter{});
        const ChannelLiftAnalysis a = analysis.analyse(burstyEmg(4.0, {{1.5, 2.5}}), kFs, 0.0);
        QCOMPARE(a.lifts.size(), std::size_t(1));
        QVERIFY(!a.peakAcrossLifts->sd.has_value());
        QVERIFY(a.cycleSd.empty());
    }
    void testRejectsTooShortChannel()
    {
        const EmgLiftAnalysis analysis(EmgPipelineSettings{}, LiftSegmenter{});
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 analysis.analyse(std::vector<double>(10, 0.0), kFs, 0.0));
    }
};

QTEST_APPLESS_MAIN(TestEmgLiftAnalysis)
#include "tst_emgliftanalysis.moc"
