// core/emg/FatigueTrend: least-squares slopes with their t-based confidence
// intervals against values worked by hand (and numpy.polyfit /
// scipy.stats.linregress on the same points, quoted below), the quarter
// change, ordering, and the absences with their words.
#include "core/emg/FatigueTrend.h"

#include <QTest>

#include <cmath>
#include <stdexcept>

using namespace sare::emg;

class TestFatigueTrend : public QObject {
    Q_OBJECT

private slots:
    void exactLineHasZeroWidthInterval()
    {
        // MDF = 100 - 0.5 (lift - 1), lifts 1..8 at 5 s intervals from t = 2.5 s.
        std::vector<FatiguePoint> points;
        for (int k = 1; k <= 8; ++k)
            points.push_back({double(k), 2.5 + 5.0 * (k - 1), 100.0 - 0.5 * (k - 1), 120.0 - 0.25 * (k - 1)});
        const FatigueTrend t = fatigueTrendOf(points);
        QCOMPARE(t.lifts, std::size_t(8));
        QVERIFY(t.mdf.perLift && t.mdf.perSecond && t.mnf.perLift);
        QVERIFY(std::fabs(t.mdf.perLift->slope + 0.5) < 1e-12);
        QVERIFY(std::fabs(t.mdf.perSecond->slope + 0.1) < 1e-12);
        QVERIFY(std::fabs(t.mnf.perLift->slope + 0.25) < 1e-12);
        QVERIFY(std::fabs(*t.mdf.perLift->ciHigh - *t.mdf.perLift->ciLow) < 1e-9);
        // quarters of 2 lifts: (96.75 - 99.75) / 99.75
        QVERIFY(std::fabs(*t.mdf.quarterChangePct - (96.75 - 99.75) / 99.75 * 100.0) < 1e-12);
        QVERIFY(t.slopeAbsence().empty() && t.ciAbsence().empty() && t.quarterAbsence().empty());
    }

    void noisyLineMatchesLinregress()
    {
        // x = 1..6, y below; scipy.stats.linregress (SciPy 1.10.1): slope
        // -1.3314285714285716, stderr 0.14594752574849962; t(0.975, 4) = 2.7764451051977987.
        const double y[] = {60.1, 59.2, 56.8, 56.9, 54.3, 53.7};
        std::vector<FatiguePoint> points;
        for (int k = 0; k < 6; ++k)
            points.push_back({double(6 - k), 10.0 * (6 - k), y[5 - k], y[5 - k]}); // given in reverse
        const FatigueTrend t = fatigueTrendOf(points);
        const double half = 2.7764451051977987 * 0.14594752574849962;
        QVERIFY(std::fabs(t.mdf.perLift->slope + 1.3314285714285716) < 1e-12);
        QVERIFY(std::fabs(*t.mdf.perLift->ciLow - (-1.3314285714285716 - half)) < 1e-9);
        QVERIFY(std::fabs(*t.mdf.perLift->ciHigh - (-1.3314285714285716 + half)) < 1e-9);
        QVERIFY(std::fabs(t.mdf.perSecond->slope + 0.13314285714285716) < 1e-12);
        QVERIFY(*t.mdf.perLift->ciHigh < 0.0);
        // one lift per quarter: (53.7 - 60.1) / 60.1, in lift order despite the input order
        QVERIFY(std::fabs(*t.mdf.quarterChangePct - (53.7 - 60.1) / 60.1 * 100.0) < 1e-12);
    }

    void fewLiftsSayWhatIsMissing()
    {
        FatigueTrend t = fatigueTrendOf({{1, 1, 80, 90}});
        QVERIFY(!t.mdf.perLift && !t.mdf.quarterChangePct);
        QCOMPARE(QString::fromStdString(t.slopeAbsence()),
                 QStringLiteral("1 lift with spectral indices; a slope needs 2"));
        t = fatigueTrendOf({{1, 1, 80, 90}, {2, 6, 79, 88}});
        QVERIFY(t.mdf.perLift && !t.mdf.perLift->ciLow);
        QCOMPARE(QString::fromStdString(t.ciAbsence()),
                 QStringLiteral("2 lifts with spectral indices; a confidence interval needs 3"));
        t = fatigueTrendOf({{1, 1, 80, 90}, {2, 6, 79, 88}, {3, 11, 77, 86}});
        QVERIFY(t.mdf.perLift->ciLow && !t.mdf.quarterChangePct);
        QCOMPARE(QString::fromStdString(t.quarterAbsence()),
                 QStringLiteral("3 lifts with spectral indices; quarters need 4"));
        t = fatigueTrendOf({});
        QCOMPARE(t.lifts, std::size_t(0));
        QVERIFY(!t.slopeAbsence().empty());
    }

    void sameLiftNumberTwiceHasNoSlopeAgainstItButAgainstTime()
    {
        const FatigueTrend t = fatigueTrendOf({{3, 1, 80, 90}, {3, 6, 79, 88}});
        QVERIFY(!t.mdf.perLift);
        QVERIFY(t.mdf.perSecond);
    }

    void refusesBadValues()
    {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, fatigueTrendOf({{1, 1, std::nan(""), 90}}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, fatigueTrendOf({{1, 1, 80, 90}}, 1.0));
        const double x[] = {1, 2}, y[] = {1};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, fitLine(x, std::span<const double>(y, 1), 0.95));
    }
};

QTEST_APPLESS_MAIN(TestFatigueTrend)
#include "tst_fatiguetrend.moc"
