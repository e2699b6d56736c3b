// SyntheticEmg: amplitude follows activation, deterministic by seed, artefacts where asked;
// with muscle fatigue the spectrum compresses by CV/CV0, without it nothing changes.
#include "core/emg/FastEmgPipeline.h"
#include "core/emg/SpectralFatigue.h"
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

    void testFatigueOffGivesTheFixedSpectrumGeneratorsSamples()
    {
        // Pinned from the generator before the fatigue model existed (main at c685466, same
        // config and activation course): fatigue off must not change a bit, whatever its
        // parameters say.
        SyntheticEmgConfig c;
        c.seed = 7;
        c.mainsAmplitudeV = 10e-6;
        c.ecgAmplitudeV = 40e-6;
        c.fatigue.recoveryHalfTimeS = 1.0;
        c.fatigue.referenceSlopePerS = 0.01;
        SyntheticEmg emg(c);
        std::vector<double> out(10);
        double sumOfSquares = 0.0;
        std::vector<double> picks;
        for (int b = 0; b < 3000; ++b) {
            emg.generate(0.5 + 0.4 * std::sin(b * 0.003), 0.5 + 0.4 * std::sin((b + 1) * 0.003), out);
            for (double v : out)
                sumOfSquares += v * v;
            if (b % 1000 == 999)
                picks.push_back(out[9]);
        }
        QCOMPARE(sumOfSquares, 0x1.f4e7041235894p-10);
        QCOMPARE(picks,
                 (std::vector<double>{0x1.822a4dd9c0305p-13, 0x1.24883f5c7ff8p-12, -0x1.203800a8833bep-13}));
        QCOMPARE(emg.spectralScale(), 1.0);
        QVERIFY(!emg.fatigueModel());
    }

    void testFatigueCompressesTheSpectrumByTheConductionVelocityRatio()
    {
        // 60 s of 60 % activation. The last 10 s of the tired EMG against the same 10 s of a
        // fixed-spectrum generator with the same seed (the same white noise) whose band is the
        // fresh one times the CV ratio of that stretch: the same spectrum, and an RMS larger by
        // the ratio's inverse square root (P_S(f) = S^-2 P(f / S)). No noise floor, whole spectrum.
        SyntheticEmgConfig c;
        c.muscleFatigue = true;
        c.noiseFloorRmsV = 0.0;
        c.seed = 11;
        SyntheticEmg emg(c);
        const std::vector<double> fresh = generate(emg, 0.6, 10.0);
        generate(emg, 0.6, 40.0);
        const double first = emg.spectralScale();
        const std::vector<double> tired = generate(emg, 0.6, 10.0);
        const double scale = 0.5 * (first + emg.spectralScale()); // the stretch's middle
        QVERIFY2(scale < 0.85, qPrintable(QString::number(scale)));

        SyntheticEmgConfig fixed = c;
        fixed.muscleFatigue = false;
        fixed.bandLowHz *= scale;
        fixed.bandHighHz *= scale;
        SyntheticEmg reference(fixed);
        generate(reference, 0.6, 50.0);
        const std::vector<double> expected = generate(reference, 0.6, 10.0);

        sare::emg::SpectralFatigueSettings wholeSpectrum;
        wholeSpectrum.bandLowHz = 1.0;
        wholeSpectrum.bandHighHz = 0.499 * c.sampleRateHz;
        sare::emg::SpectralFatigue spectral(wholeSpectrum, c.sampleRateHz);
        const auto mdf = [&](std::span<const double> x) {
            const auto outcome = spectral.analyse(x);
            if (!outcome.ok())
                qFatal("no MDF");
            return outcome.indices->mdfHz;
        };
        const QString what = QStringLiteral("MDF fresh %1 Hz, tired %2 Hz, fixed band x %3: %4 Hz")
                                 .arg(mdf(fresh))
                                 .arg(mdf(tired))
                                 .arg(scale)
                                 .arg(mdf(expected));
        qInfo("%s", qPrintable(what));
        QVERIFY2(std::abs(mdf(tired) / mdf(expected) - 1.0) < 0.01, qPrintable(what));
        QVERIFY2(std::abs(rms(tired) / rms(expected) * std::sqrt(scale) - 1.0) < 0.01,
                 qPrintable(QString::number(rms(tired) / rms(expected))));
        // Against the fresh stretch (other noise, and S falling from 1 to 0.95 within it).
        QVERIFY2(mdf(tired) / mdf(fresh) < 0.9, qPrintable(what));

        // The 50-400 Hz band-passed signal, as the analysis sees it: the fixed spectrum is
        // nearly flat there, so its MDF moves less than in proportion, but it moves.
        sare::emg::FastEmgPipeline pipeline(sare::emg::EmgPipelineSettings{}, c.sampleRateHz);
        sare::emg::SpectralFatigue analysisBand(sare::emg::SpectralFatigueSettings{}, c.sampleRateHz);
        const auto bandMdf = [&](const std::vector<double> &x) {
            const auto outcome = analysisBand.analyse(pipeline.process(x).bandpassed);
            return outcome.ok() ? outcome.indices->mdfHz : 0.0;
        };
        const double bandFresh = bandMdf(fresh), bandTired = bandMdf(tired);
        qInfo("50-400 Hz band: MDF %g -> %g Hz", bandFresh, bandTired);
        QVERIFY(bandTired < bandFresh - 3.0);
    }

    void testFatigueWithoutAmplitudeScalingKeepsTheRms()
    {
        SyntheticEmgConfig c;
        c.muscleFatigue = true;
        c.fatigueScalesAmplitude = false;
        SyntheticEmg emg(c);
        const double fresh = rms(generate(emg, 0.6, 5.0), 5000);
        generate(emg, 0.6, 40.0);
        const double tired = rms(generate(emg, 0.6, 5.0));
        QVERIFY(emg.spectralScale() < 0.85);
        QVERIFY2(std::abs(tired / fresh - 1.0) < 0.03, qPrintable(QString::number(tired / fresh)));
    }

    void testFatigueIsDeterministicFromTheSeed()
    {
        SyntheticEmgConfig c;
        c.muscleFatigue = true;
        c.seed = 5;
        SyntheticEmg a(c), b(c);
        QCOMPARE(generate(a, 0.7, 20.0), generate(b, 0.7, 20.0));
        QCOMPARE(a.spectralScale(), b.spectralScale());
        QVERIFY(a.spectralScale() < 0.95);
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
