// The plain EMG pipeline (DESIGN §8) against the same steps in SciPy
// (sosfiltfilt -> abs -> sosfiltfilt, numpy.trapz, argmax), its measures on
// analytic signals, and its settings.

#include "GoldenData.h"
#include "core/emg/EmgMeasures.h"
#include "core/emg/EmgPipeline.h"

#include <QJsonObject>
#include <QtTest>
#include <cmath>
#include <numbers>

using namespace sare::emg;

class TestEmgPipeline : public QObject {
    Q_OBJECT

private slots:
    void testMatchesScipyPipelineGolden()
    {
        int checked = 0;
        for (const golden::FilterCase &c : golden::readFilterCases()) {
            if (c.op != QLatin1String("pipeline"))
                continue;
            EmgPipelineSettings settings; // the golden cases use the defaults: 50-400 Hz/4, 10 Hz/4
            const EmgChannelResult r = EmgPipeline(settings, c.fs).process(c.input());
            const double bpRms = c.scalar(QStringLiteral("rms_bandpassed"));
            const double envRms = c.scalar(QStringLiteral("rms_envelope"));
            const double bpDiff =
                golden::maxDifference(c.series.value(QStringLiteral("bandpassed")), r.bandpassed);
            const double envDiff =
                golden::maxDifference(c.series.value(QStringLiteral("envelope")), r.envelope);
            QVERIFY2(bpDiff <= 1e-9 * bpRms, qPrintable(c.name));
            QVERIFY2(envDiff <= 1e-9 * envRms, qPrintable(c.name));
            const double iemg = c.scalar(QStringLiteral("iemg"));
            QVERIFY2(std::abs(r.iemg - iemg) <= 1e-9 * iemg, qPrintable(c.name));
            QVERIFY(std::abs(r.peak.value - c.scalar(QStringLiteral("peak"))) <= 1e-9 * envRms);
            QCOMPARE(double(r.peak.index), c.scalar(QStringLiteral("peak"), 1));
            QCOMPARE(r.peak.timeS, double(r.peak.index) / c.fs);
            qInfo("%s: band-pass %.3g x RMS, envelope %.3g x RMS", qPrintable(c.name), bpDiff / bpRms,
                  envDiff / envRms);
            ++checked;
        }
        QCOMPARE(checked, 4);
    }

    void testIemgOfConstantIsValueTimesDuration()
    {
        const std::vector<double> constant(1001, 0.25);
        QCOMPARE(trapezoidIntegral(constant, 1000.0), 0.25 * 1.0); // 1000 intervals of 1 ms
        std::vector<double> ramp(11);
        for (std::size_t i = 0; i < ramp.size(); ++i)
            ramp[i] = double(i);
        QCOMPARE(trapezoidIntegral(ramp, 1.0), 50.0); // trapezoid is exact for a ramp
        QCOMPARE(trapezoidIntegral(std::vector<double>{3.0}, 1.0), 0.0);
    }

    void testPeakOfBurstIsAtBurstCentre()
    {
        // A 150 Hz burst under a Gaussian envelope centred at t = 3 s in a 6 s
        // recording: the linear envelope (mean |sine| = 2A/pi) peaks at the centre.
        const double fs = 2000.0;
        std::vector<double> x(12000);
        for (std::size_t i = 0; i < x.size(); ++i) {
            const double t = double(i) / fs;
            const double gate = std::exp(-(t - 3.0) * (t - 3.0) / (2.0 * 0.3 * 0.3));
            x[i] = 2.0 * gate * std::sin(2.0 * std::numbers::pi * 150.0 * t);
        }
        const EmgChannelResult r = EmgPipeline(EmgPipelineSettings{}, fs).process(x);
        QVERIFY2(std::abs(r.peak.timeS - 3.0) < 0.01, qPrintable(QString::number(r.peak.timeS)));
        QVERIFY(std::abs(r.peak.value - 4.0 / std::numbers::pi) < 0.02);
        QCOMPARE(r.peak.value, *std::max_element(r.envelope.begin(), r.envelope.end()));
        QVERIFY(r.envelope[std::size_t(0.5 * fs)] < 0.01 * r.peak.value);
    }

    void testRectifiedIsAbsoluteBandpassedAndMovingRmsOfSine()
    {
        const double fs = 10000.0;
        std::vector<double> x(30000);
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] = 3.0 * std::sin(2.0 * std::numbers::pi * 141.4 * double(i) / fs);
        EmgPipelineSettings settings;
        settings.movingRmsWindowMs = 200.0;
        const EmgChannelResult r = EmgPipeline(settings, fs).process(x);
        for (std::size_t i = 0; i < x.size(); ++i)
            QCOMPARE(r.rectified[i], std::abs(r.bandpassed[i]));
        QCOMPARE(r.movingRms.size(), x.size());
        // 141 Hz sits in the pass band: RMS 3/sqrt(2), envelope (mean |sine|) 2*3/pi.
        QVERIFY(std::abs(r.movingRms[15000] - 3.0 / std::sqrt(2.0)) < 0.01);
        QVERIFY(std::abs(r.envelope[15000] - 6.0 / std::numbers::pi) < 0.02);
    }

    void testMovingRmsOfConstantAndTruncatedEdges()
    {
        const std::vector<double> x(100, -2.0);
        const std::vector<double> rms = movingRms(x, 11);
        for (double v : rms)
            QVERIFY(std::abs(v - 2.0) < 1e-15);
        std::vector<double> step(20, 0.0);
        step[19] = 4.0;
        const std::vector<double> s = movingRms(step, 5);
        QCOMPARE(s[19], std::sqrt(16.0 / 3.0)); // window truncated to samples 17..19
        QCOMPARE(s[16], 0.0);
        QCOMPARE(s[17], std::sqrt(16.0 / 5.0));
    }

    void testSettingsValidateAndDescribeThemselves()
    {
        EmgPipelineSettings s;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, EmgPipeline(s, 600.0)); // 400 Hz >= Nyquist 300 Hz
        s.envelopeOrder = 12;
        try {
            EmgPipeline(s, 10000.0);
            QFAIL("order 12 accepted");
        } catch (const std::invalid_argument &e) {
            QVERIFY(QString::fromUtf8(e.what()).startsWith(QLatin1String("envelope low-pass filter")));
        }
        s = EmgPipelineSettings{};
        s.notchEnabled = true;
        s.notchHz = 60.0;
        const EmgPipeline p(s, 10000.0);
        QCOMPARE(p.bandPass().size(), std::size_t(5)); // 4 band-pass sections + the notch
        QVERIFY(s.describe().contains(QLatin1String("notch 60 Hz")));
        QVERIFY(s.describe().contains(QLatin1String("50-400 Hz, order 4")));
        QCOMPARE(s.toJson().value(QStringLiteral("envelope_lowpass_hz")).toDouble(), 10.0);
        QCOMPARE(s.movingRmsWindowSamples(10000.0), std::size_t(1001));
    }

    void testRejectsTooShortInput()
    {
        const EmgPipeline p(EmgPipelineSettings{}, 10000.0);
        QCOMPARE(p.minimumSamples(), std::size_t(28));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, p.process(std::vector<double>(27, 1.0)));
        QCOMPARE(p.process(std::vector<double>(28, 1.0)).envelope.size(), std::size_t(28));
    }
};

QTEST_GUILESS_MAIN(TestEmgPipeline)
#include "tst_emgpipeline.moc"
