// core/emg/ComplexDft against a direct O(N^2) DFT in long double, for
// lengths kissfft takes directly and lengths with a large prime factor
// (Bluestein), and the lengths it refuses.
#include "core/emg/ComplexDft.h"

#include <QTest>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <vector>

using namespace sare::emg;

class TestComplexDft : public QObject {
    Q_OBJECT

private slots:
    void matchesDirectDft_data();
    void matchesDirectDft();
    void largestPrimeFactor();
    void refusesZeroLength();
};

void TestComplexDft::matchesDirectDft_data()
{
    QTest::addColumn<int>("length");
    QTest::addColumn<bool>("bluestein");
    for (const auto &[n, b] : std::vector<std::pair<int, bool>>{{1, false},
                                                                {2, false},
                                                                {7, false},
                                                                {13, false},
                                                                {17, true},
                                                                {167, true},
                                                                {201, true},
                                                                {250, false},
                                                                {501, true},
                                                                {2500, false},
                                                                {2503, true}})
        QTest::newRow(qPrintable(QString::number(n))) << n << b;
}

void TestComplexDft::matchesDirectDft()
{
    QFETCH(int, length);
    QFETCH(bool, bluestein);
    const std::size_t n = std::size_t(length);
    std::vector<std::complex<double>> z(n);
    for (std::size_t i = 0; i < n; ++i)
        z[i] = {std::sin(0.37 * double(i) + 0.1) + 0.2, std::cos(1.3 * double(i) * double(i) / double(n))};
    ComplexDft dft(n);
    QCOMPARE(dft.usesBluestein(), bluestein);
    std::vector<std::complex<double>> out(n);
    dft.forward(z.data(), out.data());
    long double norm = 0.0L;
    std::vector<std::complex<long double>> ref(n);
    for (std::size_t k = 0; k < n; ++k) {
        std::complex<long double> sum = 0.0L;
        for (std::size_t i = 0; i < n; ++i) {
            const long double angle =
                -2.0L * std::numbers::pi_v<long double> * (long double)((k * i) % n) / n;
            sum +=
                std::complex<long double>(z[i]) * std::complex<long double>(std::cos(angle), std::sin(angle));
        }
        ref[k] = sum;
        norm = std::max(norm, std::abs(sum));
    }
    double worst = 0.0;
    for (std::size_t k = 0; k < n; ++k)
        worst = std::max(worst, double(std::abs(std::complex<long double>(out[k]) - ref[k]) / norm));
    QVERIFY2(worst < 1e-13, qPrintable(QStringLiteral("worst error %1 of the largest bin").arg(worst)));
    // Reused: the second transform gives the same bits.
    std::vector<std::complex<double>> again(n);
    dft.forward(z.data(), again.data());
    QVERIFY(again == out);
}

void TestComplexDft::largestPrimeFactor()
{
    QCOMPARE(ComplexDft::largestPrimeFactor(1), std::size_t(1));
    QCOMPARE(ComplexDft::largestPrimeFactor(2500), std::size_t(5));
    QCOMPARE(ComplexDft::largestPrimeFactor(501), std::size_t(167));
    QCOMPARE(ComplexDft::largestPrimeFactor(2503), std::size_t(2503));
    QCOMPARE(ComplexDft::largestPrimeFactor(1024), std::size_t(2));
}

void TestComplexDft::refusesZeroLength()
{
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ComplexDft(0));
}

QTEST_GUILESS_MAIN(TestComplexDft)
#include "tst_complexdft.moc"
