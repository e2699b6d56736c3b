// The fast EMG pipeline against the plain one (<= 1e-9 x RMS) on many
// settings, rates, lengths and channel layouts, and against SciPy's golden output.

#include "GoldenData.h"
#include "core/emg/EmgMeasures.h"
#include "core/emg/EmgPipeline.h"
#include "core/emg/FastEmgPipeline.h"

#include <QtTest>
#include <cmath>

using namespace sare::emg;

namespace {

double maxAbsDifference(std::span<const double> a, std::span<const double> b)
{
    if (a.size() != b.size())
        return INFINITY;
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        worst = std::max(worst, std::abs(a[i] - b[i]));
    return worst;
}

// Fails the test unless fast and plain agree within 1e-9 x RMS of the plain outputs.
void compare(const EmgChannelResult &fast, const EmgChannelResult &plain, const QString &what)
{
    const double bpTol = 1e-9 * rootMeanSquare(plain.bandpassed);
    const double envTol = 1e-9 * rootMeanSquare(plain.envelope);
    QVERIFY2(maxAbsDifference(fast.bandpassed, plain.bandpassed) <= bpTol,
             qPrintable(what + QStringLiteral(" bp")));
    QVERIFY2(maxAbsDifference(fast.rectified, plain.rectified) <= bpTol,
             qPrintable(what + QStringLiteral(" rect")));
    QVERIFY2(maxAbsDifference(fast.envelope, plain.envelope) <= envTol,
             qPrintable(what + QStringLiteral(" env")));
    QVERIFY2(maxAbsDifference(fast.movingRms, plain.movingRms) <= bpTol,
             qPrintable(what + QStringLiteral(" rms")));
    QVERIFY2(std::abs(fast.iemg - plain.iemg) <= 1e-9 * std::abs(plain.iemg),
             qPrintable(what + QStringLiteral(" iemg")));
    QVERIFY2(std::abs(fast.peak.value - plain.peak.value) <= envTol,
             qPrintable(what + QStringLiteral(" peak")));
    QVERIFY2(std::abs(fast.envelope[plain.peak.index] - plain.peak.value) <= envTol,
             qPrintable(what + QStringLiteral(" peak index")));
    QCOMPARE(fast.peak.timeS, double(fast.peak.index) / plain.sampleRateHz);
    QCOMPARE(fast.sampleRateHz, plain.sampleRateHz);
}

std::vector<double> emg(std::size_t n, double fs, std::uint64_t seed)
{
    EmgTestSignalSpec spec;
    spec.sampleRateHz = fs;
    spec.seed = seed;
    spec.offset = 0.2;
    spec.burstPeriodS = 1.5;
    spec.sines = {{0.3, 50.0, 0.0}, {1.0, 0.5, 0.2}};
    return EmgTestSignal::generate(spec, n);
}

} // namespace

class TestFastEmgPipeline : public QObject {
    Q_OBJECT

private slots:
    void testMatchesPlainPipelineForSettingsAndRates_data()
    {
        QTest::addColumn<double>("fs");
        QTest::addColumn<int>("bandOrder");
        QTest::addColumn<int>("envelopeOrder");
        QTest::addColumn<bool>("notch");
        QTest::addColumn<int>("samples");
        QTest::newRow("defaults 10 kHz") << 10000.0 << 4 << 4 << false << 50000;
        QTest::newRow("notch 10 kHz") << 10000.0 << 4 << 4 << true << 20000;
        QTest::newRow("odd orders 2 kHz") << 2000.0 << 3 << 5 << false << 9001;
        QTest::newRow("order 10 / 1 1 kHz") << 1000.0 << 10 << 1 << true << 5000;
        QTest::newRow("order 1 / 10 2 kHz") << 2000.0 << 1 << 10 << false << 7000;
        QTest::newRow("just above the pad length") << 10000.0 << 4 << 4 << false << 28;
        QTest::newRow("pad length + 2") << 1000.0 << 4 << 4 << false << 29;
    }

    void testMatchesPlainPipelineForSettingsAndRates()
    {
        QFETCH(double, fs);
        QFETCH(int, bandOrder);
        QFETCH(int, envelopeOrder);
        QFETCH(bool, notch);
        QFETCH(int, samples);
        EmgPipelineSettings s;
        s.bandPassOrder = bandOrder;
        s.envelopeOrder = envelopeOrder;
        s.bandPassLowHz = 30.0;
        s.bandPassHighHz = std::min(400.0, 0.4 * fs);
        s.notchEnabled = notch;
        s.movingRmsWindowMs = 50.0;
        const EmgPipeline plain(s, fs);
        FastEmgPipeline fast(s, fs);
        const std::vector<double> a = emg(std::size_t(samples), fs, 11),
                                  b = emg(std::size_t(samples), fs, 12);
        const std::vector<EmgChannelResult> pair = fast.process({a, b});
        compare(pair[0], plain.process(a), QStringLiteral("lane a"));
        compare(pair[1], plain.process(b), QStringLiteral("lane b"));
        compare(fast.process(a), plain.process(a), QStringLiteral("single"));
    }

    void testPairsChannelsOfEqualLengthAndHandlesOddOnes()
    {
        const double fs = 2000.0;
        FastEmgPipeline fast(EmgPipelineSettings{}, fs);
        const EmgPipeline plain(EmgPipelineSettings{}, fs);
        const std::vector<double> a = emg(4000, fs, 1), b = emg(3000, fs, 2), c = emg(4000, fs, 3);
        const std::vector<EmgChannelResult> r = fast.process({a, b, c});
        QCOMPARE(r.size(), std::size_t(3));
        compare(r[0], plain.process(a), QStringLiteral("a"));
        compare(r[1], plain.process(b), QStringLiteral("b"));
        compare(r[2], plain.process(c), QStringLiteral("c"));
    }

    void testMatchesScipyOnLongRecording()
    {
        for (const golden::FilterCase &c : golden::readFilterCases()) {
            if (c.name != QLatin1String("pipeline_10k_long"))
                continue;
            const std::vector<double> x = c.input();
            const EmgChannelResult r = FastEmgPipeline(EmgPipelineSettings{}, c.fs).process(x);
            const double bp =
                golden::maxDifference(c.series.value(QStringLiteral("bandpassed")), r.bandpassed) /
                c.scalar(QStringLiteral("rms_bandpassed"));
            const double env = golden::maxDifference(c.series.value(QStringLiteral("envelope")), r.envelope) /
                               c.scalar(QStringLiteral("rms_envelope"));
            QVERIFY(bp <= 1e-9);
            QVERIFY(env <= 1e-9);
            QVERIFY(std::abs(r.iemg - c.scalar(QStringLiteral("iemg"))) <=
                    1e-9 * c.scalar(QStringLiteral("iemg")));
            qInfo("fast pipeline vs SciPy, %zu samples: band-pass %.3g x RMS, envelope %.3g x RMS", x.size(),
                  bp, env);
            return;
        }
        QFAIL("golden case pipeline_10k_long missing");
    }

    void testDroppedStagesLeaveTheOthersUnchanged()
    {
        // `sare emg summary` keeps only rectified and envelope: the same bits as a full run.
        const double fs = 10000.0;
        const std::vector<double> a = emg(30000, fs, 5), b = emg(30000, fs, 6);
        FastEmgPipeline full(EmgPipelineSettings{}, fs), lean(EmgPipelineSettings{}, fs);
        lean.setStages(EmgStages::liftsOnly());
        const std::vector<EmgChannelResult> f = full.process({a, b}), l = lean.process({a, b});
        for (std::size_t k = 0; k < 2; ++k) {
            QVERIFY(l[k].bandpassed.empty());
            QVERIFY(l[k].movingRms.empty());
            QCOMPARE(l[k].rectified, f[k].rectified);
            QCOMPARE(l[k].envelope, f[k].envelope);
            QCOMPARE(l[k].iemg, f[k].iemg);
            QCOMPARE(l[k].peak.index, f[k].peak.index);
            QVERIFY(!f[k].bandpassed.empty() && !f[k].movingRms.empty());
        }
    }

    void testInPlaceGivesTheSameBitsAsProcess()
    {
        // `sare emg summary` runs processInPlace: the samples become the
        // rectified signal, one envelope buffer serves every channel. Pairs
        // (a, c) and (b, d), a lone e, and a notch for an odd section count.
        const double fs = 4000.0;
        EmgPipelineSettings settings;
        settings.notchEnabled = true;
        settings.notchHz = 50.0;
        FastEmgPipeline full(settings, fs), lean(settings, fs);
        const std::vector<std::vector<double>> raw = {emg(4000, fs, 11), emg(3000, fs, 12), emg(4000, fs, 13),
                                                      emg(3000, fs, 14), emg(2500, fs, 15)};
        const std::vector<EmgChannelResult> expected =
            full.process(std::vector<std::span<const double>>(raw.begin(), raw.end()));
        std::vector<std::vector<double>> samples = raw;
        std::vector<std::size_t> visited;
        lean.processInPlace(std::vector<std::span<double>>(samples.begin(), samples.end()),
                            [&](std::size_t k, const EmgChannelResult &summary, std::span<const double> rect,
                                std::span<const double> env, SignBits *signs) {
                                visited.push_back(k);
                                QVERIFY(!signs);                          // not asked for
                                QCOMPARE(rect.data(), samples[k].data()); // the samples' own memory
                                QVERIFY(std::equal(rect.begin(), rect.end(), expected[k].rectified.begin(),
                                                   expected[k].rectified.end()));
                                QVERIFY(std::equal(env.begin(), env.end(), expected[k].envelope.begin(),
                                                   expected[k].envelope.end()));
                                QCOMPARE(summary.iemg, expected[k].iemg);
                                QCOMPARE(summary.peak.value, expected[k].peak.value);
                                QCOMPARE(summary.peak.index, expected[k].peak.index);
                                QCOMPARE(summary.peak.timeS, expected[k].peak.timeS);
                                QCOMPARE(summary.sampleRateHz, fs);
                                QVERIFY(summary.rectified.empty() && summary.envelope.empty());
                            });
        QCOMPARE(visited, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
        for (std::size_t k = 0; k < raw.size(); ++k)
            QVERIFY(samples[k] != raw[k]); // overwritten, as documented
    }

    void testInPlaceSignsGiveTheBandPassedSignalBack()
    {
        // The spectral stage of `sare emg summary` reads the band-passed signal
        // from the rectified samples and their sign bits: it must be exact.
        const double fs = 4000.0;
        FastEmgPipeline full(EmgPipelineSettings{}, fs), lean(EmgPipelineSettings{}, fs);
        lean.setKeepSigns(true);
        const std::vector<std::vector<double>> raw = {emg(4000, fs, 31), emg(4000, fs, 32),
                                                      emg(2999, fs, 33)};
        const std::vector<EmgChannelResult> expected =
            full.process(std::vector<std::span<const double>>(raw.begin(), raw.end()));
        std::vector<std::vector<double>> samples = raw;
        int negatives = 0;
        lean.processInPlace(std::vector<std::span<double>>(samples.begin(), samples.end()),
                            [&](std::size_t k, const EmgChannelResult &, std::span<const double> rect,
                                std::span<const double>, SignBits *signs) {
                                QVERIFY(signs);
                                QCOMPARE(signs->size(), rect.size());
                                const BandpassedSignal view(rect, *signs);
                                std::vector<double> back(rect.size());
                                view.copyTo(0, back);
                                QVERIFY(std::equal(back.begin(), back.end(), expected[k].bandpassed.begin(),
                                                   expected[k].bandpassed.end()));
                                const BandpassedSignal tail = view.part(1000, 500);
                                for (std::size_t i = 0; i < tail.size(); ++i) {
                                    QCOMPARE(tail[i], expected[k].bandpassed[1000 + i]);
                                    negatives += tail[i] < 0.0;
                                }
                            });
        QVERIFY(negatives > 500); // about half of 3 x 500: the signs were really restored
    }

    void testInPlaceRefusesAShortChannelBeforeOverwritingAny()
    {
        FastEmgPipeline fast(EmgPipelineSettings{}, 10000.0);
        const std::vector<double> longOne = emg(5000, 10000.0, 21);
        std::vector<double> a = longOne, tooShort(27, 0.5);
        bool called = false;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 fast.processInPlace({std::span<double>(a), std::span<double>(tooShort)},
                                                     [&](auto...) { called = true; }));
        QVERIFY(!called);
        QCOMPARE(a, longOne);
    }

    void testRejectsTooShortInput()
    {
        FastEmgPipeline fast(EmgPipelineSettings{}, 10000.0);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, fast.process(std::vector<double>(27, 0.5)));
    }
};

QTEST_GUILESS_MAIN(TestFastEmgPipeline)
#include "tst_fastemgpipeline.moc"
