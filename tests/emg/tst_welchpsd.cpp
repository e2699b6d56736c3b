// core/emg/WelchPsd against scipy.signal.welch (tests/data/emg/welch_cases.txt,
// made by make_welch_golden.py with SciPy 1.10.1): every PSD bin, the segment
// count, the periodic Hann window; and the arguments it refuses.
#include "core/emg/WelchPsd.h"
#include "tests/emg/WelchGoldenData.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

using namespace sare::emg;

class TestWelchPsd : public QObject {
    Q_OBJECT

private slots:
    void matchesScipyEveryBin_data();
    void matchesScipyEveryBin();
    void periodicHannWindow();
    void oneSidedDoublingOddAndEven();
    void refusesBadArguments();
};

void TestWelchPsd::matchesScipyEveryBin_data()
{
    QTest::addColumn<int>("index");
    const auto cases = golden::readWelchCases();
    QVERIFY(cases.size() >= 8);
    for (std::size_t i = 0; i < cases.size(); ++i)
        QTest::newRow(cases[i].name.toUtf8().constData()) << int(i);
}

void TestWelchPsd::matchesScipyEveryBin()
{
    QFETCH(int, index);
    const golden::WelchCase c = golden::readWelchCases().at(std::size_t(index));
    QCOMPARE(c.settings.segmentLength(c.fs), c.nperseg);
    QCOMPARE(c.settings.overlapSamples(c.fs), c.noverlap);
    WelchPsd welch(c.nperseg, c.noverlap, c.fs);
    const PowerSpectrum psd = welch.compute(c.samples);
    QCOMPARE(psd.segments, c.segments);
    QCOMPARE(psd.density.size(), c.psd.size());
    // Relative to each bin, except that a bin carrying less than a millionth
    // of the largest is compared to that millionth: such bins (a sine's far
    // leakage, DC after the mean is removed) are FFT rounding on both sides.
    const double largest = *std::max_element(c.psd.begin(), c.psd.end());
    double worst = 0.0;
    for (std::size_t k = 0; k < c.psd.size(); ++k) {
        const double scale = std::max(std::fabs(c.psd[k]), 1e-6 * largest);
        worst = std::max(worst, std::fabs(psd.density[k] - c.psd[k]) / scale);
        if (std::fabs(psd.density[k] - c.psd[k]) > 1e-9 * scale)
            QFAIL(qPrintable(QStringLiteral("bin %1 (%2 Hz): %3, SciPy %4")
                                 .arg(k)
                                 .arg(psd.frequencyHz(k))
                                 .arg(psd.density[k], 0, 'g', 17)
                                 .arg(c.psd[k], 0, 'g', 17)));
    }
    qInfo("%s: worst bin error %.3g of the bin", qPrintable(c.name), worst);
}

void TestWelchPsd::periodicHannWindow()
{
    // get_window('hann', 8) (sym=False): 0, 0.1464..., 0.5, 0.8535..., 1, ... (never the symmetric 0 at the
    // end).
    WelchPsd welch(8, 4, 1000.0);
    const std::vector<double> &w = welch.window();
    QCOMPARE(w.size(), std::size_t(8));
    QCOMPARE(w[0], 0.0);
    QCOMPARE(w[4], 1.0);
    QVERIFY(std::fabs(w[2] - 0.5) < 1e-15);
    QVERIFY(std::fabs(w[7] - w[1]) < 1e-15);
    QVERIFY(w[7] > 0.1);
}

void TestWelchPsd::oneSidedDoublingOddAndEven()
{
    // Parseval on one segment: the full spectrum's sum |X_k|^2 is N sum (w (x - mean))^2, and the one-sided
    // density folds every bin but DC and (N even) Nyquist onto its mirror, so
    // sum_k P_k = N sum (w (x - mean))^2 / (fs sum w^2) for both parities, and a Nyquist-rate cosine (N even)
    // keeps its power in the last bin, undoubled.
    for (std::size_t n : {std::size_t(16), std::size_t(15), std::size_t(250), std::size_t(501)}) {
        std::vector<double> x(n);
        for (std::size_t i = 0; i < n; ++i)
            x[i] = 0.3 + std::sin(0.7 * double(i)) + 0.25 * std::cos(2.9 * double(i) + 0.4);
        const double fs = 1000.0;
        WelchPsd welch(n, n / 2, fs);
        const PowerSpectrum p = welch.compute(x);
        QCOMPARE(p.density.size(), n / 2 + 1);
        double mean = 0.0;
        for (double v : x)
            mean += v / double(n);
        double energy = 0.0, windowEnergy = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const double w = welch.window()[i];
            energy += (w * (x[i] - mean)) * (w * (x[i] - mean));
            windowEnergy += w * w;
        }
        double sum = 0.0;
        for (double v : p.density)
            sum += v;
        const double expected = double(n) * energy / (fs * windowEnergy);
        QVERIFY2(std::fabs(sum - expected) < 1e-12 * expected, qPrintable(QStringLiteral("N = %1").arg(n)));
    }
    std::vector<double> nyquist(16);
    for (std::size_t i = 0; i < nyquist.size(); ++i)
        nyquist[i] = (i % 2 == 0) ? 1.0 : -1.0;
    // |X_8|^2 = (sum w)^2 = 8^2; scale 1 / (fs sum w^2) = 1 / (16 x 6).
    QVERIFY(std::fabs(WelchPsd(16, 8, 16.0).compute(nyquist).density[8] - 64.0 / 96.0) < 1e-12);
}

void TestWelchPsd::refusesBadArguments()
{
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, WelchPsd(1, 0, 1000.0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, WelchPsd(100, 100, 1000.0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, WelchPsd(100, 50, 0.0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, WelchPsd(100, 50, std::nan("")));
    WelchPsd welch(100, 50, 1000.0);
    const std::vector<double> shortInput(99, 1.0);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, welch.compute(shortInput));
    QCOMPARE(welch.segmentsIn(99), std::size_t(0));
    QCOMPARE(welch.segmentsIn(100), std::size_t(1));
    QCOMPARE(welch.segmentsIn(149), std::size_t(1));
    QCOMPARE(welch.segmentsIn(150), std::size_t(2));
}

QTEST_GUILESS_MAIN(TestWelchPsd)
#include "tst_welchpsd.moc"
