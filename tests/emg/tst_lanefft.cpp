// core/emg/LaneFft: every lane's spectrum against the DFT summed directly in
// long double, for lengths of 2s, 3s and 5s (each radix alone and mixed, the
// Welch windows at 1, 2 and 10 kHz), on 2 and 4 lanes; the two widths give
// the same bits; other lengths and widths are refused.
#include "core/emg/LaneFft.h"

#include <QTest>

#include <cmath>
#include <complex>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

using namespace sare::emg;

namespace {

double noise(std::uint64_t &s)
{
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(s >> 11) * 0x1.0p-53 - 0.5;
}

std::vector<std::complex<long double>> directDft(const std::vector<std::complex<double>> &z)
{
    const std::size_t n = z.size();
    std::vector<std::complex<long double>> out(n);
    for (std::size_t k = 0; k < n; ++k) {
        std::complex<long double> sum = 0;
        for (std::size_t j = 0; j < n; ++j) {
            const long double a = -2.0L * std::numbers::pi_v<long double> * (long double)((k * j) % n) / n;
            sum += std::complex<long double>(z[j].real(), z[j].imag()) *
                   std::complex<long double>(cosl(a), sinl(a));
        }
        out[k] = sum;
    }
    return out;
}

} // namespace

class TestLaneFft : public QObject {
    Q_OBJECT

private slots:
    void matchesTheDirectDft_data()
    {
        QTest::addColumn<int>("length");
        QTest::addColumn<int>("width");
        for (int n : {2, 3, 4, 5, 6, 8, 9, 12, 15, 16, 25, 30, 60, 125, 250, 500, 2500})
            for (int w : {2, 4})
                QTest::addRow("N=%d, %d lanes", n, w) << n << w;
    }

    void matchesTheDirectDft()
    {
        QFETCH(int, length);
        QFETCH(int, width);
        const std::size_t n = std::size_t(length), w = std::size_t(width);
        LaneFft fft(n, w);
        QCOMPARE(fft.width(), w);
        std::uint64_t seed = 17 + n;
        std::vector<std::vector<std::complex<double>>> in(w, std::vector<std::complex<double>>(n));
        for (std::size_t lane = 0; lane < w; ++lane)
            for (std::size_t i = 0; i < n; ++i) {
                in[lane][i] = {noise(seed), noise(seed)};
                fft.re()[i * w + lane] = in[lane][i].real();
                fft.im()[i * w + lane] = in[lane][i].imag();
            }
        fft.forward();
        for (std::size_t lane = 0; lane < w; ++lane) {
            const auto expected = directDft(in[lane]);
            long double worst = 0, scale = 0;
            for (std::size_t k = 0; k < n; ++k) {
                const std::complex<long double> got(fft.re()[k * w + lane], fft.im()[k * w + lane]);
                worst = std::max(worst, std::abs(got - expected[k]));
                scale = std::max(scale, std::abs(expected[k]));
            }
            QVERIFY2(worst <= 1e-14L * scale, qPrintable(QString::number(double(worst / scale))));
        }
    }

    void widthsGiveTheSameBits()
    {
        const std::size_t n = 2500;
        LaneFft two(n, 2), four(n, 4);
        std::uint64_t seed = 5;
        std::vector<double> re(4 * n), im(4 * n);
        for (double &v : re)
            v = noise(seed);
        for (double &v : im)
            v = noise(seed);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t lane = 0; lane < 4; ++lane) {
                four.re()[i * 4 + lane] = re[lane * n + i];
                four.im()[i * 4 + lane] = im[lane * n + i];
            }
        four.forward();
        for (std::size_t half = 0; half < 2; ++half) {
            for (std::size_t i = 0; i < n; ++i)
                for (std::size_t lane = 0; lane < 2; ++lane) {
                    two.re()[i * 2 + lane] = re[(2 * half + lane) * n + i];
                    two.im()[i * 2 + lane] = im[(2 * half + lane) * n + i];
                }
            two.forward();
            for (std::size_t k = 0; k < n; ++k)
                for (std::size_t lane = 0; lane < 2; ++lane) {
                    QCOMPARE(two.re()[k * 2 + lane], four.re()[k * 4 + 2 * half + lane]);
                    QCOMPARE(two.im()[k * 2 + lane], four.im()[k * 4 + 2 * half + lane]);
                }
        }
    }

    void refusesOtherLengthsAndWidths()
    {
        QVERIFY(!LaneFft::supports(0) && !LaneFft::supports(1) && !LaneFft::supports(7) &&
                !LaneFft::supports(501) && LaneFft::supports(2500));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, LaneFft(501));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, LaneFft(2500, 3));
        QVERIFY(LaneFft::bestWidth() == 2 || LaneFft::bestWidth() == 4);
    }
};

QTEST_APPLESS_MAIN(TestLaneFft)
#include "tst_lanefft.moc"
