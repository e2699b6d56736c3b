// Butterworth and notch design against scipy.signal.butter / iirnotch
// (tests/data/emg/butter_sos.csv), the analytic response of the band-pass,
// and the errors for requests that cannot be designed.

#include "GoldenData.h"
#include "core/emg/ButterworthDesign.h"

#include <QtTest>
#include <cmath>
#include <complex>
#include <numbers>

using namespace sare::emg;

namespace {

// |H(e^{j 2 pi f / fs})| of the cascade.
double gainAt(const SosCascade &sos, double hz, double fs)
{
    const std::complex<double> z1 = std::polar(1.0, -2.0 * std::numbers::pi * hz / fs); // z^-1
    std::complex<double> h = 1.0;
    for (const Biquad &s : sos)
        h *= (s.b0 + s.b1 * z1 + s.b2 * z1 * z1) / (s.a0 + s.a1 * z1 + s.a2 * z1 * z1);
    return std::abs(h);
}

struct Row {
    QString band;
    int order;
    double low, high, fs;
    int section;
    double c[6];
};

std::vector<Row> readTable()
{
    std::vector<Row> rows;
    const QStringList lines = golden::readLines(QStringLiteral("butter_sos.csv"));
    for (qsizetype i = 1; i < lines.size(); ++i) { // line 0: the header
        const QStringList f = lines[i].split(QLatin1Char(','));
        Row r{f[1],
              f[0].toInt(),
              golden::toDouble(f[2]),
              golden::toDouble(f[3]),
              golden::toDouble(f[4]),
              f[5].toInt(),
              {}};
        for (int k = 0; k < 6; ++k)
            r.c[k] = golden::toDouble(f[6 + k]);
        rows.push_back(r);
    }
    return rows;
}

// Worst coefficient difference of a section, relative to the largest |b| (numerator)
// or |a| (denominator) of that section: b of the first section carries the gain, which
// can be 1e-12 small, so an absolute tolerance would test nothing there.
double sectionDifference(const Biquad &s, const double *expected)
{
    const double actual[6] = {s.b0, s.b1, s.b2, s.a0, s.a1, s.a2};
    double worst = 0.0;
    for (int half = 0; half < 2; ++half) {
        double scale = 0.0;
        for (int k = 0; k < 3; ++k)
            scale = std::max(scale, std::abs(expected[3 * half + k]));
        for (int k = 0; k < 3; ++k)
            worst = std::max(worst, std::abs(actual[3 * half + k] - expected[3 * half + k]) / scale);
    }
    return worst;
}

} // namespace

class TestButterworthDesign : public QObject {
    Q_OBJECT

private slots:
    void testCoefficientsMatchScipyButterGrid()
    {
        const std::vector<Row> rows = readTable();
        double worst = 0.0;
        int designs = 0;
        for (std::size_t i = 0; i < rows.size();) {
            const Row &first = rows[i];
            if (first.band == QLatin1String("notch")) {
                ++i;
                continue;
            }
            const ButterworthSpec spec{first.order, filterBandFromName(first.band), first.low, first.high,
                                       first.fs};
            const SosCascade sos = ButterworthDesign::design(spec);
            std::size_t sections = 0;
            while (i + sections < rows.size() && rows[i + sections].section == int(sections) &&
                   rows[i + sections].band == first.band && rows[i + sections].order == first.order &&
                   rows[i + sections].low == first.low && rows[i + sections].high == first.high &&
                   rows[i + sections].fs == first.fs)
                ++sections;
            const QString what = QStringLiteral("order %1 %2 %3/%4 Hz fs %5")
                                     .arg(first.order)
                                     .arg(first.band)
                                     .arg(first.low)
                                     .arg(first.high)
                                     .arg(first.fs);
            QVERIFY2(sos.size() == sections, qPrintable(what + QStringLiteral(": section count")));
            for (std::size_t s = 0; s < sections; ++s) {
                const double d = sectionDifference(sos[s], rows[i + s].c);
                worst = std::max(worst, d);
                QVERIFY2(
                    d <= 1e-12,
                    qPrintable(what + QStringLiteral(": section %1 differs by %2 (relative)").arg(s).arg(d)));
            }
            i += sections;
            ++designs;
        }
        QVERIFY(designs >= 400);
        qInfo("%d designs; worst relative coefficient difference vs SciPy: %.3g", designs, worst);
    }

    void testNotchMatchesScipyIirnotch()
    {
        int notches = 0;
        for (const Row &r : readTable()) {
            if (r.band != QLatin1String("notch"))
                continue;
            const Biquad b = NotchDesign::design(NotchSpec{r.low, r.high, r.fs});
            QVERIFY2(sectionDifference(b, r.c) <= 1e-12,
                     qPrintable(QStringLiteral("notch %1 Hz").arg(r.low)));
            ++notches;
        }
        QCOMPARE(notches, 12);
    }

    void testBandPassGainIsOneAtCentreAndHalfPowerAtEdges()
    {
        for (double fs : {1000.0, 2000.0, 10000.0}) {
            const SosCascade sos = ButterworthDesign::design({4, FilterBand::BandPass, 50.0, 400.0, fs});
            // Prewarped design: -3 dB exactly at the edges; unit gain where
            // tan(pi f/fs) is the geometric mean of the edges' tangents.
            const double t =
                std::sqrt(std::tan(std::numbers::pi * 50.0 / fs) * std::tan(std::numbers::pi * 400.0 / fs));
            const double centre = std::atan(t) * fs / std::numbers::pi;
            QVERIFY(std::abs(gainAt(sos, centre, fs) - 1.0) < 1e-12);
            QVERIFY(std::abs(gainAt(sos, 50.0, fs) - std::sqrt(0.5)) < 1e-12);
            QVERIFY(std::abs(gainAt(sos, 400.0, fs) - std::sqrt(0.5)) < 1e-12);
            QVERIFY(gainAt(sos, 5.0, fs) < 1e-3);
        }
    }

    void testLowPassAndNotchResponses()
    {
        const SosCascade lp = ButterworthDesign::design({4, FilterBand::LowPass, 10.0, 0.0, 10000.0});
        QVERIFY(std::abs(gainAt(lp, 0.0, 10000.0) - 1.0) < 1e-12);
        QVERIFY(std::abs(gainAt(lp, 10.0, 10000.0) - std::sqrt(0.5)) < 1e-9);
        const Biquad notch = NotchDesign::design({50.0, 30.0, 10000.0});
        QVERIFY(gainAt({notch}, 50.0, 10000.0) < 1e-9);
        QVERIFY(std::abs(gainAt({notch}, 0.0, 10000.0) - 1.0) < 1e-12);
    }

    void testRejectsOrderOutsideOneToTen()
    {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 ButterworthDesign::design({0, FilterBand::LowPass, 10.0, 0.0, 1000.0}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 ButterworthDesign::design({11, FilterBand::BandPass, 10.0, 20.0, 1000.0}));
        try {
            ButterworthDesign::design({11, FilterBand::BandPass, 10.0, 20.0, 1000.0});
        } catch (const std::invalid_argument &e) {
            QVERIFY(QString::fromUtf8(e.what()).contains(QLatin1String("order 11")));
        }
    }

    void testRejectsCutoffAtOrAboveNyquist()
    {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 ButterworthDesign::design({4, FilterBand::LowPass, 500.0, 0.0, 1000.0}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 ButterworthDesign::design({4, FilterBand::BandPass, 50.0, 600.0, 1000.0}));
        try {
            ButterworthDesign::design({4, FilterBand::BandPass, 50.0, 400.0, 500.0});
            QFAIL("400 Hz at fs 500 Hz was accepted");
        } catch (const std::invalid_argument &e) {
            QVERIFY(QString::fromUtf8(e.what()).contains(QLatin1String("Nyquist")));
        }
    }

    void testRejectsNonPositiveCutoffAndLowNotBelowHigh()
    {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 ButterworthDesign::design({2, FilterBand::HighPass, 0.0, 0.0, 1000.0}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 ButterworthDesign::design({2, FilterBand::BandStop, -5.0, 50.0, 1000.0}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 ButterworthDesign::design({2, FilterBand::BandPass, 100.0, 100.0, 1000.0}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 ButterworthDesign::design({2, FilterBand::BandPass, 200.0, 100.0, 1000.0}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 ButterworthDesign::design({2, FilterBand::LowPass, 10.0, 0.0, 0.0}));
    }

    void testRejectsNotchOutsideBandOrWithoutPositiveQ()
    {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, NotchDesign::design({600.0, 30.0, 1000.0}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, NotchDesign::design({0.0, 30.0, 1000.0}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, NotchDesign::design({50.0, 0.0, 1000.0}));
    }

    void testBandNamesRoundTrip()
    {
        for (FilterBand b :
             {FilterBand::LowPass, FilterBand::HighPass, FilterBand::BandPass, FilterBand::BandStop})
            QCOMPARE(filterBandFromName(filterBandName(b)), b);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, filterBandFromName(QStringLiteral("comb")));
    }
};

QTEST_GUILESS_MAIN(TestButterworthDesign)
#include "tst_butterworthdesign.moc"
