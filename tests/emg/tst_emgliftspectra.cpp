// EmgLiftAnalysis with the spectral stage on (issue 24): per channel and per
// lift MDF/MNF equal SpectralFatigue run directly on the band-passed samples;
// analyse() and analyseInPlace() (what `sare emg summary` runs, reading the
// band-passed signal back from the rectified samples and their signs) agree
// bit for bit; a spectrum that falls lift by lift gives a negative trend;
// short lifts and slow channels get a reason, never a number.
#include "core/emg/EmgLiftAnalysis.h"
#include "core/emg/FastEmgPipeline.h"
#include "core/emg/ParallelChannelAnalysis.h"

#include <QTest>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

using namespace sare::emg;

namespace {

constexpr double kFs = 10000.0;

// Lift k (1-based) is 1.5 s long, starting at 1 + 2.5 (k - 1) s: a sine at
// 220 - 8 k Hz plus uniform noise; rest between lifts is low noise.
std::vector<LiftWindow> liftWindows(int lifts)
{
    std::vector<LiftWindow> w;
    for (int k = 1; k <= lifts; ++k)
        w.push_back({1.0 + 2.5 * (k - 1), 2.5 + 2.5 * (k - 1)});
    return w;
}

std::vector<double> fallingSpectrum(int lifts, std::uint64_t seed = 3)
{
    const std::vector<LiftWindow> w = liftWindows(lifts);
    std::vector<double> x(std::size_t((w.back().endS + 1.0) * kFs));
    std::uint64_t s = seed;
    for (std::size_t i = 0; i < x.size(); ++i) {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        const double u = double(s >> 11) * 0x1.0p-53 - 0.5;
        const double t = double(i) / kFs;
        double v = 0.01 * u;
        for (int k = 1; k <= lifts; ++k)
            if (t >= w[std::size_t(k - 1)].startS && t < w[std::size_t(k - 1)].endS)
                v = std::sin(2.0 * std::numbers::pi * (220.0 - 8.0 * k) * t) + 0.2 * u;
        x[i] = v;
    }
    return x;
}

EmgLiftAnalysis spectralAnalysis()
{
    EmgLiftAnalysis a(EmgPipelineSettings{}, LiftSegmenter{});
    a.setSpectralFatigue(SpectralFatigueSettings{});
    return a;
}

void compareOutcomes(const SpectralOutcome &a, const SpectralOutcome &b)
{
    QCOMPARE(a.ok(), b.ok());
    if (a.ok()) {
        QCOMPARE(a.indices->mdfHz, b.indices->mdfHz);
        QCOMPARE(a.indices->mnfHz, b.indices->mnfHz);
        QCOMPARE(a.indices->bandPower, b.indices->bandPower);
    } else {
        QCOMPARE(int(a.problem->kind), int(b.problem->kind));
    }
}

} // namespace

class TestEmgLiftSpectra : public QObject {
    Q_OBJECT

private slots:
    void offByDefault()
    {
        const EmgLiftAnalysis a(EmgPipelineSettings{}, LiftSegmenter{});
        const std::vector<double> x = fallingSpectrum(3);
        const ChannelLiftAnalysis r = a.analyse(x, kFs, 0.0, liftWindows(3));
        QVERIFY(!r.spectral && !r.fatigue);
        QVERIFY(!r.lifts.front().spectral);
    }

    void equalsSpectralFatigueOnTheBandPassedSamples()
    {
        const std::vector<double> x = fallingSpectrum(6);
        const ChannelLiftAnalysis r = spectralAnalysis().analyse(x, kFs, 0.0, liftWindows(6));
        FastEmgPipeline pipeline(EmgPipelineSettings{}, kFs);
        const EmgChannelResult bp = pipeline.process(x);
        SpectralFatigue direct(SpectralFatigueSettings{}, kFs);
        QVERIFY(r.spectral && r.spectral->ok());
        compareOutcomes(*r.spectral, direct.analyse(bp.bandpassed));
        QCOMPARE(r.lifts.size(), std::size_t(6));
        for (const MeasuredLift &lift : r.lifts) {
            const std::span<const double> part(bp.bandpassed.data() + lift.samples.begin,
                                               lift.samples.size());
            QVERIFY(lift.spectral);
            compareOutcomes(*lift.spectral, direct.analyse(part));
            // the sine dominates: MDF within a bin (4 Hz) of it
            QVERIFY2(std::fabs(lift.spectral->indices->mdfHz - (220.0 - 8.0 * double(lift.index))) < 4.0,
                     qPrintable(QString::number(lift.spectral->indices->mdfHz)));
        }
    }

    void inPlaceEqualsAnalyseBitForBit()
    {
        const std::vector<double> a = fallingSpectrum(5, 3), b = fallingSpectrum(5, 4),
                                  c = fallingSpectrum(4, 5);
        const EmgLiftAnalysis analysis = spectralAnalysis();
        const std::vector<ChannelLiftAnalysis> expected =
            analysis.analyse({{a, kFs, 0.0}, {b, kFs, 0.0}, {c, kFs, 0.0}}, liftWindows(5));
        std::vector<double> sa = a, sb = b, sc = c;
        for (std::size_t threads : {std::size_t(1), std::size_t(2)}) {
            sa = a, sb = b, sc = c;
            const std::vector<ChannelLiftAnalysis> got = analyseInPlaceOnThreads(
                analysis, {{sa, kFs, 0.0}, {sb, kFs, 0.0}, {sc, kFs, 0.0}}, liftWindows(5), threads);
            for (std::size_t ch = 0; ch < 3; ++ch) {
                compareOutcomes(*got[ch].spectral, *expected[ch].spectral);
                QCOMPARE(got[ch].lifts.size(), expected[ch].lifts.size());
                for (std::size_t k = 0; k < got[ch].lifts.size(); ++k)
                    compareOutcomes(*got[ch].lifts[k].spectral, *expected[ch].lifts[k].spectral);
                QCOMPARE(got[ch].fatigue->mdf.perLift->slope, expected[ch].fatigue->mdf.perLift->slope);
            }
        }
    }

    void fallingSpectrumGivesANegativeTrend()
    {
        const std::vector<double> x = fallingSpectrum(8);
        const ChannelLiftAnalysis r = spectralAnalysis().analyse(x, kFs, 0.0, liftWindows(8));
        QVERIFY(r.fatigue);
        QCOMPARE(r.fatigue->lifts, std::size_t(8));
        const LinearFit &perLift = *r.fatigue->mdf.perLift;
        QVERIFY2(std::fabs(perLift.slope + 8.0) < 1.0, qPrintable(QString::number(perLift.slope)));
        QVERIFY(*perLift.ciHigh < 0.0);
        QVERIFY(std::fabs(r.fatigue->mdf.perSecond->slope + 8.0 / 2.5) < 0.4);
        QVERIFY(*r.fatigue->mnf.perLift->ciHigh < 0.0);
        QVERIFY(*r.fatigue->mdf.quarterChangePct < -10.0);
    }

    void shortLiftGetsAReasonAndIsLeftOutOfTheTrend()
    {
        std::vector<LiftWindow> w = liftWindows(4);
        w[1].endS = w[1].startS + 0.3; // 0.3 s: one 0.25 s window, not two
        const std::vector<double> x = fallingSpectrum(4);
        const ChannelLiftAnalysis r = spectralAnalysis().analyse(x, kFs, 0.0, w);
        QVERIFY(r.lifts[1].spectral && !r.lifts[1].spectral->ok());
        QCOMPARE(int(r.lifts[1].spectral->problem->kind), int(SpectralProblem::Kind::TooShort));
        QCOMPARE(QString::fromStdString(r.lifts[1].spectral->problem->describe("lift 2 of channel LES")),
                 QStringLiteral("lift 2 of channel LES: 0.3 s, shorter than two 0.25 s windows"));
        QCOMPARE(r.fatigue->lifts, std::size_t(3));
    }

    void slowChannelGetsAReasonForChannelAndLifts()
    {
        // 500 Hz: the pipeline runs (its band-pass is designed for the rate), the spectrum cannot.
        EmgPipelineSettings slow;
        slow.bandPassLowHz = 20.0;
        slow.bandPassHighHz = 200.0;
        EmgLiftAnalysis a(slow, LiftSegmenter{});
        a.setSpectralFatigue(SpectralFatigueSettings{});
        std::vector<double> x(5000);
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] = std::sin(0.7 * double(i)) + std::sin(1.3 * double(i));
        const ChannelLiftAnalysis r =
            a.analyse(x, 500.0, 0.0, std::vector<LiftWindow>{{1.0, 3.0}, {4.0, 6.0}});
        QVERIFY(r.spectral && !r.spectral->ok());
        QCOMPARE(int(r.spectral->problem->kind), int(SpectralProblem::Kind::SampleRateTooLow));
        QVERIFY(QString::fromStdString(r.spectral->problem->describe("channel EMG1"))
                    .startsWith(QStringLiteral(
                        "channel EMG1: sampled at 500 Hz, too slowly for the 50-400 Hz band")));
        for (const MeasuredLift &lift : r.lifts)
            QCOMPARE(int(lift.spectral->problem->kind), int(SpectralProblem::Kind::SampleRateTooLow));
        QCOMPARE(r.fatigue->lifts, std::size_t(0));
    }

    void refusesBadSettings()
    {
        EmgLiftAnalysis a(EmgPipelineSettings{}, LiftSegmenter{});
        SpectralFatigueSettings bad;
        bad.overlapFraction = 1.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, a.setSpectralFatigue(bad));
        QVERIFY(!a.spectralFatigue());
    }
};

QTEST_APPLESS_MAIN(TestEmgLiftSpectra)
#include "tst_emgliftspectra.moc"
