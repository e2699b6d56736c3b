#include "core/emg/SampleStatistics.h"

#include <QTest>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

using namespace sare::emg;

class TestSampleStatistics : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testMeanSdAndCiOfOneToFour()
    {
        const std::vector<double> v{1, 2, 3, 4};
        const SampleSummary s = summarise(v);
        QCOMPARE(s.n, std::size_t(4));
        QCOMPARE(s.mean, 2.5);
        QVERIFY(s.sd.has_value());
        // sqrt(5/3), SD with n - 1
        QVERIFY(std::fabs(*s.sd - 1.2909944487358056) < 1e-12);
        // t(0.975, 3) = 3.182446305 (tables); half width = t * SD / sqrt(4)
        const double half = 3.182446305284263 * 1.2909944487358056 / 2.0;
        QVERIFY(std::fabs(*s.ciHalfWidth - half) < 1e-9);
        QVERIFY(std::fabs(*s.ciLow - (2.5 - half)) < 1e-9);
        QVERIFY(std::fabs(*s.ciHigh - (2.5 + half)) < 1e-9);
    }
    void testCriticalValuesMatchTables()
    {
        QVERIFY(std::fabs(studentTCritical(0.95, 3) - 3.182446305284263) < 1e-9);
        QVERIFY(std::fabs(studentTCritical(0.95, 1) - 12.706204736174705) < 1e-9);
        // df = 2: the CDF F(t) = 1/2 + t / (2 sqrt(2 + t^2)) must be 0.975 at the critical value.
        const double t2 = studentTCritical(0.95, 2);
        QVERIFY(std::fabs(0.5 + t2 / (2 * std::sqrt(2 + t2 * t2)) - 0.975) < 1e-12);
    }
    void testSingleValueHasNoSdOrCi()
    {
        const std::vector<double> v{0.3};
        const SampleSummary s = summarise(v);
        QCOMPARE(s.n, std::size_t(1));
        QCOMPARE(s.mean, 0.3);
        QVERIFY(!s.sd.has_value());
        QVERIFY(!s.ciHalfWidth.has_value());
        QVERIFY(!s.ciLow.has_value());
        QVERIFY(!s.ciHigh.has_value());
    }
    void testRejectsEmptyAndNonFinite()
    {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, summarise(std::vector<double>{}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, summarise(std::vector<double>{1, NAN, 2}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, summarise(std::vector<double>{1, 2}, 1.0));
    }
    void testPairedTTestWithTwoDegreesOfFreedom()
    {
        // d = {1, 2, 3}: mean 2, SD 1, t = 2 / (1 / sqrt 3) = 2 sqrt 3.
        // df = 2: two-sided p = 1 - |t| / sqrt(2 + t^2) = 1 - 2 sqrt3 / sqrt 14.
        const std::vector<double> a{5, 7, 9}, b{4, 5, 6};
        const PairedTTest r = pairedTTest(a, b);
        QCOMPARE(r.n, std::size_t(3));
        QCOMPARE(r.meanDifference, 2.0);
        QVERIFY(std::fabs(r.sdDifference - 1.0) < 1e-12);
        QCOMPARE(r.degreesOfFreedom, 2.0);
        QVERIFY(std::fabs(r.t - 2 * std::sqrt(3.0)) < 1e-12);
        QVERIFY(std::fabs(r.pTwoSided - 0.07417990022744858) < 1e-12);
    }
    void testPairedTTestWithThreeDegreesOfFreedom()
    {
        // d = {2, 1, 3, 1}: mean 1.75, SD sqrt(2.75 / 3), t = 3.6556307750696546.
        // df = 3: F(t) = 1/2 + (x / (1 + x^2) + atan x) / pi with x = t / sqrt 3.
        const std::vector<double> a{10, 12, 14, 11}, b{8, 11, 11, 10};
        const PairedTTest r = pairedTTest(a, b);
        QVERIFY(std::fabs(r.t - 3.6556307750696546) < 1e-12);
        const double x = r.t / std::sqrt(3.0);
        const double p = 2 * (1 - (0.5 + (x / (1 + x * x) + std::atan(x)) / std::numbers::pi));
        QVERIFY(std::fabs(r.pTwoSided - p) < 1e-12);
        QVERIFY(std::fabs(r.pTwoSided - 0.03535284700251751) < 1e-12);
        // Swapping the samples flips t, keeps p.
        const PairedTTest swapped = pairedTTest(b, a);
        QVERIFY(std::fabs(swapped.t + r.t) < 1e-12);
        QVERIFY(std::fabs(swapped.pTwoSided - r.pTwoSided) < 1e-15);
    }
    void testPairedTTestWithConstantDifferences()
    {
        const std::vector<double> a{3, 4, 5}, b{2, 3, 4};
        const PairedTTest r = pairedTTest(a, b);
        QVERIFY(std::isinf(r.t) && r.t > 0);
        QCOMPARE(r.pTwoSided, 0.0);
        const PairedTTest same = pairedTTest(a, a);
        QVERIFY(std::isnan(same.t));
        QVERIFY(std::isnan(same.pTwoSided));
    }
    void testPairedTTestRejectsTooFewOrUnequalPairs()
    {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 pairedTTest(std::vector<double>{1}, std::vector<double>{2}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 pairedTTest(std::vector<double>{1, 2, 3}, std::vector<double>{2, 3}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 pairedTTest(std::vector<double>{1, INFINITY}, std::vector<double>{2, 3}));
    }
};

QTEST_APPLESS_MAIN(TestSampleStatistics)
#include "tst_samplestatistics.moc"
