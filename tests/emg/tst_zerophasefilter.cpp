// Zero-phase filtering (sosFiltFilt) against scipy.signal.sosfiltfilt golden
// vectors (1, 2 and 10 kHz; from just above the pad length to a million
// samples), SciPy's pad-length rule, and the analytic gain of a sine.

#include "GoldenData.h"
#include "core/emg/ButterworthDesign.h"
#include "core/emg/EmgMeasures.h"
#include "core/emg/ZeroPhaseFilter.h"

#include <QtTest>
#include <cmath>
#include <numbers>

using namespace sare::emg;

namespace {

std::vector<double> sine(double amplitude, double hz, double fs, std::size_t n)
{
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i)
        x[i] = amplitude * std::sin(2.0 * std::numbers::pi * hz * double(i) / fs);
    return x;
}

// Amplitude of a steady sine in the middle half (away from the ends' transients).
double middleAmplitude(const std::vector<double> &y)
{
    const std::span<const double> middle(y.data() + y.size() / 4, y.size() / 2);
    return std::sqrt(2.0) * rootMeanSquare(middle);
}

} // namespace

class TestZeroPhaseFilter : public QObject {
    Q_OBJECT

private slots:
    void testMatchesScipySosfiltfiltWithinOneNanoRms()
    {
        double worst = 0.0;
        QString worstCase;
        int checked = 0;
        for (const golden::FilterCase &c : golden::readFilterCases()) {
            if (c.op != QLatin1String("filtfilt"))
                continue;
            const std::vector<double> y = sosFiltFilt(golden::cascadeFromSpec(c.filter, c.fs), c.input());
            const double relative = golden::maxDifference(c.series.value(QStringLiteral("y")), y) /
                                    c.scalar(QStringLiteral("rms"));
            QVERIFY2(relative <= 1e-9, qPrintable(QStringLiteral("%1: %2 x RMS").arg(c.name).arg(relative)));
            if (relative > worst) {
                worst = relative;
                worstCase = c.name;
            }
            ++checked;
        }
        QVERIFY(checked >= 80);
        qInfo("%d cases; worst max|difference| vs SciPy: %.3g x RMS (%s)", checked, worst,
              qPrintable(worstCase));
    }

    void testPadLengthFollowsScipyRule()
    {
        // 3 * (2 * sections + 1 - min(#b2 == 0, #a2 == 0))
        QCOMPARE(
            sosfiltfiltPadLength(golden::cascadeFromSpec(QStringLiteral("butter:bandpass:4:50:400"), 1e4)),
            std::size_t(27));
        QCOMPARE(sosfiltfiltPadLength(golden::cascadeFromSpec(QStringLiteral("butter:lowpass:4:10"), 1e4)),
                 std::size_t(15));
        // Odd order: one section is first order in both numerator and denominator.
        QCOMPARE(sosfiltfiltPadLength(golden::cascadeFromSpec(QStringLiteral("butter:lowpass:1:30"), 1e3)),
                 std::size_t(6));
        QCOMPARE(sosfiltfiltPadLength(golden::cascadeFromSpec(QStringLiteral("butter:highpass:3:20"), 1e3)),
                 std::size_t(12));
    }

    void testRejectsInputNotLongerThanPadLength()
    {
        const SosCascade sos = golden::cascadeFromSpec(QStringLiteral("butter:bandpass:4:50:400"), 1e4);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sosFiltFilt(sos, std::vector<double>(27, 1.0)));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sosFiltFilt(sos, std::vector<double>{}));
        try {
            sosFiltFilt(sos, std::vector<double>(10, 1.0));
        } catch (const std::invalid_argument &e) {
            QVERIFY(QString::fromUtf8(e.what()).contains(QLatin1String("27")));
        }
        QCOMPARE(sosFiltFilt(sos, std::vector<double>(28, 1.0)).size(), std::size_t(28));
    }

    void testOddExtensionMirrorsAboutEndPoints()
    {
        const std::vector<double> x{1.0, 2.0, 4.0, 7.0};
        const std::vector<double> ext = oddExtension(x, 2);
        const std::vector<double> expected{-2.0, 0.0, 1.0, 2.0, 4.0, 7.0, 10.0, 12.0};
        QCOMPARE(ext, expected);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, oddExtension(x, 4));
    }

    void testSineGainIsOneAtCentreAndOneHalfAtEdgesAfterFiltfilt()
    {
        const double fs = 10000.0;
        const SosCascade sos = ButterworthDesign::design({4, FilterBand::BandPass, 50.0, 400.0, fs});
        const double t =
            std::sqrt(std::tan(std::numbers::pi * 50.0 / fs) * std::tan(std::numbers::pi * 400.0 / fs));
        const double centre = std::atan(t) * fs / std::numbers::pi;
        const std::size_t n = 40000; // 4 s: the 50 Hz transient has long died out in the middle
        QVERIFY(std::abs(middleAmplitude(sosFiltFilt(sos, sine(2.0, centre, fs, n))) - 2.0) < 2e-3);
        // Forward and backward: |H|^2, so the -3 dB edges come out at one half.
        QVERIFY(std::abs(middleAmplitude(sosFiltFilt(sos, sine(2.0, 50.0, fs, n))) - 1.0) < 2e-3);
        QVERIFY(std::abs(middleAmplitude(sosFiltFilt(sos, sine(2.0, 400.0, fs, n))) - 1.0) < 2e-3);
        QVERIFY(middleAmplitude(sosFiltFilt(sos, sine(2.0, 5.0, fs, n))) < 1e-4);
    }

    void testZeroPhaseKeepsPeakInPlace()
    {
        // A symmetric pulse stays symmetric about its centre: no phase delay.
        std::vector<double> x(3001, 0.0);
        for (int i = -200; i <= 200; ++i)
            x[std::size_t(1500 + i)] = std::exp(-double(i * i) / (2.0 * 60.0 * 60.0));
        const std::vector<double> y =
            sosFiltFilt(ButterworthDesign::design({4, FilterBand::LowPass, 20.0, 0.0, 1000.0}), x);
        const auto peak = std::max_element(y.begin(), y.end()) - y.begin();
        QCOMPARE(peak, 1500);
    }
};

QTEST_GUILESS_MAIN(TestZeroPhaseFilter)
#include "tst_zerophasefilter.moc"
