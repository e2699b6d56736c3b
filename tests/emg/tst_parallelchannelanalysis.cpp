// analyseInPlaceOnThreads (issue 21): one recording's channels on 1 to 6 threads give the results
// of one thread to the bit (a channel alone in a SIMD lane computes what it does in a pair), in
// input order, and the error one thread would report when channels fail.

#include "core/emg/EmgLiftAnalysis.h"
#include "core/emg/ParallelChannelAnalysis.h"

#include <QTest>

#include <cstdint>
#include <cstring>
#include <vector>

using namespace sare::emg;

namespace {

std::vector<double> burstyEmg(std::size_t n, double fs, std::uint64_t seed)
{
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) {
        seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
        const double t = double(i) / fs;
        const double amplitude = int(t) % 2 == 0 ? 1.0 : 0.02; // a 1 s burst every 2 s
        x[i] = amplitude * (2.0 * double(seed >> 11) * 0x1.0p-53 - 1.0);
    }
    return x;
}

struct Channels {
    std::vector<std::vector<double>> samples;
    std::vector<double> rates;

    std::vector<EmgChannelBuffer> buffers()
    {
        std::vector<EmgChannelBuffer> out;
        for (std::size_t k = 0; k < samples.size(); ++k)
            out.push_back({samples[k], rates[k], 0.25 * double(k)});
        return out;
    }
};

// Five channels: two rates, lengths that pair and one that does not.
Channels fiveChannels()
{
    Channels c;
    const std::vector<std::pair<std::size_t, double>> shapes{
        {16000, 2000.0}, {16000, 2000.0}, {12000, 2000.0}, {20000, 4000.0}, {16000, 2000.0}};
    for (std::size_t k = 0; k < shapes.size(); ++k) {
        c.samples.push_back(burstyEmg(shapes[k].first, shapes[k].second, 17 + k));
        c.rates.push_back(shapes[k].second);
    }
    return c;
}

bool same(double a, double b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

EmgLiftAnalysis analysis()
{
    return EmgLiftAnalysis(EmgPipelineSettings{},
                           LiftSegmenter(StrainSegmentationSettings{}, OnsetSettings{}));
}

} // namespace

class TestParallelChannelAnalysis : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testAnyThreadCountGivesOneThreadsResults()
    {
        Channels reference = fiveChannels();
        const std::vector<ChannelLiftAnalysis> one =
            analyseInPlaceOnThreads(analysis(), reference.buffers(), std::nullopt, 1);
        QCOMPARE(one.size(), std::size_t(5));
        for (std::size_t threads = 2; threads <= 6; ++threads) {
            Channels c = fiveChannels();
            const std::vector<ChannelLiftAnalysis> got =
                analyseInPlaceOnThreads(analysis(), c.buffers(), std::nullopt, threads);
            QCOMPARE(got.size(), one.size());
            for (std::size_t k = 0; k < got.size(); ++k) {
                QVERIFY2(same(got[k].processed.iemg, one[k].processed.iemg), qPrintable(QString::number(k)));
                QVERIFY(same(got[k].processed.peak.value, one[k].processed.peak.value));
                QCOMPARE(got[k].processed.peak.index, one[k].processed.peak.index);
                QCOMPARE(got[k].processed.sampleRateHz, one[k].processed.sampleRateHz);
                QCOMPARE(got[k].lifts.size(), one[k].lifts.size());
                QVERIFY(!got[k].lifts.empty());
                for (std::size_t l = 0; l < got[k].lifts.size(); ++l) {
                    QVERIFY(same(got[k].lifts[l].metrics.iemg, one[k].lifts[l].metrics.iemg));
                    QVERIFY(same(got[k].lifts[l].metrics.peak, one[k].lifts[l].metrics.peak));
                }
                // The samples, overwritten with the rectified signal, are the same too.
                QVERIFY(std::memcmp(c.samples[k].data(), reference.samples[k].data(),
                                    c.samples[k].size() * sizeof(double)) == 0);
            }
        }
    }

    void testFailingChannelIsTheOneOneThreadNames()
    {
        for (std::size_t threads = 1; threads <= 5; ++threads) {
            Channels c = fiveChannels();
            c.samples[3].resize(10); // too short for the filters, at 4000 Hz
            c.samples[4].resize(10); // and at 2000 Hz, the rate one thread runs first
            try {
                analyseInPlaceOnThreads(analysis(), c.buffers(), std::nullopt, threads);
                QFAIL("no EmgChannelError");
            } catch (const EmgChannelError &e) {
                // Not the lowest index (3, in the last group but one): the lowest rate's first.
                QCOMPARE(e.channel(), std::size_t(4));
                QVERIFY2(QString::fromUtf8(e.what()).contains("10 samples"), e.what());
            }
        }
    }

    void testNoChannels() { QVERIFY(analyseInPlaceOnThreads(analysis(), {}, std::nullopt, 4).empty()); }
};

QTEST_GUILESS_MAIN(TestParallelChannelAnalysis)
#include "tst_parallelchannelanalysis.moc"
