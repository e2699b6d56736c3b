#include "core/emg/LiftSegmenter.h"

#include <QTest>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

using namespace sare::emg;

namespace {

constexpr double kStrainFs = 500.0;
constexpr double kEmgFs = 10000.0;
constexpr double kCycleS = 2.0;
constexpr double kPeakPct = 20.0;

// Strain in % at 500 Hz: raised-cosine flexion-extension cycles of 2 s
// peaking at 20 %, starting at the given times.
std::vector<double> strainTrace(double seconds, const std::vector<double> &starts)
{
    std::vector<double> x(std::size_t(seconds * kStrainFs), 0.0);
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double t = double(i) / kStrainFs;
        for (double t0 : starts) {
            if (t >= t0 && t < t0 + kCycleS)
                x[i] = kPeakPct * 0.5 * (1 - std::cos(2 * std::numbers::pi * (t - t0) / kCycleS));
        }
    }
    return x;
}

// The cycle crosses the lower threshold (0.2 of the range) at acos(0.6) / 2pi of the cycle.
const double kLowerCrossingS = std::acos(0.6) / (2 * std::numbers::pi) * kCycleS;

} // namespace

class TestLiftSegmenter : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testSegmentsStrainCycles()
    {
        const std::vector<double> starts{1.0, 4.0, 7.0};
        const auto lifts = LiftSegmenter().fromStrain(strainTrace(10.0, starts), kStrainFs);
        QCOMPARE(lifts.size(), std::size_t(3));
        for (std::size_t k = 0; k < lifts.size(); ++k) {
            QVERIFY(std::fabs(lifts[k].startS - (starts[k] + kLowerCrossingS)) <= 1.0 / kStrainFs);
            QVERIFY(std::fabs(lifts[k].endS - (starts[k] + kCycleS - kLowerCrossingS)) <= 1.0 / kStrainFs);
        }
    }
    void testMapsStrainLiftsOntoTenKilohertzEmg()
    {
        const std::vector<double> strain = strainTrace(10.0, {1.0, 4.0, 7.0});
        const double offsetS = 0.25; // both channels start 0.25 s into the recording
        const auto lifts = LiftSegmenter().fromStrain(strain, kStrainFs, offsetS);
        const std::size_t emgSamples = std::size_t(10.0 * kEmgFs);
        for (const LiftWindow &lift : lifts) {
            const SampleRange strainRange = lift.samplesIn(kStrainFs, offsetS, strain.size());
            const SampleRange emgRange = lift.samplesIn(kEmgFs, offsetS, emgSamples);
            // 20 EMG samples per strain sample, same instants.
            QCOMPARE(emgRange.begin, strainRange.begin * 20);
            QCOMPARE(emgRange.end, strainRange.end * 20);
            QVERIFY(strain[strainRange.begin] > 4.0);
            QVERIFY(strain[strainRange.begin - 1] <= 4.0);
            QVERIFY(strain[strainRange.end] <= 4.0);
            QVERIFY(strain[strainRange.end - 1] > 4.0);
        }
        QVERIFY(std::fabs(lifts[0].startS - (offsetS + 1.0 + kLowerCrossingS)) <= 1.0 / kStrainFs);
    }
    void testWindowClampsToChannel()
    {
        const LiftWindow w{9.5, 12.0};
        QCOMPARE(w.samplesIn(100.0, 0.0, 1000), (SampleRange{950, 1000}));
        QCOMPARE((LiftWindow{-1.0, 0.5}).samplesIn(100.0, 0.0, 1000), (SampleRange{0, 50}));
        QCOMPARE((LiftWindow{20.0, 21.0}).samplesIn(100.0, 0.0, 1000), (SampleRange{1000, 1000}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, w.samplesIn(0.0, 0.0, 1000));
    }
    void testHysteresisIgnoresDipBetweenThresholds()
    {
        // A cycle that dips to 6 % (between the 4 % and 10 % thresholds) mid-way stays one lift.
        std::vector<double> x = strainTrace(6.0, {1.0});
        for (std::size_t i = std::size_t(1.9 * kStrainFs); i < std::size_t(2.1 * kStrainFs); ++i)
            x[i] = 6.0;
        QCOMPARE(LiftSegmenter().fromStrain(x, kStrainFs).size(), std::size_t(1));
    }
    void testRejectsShortAndIncompleteCycles()
    {
        std::vector<double> x = strainTrace(10.0, {1.0, 4.0, 9.0}); // the last is cut by the end
        for (std::size_t i = std::size_t(6.0 * kStrainFs); i < std::size_t(6.2 * kStrainFs); ++i)
            x[i] = 15.0; // 0.2 s spike: shorter than 0.5 s
        const auto lifts = LiftSegmenter().fromStrain(x, kStrainFs);
        QCOMPARE(lifts.size(), std::size_t(2));
        QVERIFY(lifts[1].startS < 5.0);
        StrainSegmentationSettings lenient;
        lenient.minDurationS = 0.1;
        QCOMPARE(LiftSegmenter(lenient).fromStrain(x, kStrainFs).size(), std::size_t(3));
    }
    void testFallingPolaritySegmentsPressure()
    {
        // SKS pressure: 300 kPa upright, 4.5 kPa lower per % strain.
        std::vector<double> pressure = strainTrace(10.0, {1.0, 4.0, 7.0});
        for (double &p : pressure)
            p = 300.0 - 4.5 * p;
        StrainSegmentationSettings s;
        s.polarity = StrainSegmentationSettings::Polarity::Falling;
        const auto lifts = LiftSegmenter(s).fromStrain(pressure, kStrainFs);
        QCOMPARE(lifts.size(), std::size_t(3));
        QVERIFY(std::fabs(lifts[2].startS - (7.0 + kLowerCrossingS)) <= 1.0 / kStrainFs);
        QCOMPARE(LiftSegmenter().fromStrain(pressure, kStrainFs).size(), std::size_t(2)); // wrong way up
    }
    void testFallsBackToEnvelopeBursts()
    {
        std::vector<double> env(std::size_t(4 * 1000), 0.01);
        for (std::size_t i = 1000; i < 1800; ++i)
            env[i] = 0.3;
        const auto lifts = LiftSegmenter().fromEnvelope(env, 1000.0, 2.0);
        QCOMPARE(lifts.size(), std::size_t(1));
        QVERIFY(std::fabs(lifts[0].startS - 3.0) < 1e-12);
        QVERIFY(std::fabs(lifts[0].endS - 3.8) < 1e-12);
    }
    void testRejectsBadStrainInput()
    {
        const LiftSegmenter segmenter;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 segmenter.fromStrain(std::vector<double>{}, kStrainFs));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 segmenter.fromStrain(std::vector<double>(100, 3.0), kStrainFs));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, segmenter.fromStrain(strainTrace(3, {1.0}), -1.0));
        StrainSegmentationSettings s;
        s.lowerFraction = 0.6; // above the upper threshold
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, LiftSegmenter{s});
    }
};

QTEST_APPLESS_MAIN(TestLiftSegmenter)
#include "tst_liftsegmenter.moc"
