// SyntheticEmg: amplitude follows activation, deterministic by seed, artefacts where asked.
#include "devices/sim/SyntheticEmg.h"

#include <QtTest>
#include <cmath>
#include <numbers>
#include <vector>

using sare::sim::SyntheticEmg;
using sare::sim::SyntheticEmgConfig;

namespace {
double rms(const std::vector<double> &v, std::size_t from = 0)
{
    double s = 0;
    for (std::size_t i = from; i < v.size(); ++i)
        s += v[i] * v[i];
    return std::sqrt(s / double(v.size() - from));
}

std::vector<double> generate(SyntheticEmg &emg, double activation, double seconds)
{
    std::vector<double> out(std::size_t(emg.config().sampleRateHz * seconds));
    emg.generate(activation, activation, out);
    return out;
}
} // namespace

class TestSyntheticEmg : public QObject {
    Q_OBJECT
private slots:
    void testAmplitudeFollowsActivation()
    {
        SyntheticEmg emg;
        generate(emg, 0.5, 0.2); // let the filters settle
        const double low = rms(generate(emg, 0.2, 2.0));
        const double high = rms(generate(emg, 0.8, 2.0));
        QVERIFY(high > low);
        QVERIFY2(std::abs(high / low - 4.0) < 0.4, qPrintable(QString::number(high / low)));
        const double mid = rms(generate(emg, 0.5, 2.0));
        QVERIFY2(std::abs(mid - emg.expectedRmsV(0.5)) < 0.1 * emg.expectedRmsV(0.5),
                 qPrintable(QString::number(mid)));
    }

    void testTypicalSurfaceEmgAmplitudeInVolts()
    {
        SyntheticEmg emg;
        const double full = rms(generate(emg, 1.0, 1.0), 2000);
        QVERIFY(full > 0.05e-3 && full < 1e-3);
    }

    void testRelaxedMuscleShowsOnlyTheNoiseFloor()
    {
        SyntheticEmgConfig c;
        c.noiseFloorRmsV = 5e-6;
        SyntheticEmg emg(c);
        const double floor = rms(generate(emg, 0.0, 1.0));
        QVERIFY(std::abs(floor - 5e-6) < 0.5e-6);
    }

    void testSameSeedSameSignalOtherSeedDiffers()
    {
        SyntheticEmgConfig c;
        c.seed = 42;
        c.ecgAmplitudeV = 40e-6;
        c.mainsAmplitudeV = 10e-6;
        SyntheticEmg a(c), b(c);
        c.seed = 43;
        SyntheticEmg other(c);
        const auto x = generate(a, 0.3, 1.0);
        QCOMPARE(generate(b, 0.3, 1.0), x);
        QVERIFY(generate(other, 0.3, 1.0) != x);
    }

    void testMainsArtefactAppearsAtFiftyHertz()
    {
        SyntheticEmgConfig c;
        c.mainsAmplitudeV = 20e-6;
        SyntheticEmg emg(c);
        const auto x = generate(emg, 0.0, 1.0);
        double s = 0, co = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            const double t = double(i) / c.sampleRateHz;
            s += x[i] * std::sin(2 * std::numbers::pi * 50 * t);
            co += x[i] * std::cos(2 * std::numbers::pi * 50 * t);
        }
        const double amplitude = 2.0 * std::hypot(s, co) / double(x.size());
        QVERIFY2(std::abs(amplitude - 20e-6) < 2e-6, qPrintable(QString::number(amplitude)));
    }

    void testEcgAddsQrsPulsesAtHeartRate()
    {
        SyntheticEmgConfig c;
        c.ecgAmplitudeV = 100e-6;
        c.noiseFloorRmsV = 1e-6;
        SyntheticEmg emg(c);
        const auto x = generate(emg, 0.0, 10.0);
        int peaks = 0;
        double lastPeakS = -1;
        for (std::size_t i = 0; i < x.size(); ++i) {
            const double t = double(i) / c.sampleRateHz;
            if (x[i] > 60e-6 && t - lastPeakS > 0.3) {
                ++peaks;
                lastPeakS = t;
            }
        }
        QVERIFY2(peaks >= 10 && peaks <= 14, qPrintable(QString::number(peaks))); // ~1.2 Hz over 10 s
    }

    void testRejectsBandAboveNyquist()
    {
        SyntheticEmgConfig c;
        c.sampleRateHz = 800;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SyntheticEmg{c});
    }
};

QTEST_APPLESS_MAIN(TestSyntheticEmg)
#include "tst_syntheticemg.moc"
