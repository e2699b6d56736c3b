#include "core/emg/EmgLiftAnalysis.h"
#include "core/emg/EmgPipeline.h"
#include "core/emg/EmgResultComparison.h"

#include <QTest>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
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

// Finite samples of +-1e308: they overflow in the filters.
std::vector<double> overflowingSamples()
{
    std::vector<double> huge(16000);
    for (std::size_t i = 0; i < huge.size(); ++i)
        huge[i] = (i % 2 ? 1e308 : -1e308);
    return huge;
}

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
    void testSeveralChannelsRunTheFastEngineEqualToThePlainOne()
    {
        // The path `sare emg summary` runs: channels of one rate paired in the
        // fast pipeline, another rate on its own; the plain EmgPipeline (the
        // reading of DESIGN §8 that SciPy's golden vectors check) is the oracle.
        const EmgLiftAnalysis analysis(EmgPipelineSettings{}, LiftSegmenter{});
        const std::vector<double> a = burstyEmg(8.0, kBursts, 7), b = burstyEmg(8.0, kBursts, 8),
                                  c = burstyEmg(4.0, {{1.5, 2.5}}, 9);
        const std::vector<ChannelLiftAnalysis> all =
            analysis.analyse({{a, kFs, 0.0}, {c, 1000.0, 0.25}, {b, kFs, 0.0}}, std::nullopt);
        QCOMPARE(all.size(), std::size_t(3));
        const double rates[] = {kFs, 1000.0, kFs};
        const std::vector<double> *inputs[] = {&a, &c, &b};
        for (std::size_t k = 0; k < 3; ++k) {
            const EmgChannelResult plain = EmgPipeline(EmgPipelineSettings{}, rates[k]).process(*inputs[k]);
            const double worst = compareResults(all[k].processed, plain).worst();
            QVERIFY2(worst <= 1e-12, qPrintable(QStringLiteral("channel %1: %2 x RMS").arg(k).arg(worst)));
        }
        // Same lifts as one channel at a time.
        const ChannelLiftAnalysis single = analysis.analyse(b, kFs, 0.0);
        QCOMPARE(all[2].lifts.size(), single.lifts.size());
        for (std::size_t k = 0; k < single.lifts.size(); ++k)
            QCOMPARE(all[2].lifts[k].samples, single.lifts[k].samples);
        QCOMPARE(all[1].processed.sampleRateHz, 1000.0);
    }

    void testInPlaceGivesTheSameLiftsAndMeasures()
    {
        // What `sare emg summary` runs: the channels' own memory, one envelope
        // at a time. Same numbers as analyse(), with own-envelope and given lifts.
        const EmgLiftAnalysis analysis(EmgPipelineSettings{}, LiftSegmenter{});
        const std::vector<double> a = burstyEmg(8.0, kBursts, 7), b = burstyEmg(8.0, kBursts, 8),
                                  c = burstyEmg(4.0, {{1.5, 2.5}}, 9);
        const std::vector<std::optional<std::vector<LiftWindow>>> liftChoices = {
            std::nullopt, std::vector<LiftWindow>{{0.9, 2.1}, {3.4, 4.6}}};
        for (const auto &lifts : liftChoices) {
            const std::vector<ChannelLiftAnalysis> expected =
                analysis.analyse({{a, kFs, 0.0}, {c, 1000.0, 0.25}, {b, kFs, 0.0}}, lifts);
            std::vector<double> sa = a, sb = b, sc = c;
            const std::vector<ChannelLiftAnalysis> got =
                analysis.analyseInPlace({{sa, kFs, 0.0}, {sc, 1000.0, 0.25}, {sb, kFs, 0.0}}, lifts);
            QCOMPARE(got.size(), expected.size());
            for (std::size_t k = 0; k < got.size(); ++k) {
                QVERIFY(got[k].processed.envelope.empty() && got[k].processed.rectified.empty());
                QCOMPARE(got[k].processed.iemg, expected[k].processed.iemg);
                QCOMPARE(got[k].processed.peak.index, expected[k].processed.peak.index);
                QCOMPARE(got[k].lifts.size(), expected[k].lifts.size());
                QVERIFY(!got[k].lifts.empty());
                for (std::size_t l = 0; l < got[k].lifts.size(); ++l) {
                    QCOMPARE(got[k].lifts[l].samples, expected[k].lifts[l].samples);
                    QCOMPARE(got[k].lifts[l].metrics.peak, expected[k].lifts[l].metrics.peak);
                    QCOMPARE(got[k].lifts[l].metrics.iemg, expected[k].lifts[l].metrics.iemg);
                }
                QCOMPARE(got[k].iemgAcrossLifts->mean, expected[k].iemgAcrossLifts->mean);
                QCOMPARE(got[k].cycleMean, expected[k].cycleMean);
            }
        }
        std::vector<double> huge = overflowingSamples();
        std::vector<double> fine = a;
        try {
            analysis.analyseInPlace({{fine, kFs, 0.0}, {huge, kFs, 0.0}}, std::nullopt);
            QFAIL("no error for non-finite results");
        } catch (const EmgChannelError &e) {
            QCOMPARE(e.channel(), std::size_t(1));
            QVERIFY2(QByteArray(e.what()).contains("not finite"), e.what());
        }
    }

    void testResultsThatOverflowAreAnErrorNamingTheChannel()
    {
        // Finite samples of +-1e308 overflow in the filters: the iEMG would be
        // NaN or inf. That must be an error for that channel, never a number.
        std::vector<double> huge = overflowingSamples();
        const std::vector<double> fine = burstyEmg(8.0, kBursts);
        const EmgLiftAnalysis analysis(EmgPipelineSettings{}, LiftSegmenter{});
        try {
            analysis.analyse({{fine, kFs, 0.0}, {huge, kFs, 0.0}}, std::nullopt);
            QFAIL("no error for non-finite results");
        } catch (const EmgChannelError &e) {
            QCOMPARE(e.channel(), std::size_t(1));
            QVERIFY2(QByteArray(e.what()).contains("not finite"), e.what());
            QVERIFY2(QByteArray(e.what()).contains("1e+308"), e.what());
        }
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, analysis.analyse(huge, kFs, 0.0));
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
