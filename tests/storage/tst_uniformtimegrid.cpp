// UniformTimeGrid, the CSV reader's streaming check of its time column,
// against the stored-column check it replaced (every row tested), on clocks
// that pass and fail: rounded times, jitter, a gap, a slow drift that only the
// grid rule catches, a stopped clock, and random clocks in bulk.

#include "core/storage/UniformTimeGrid.h"

#include <QTest>

#include <cmath>
#include <optional>
#include <random>
#include <vector>

using sare::storage::UniformTimeGrid;

namespace {

// The rule as the reader applied it with the whole column in memory: the first row breaking it.
std::optional<std::size_t> firstBadRow(const std::vector<double> &t)
{
    const std::size_t n = t.size();
    const double step = (t.back() - t.front()) / double(n - 1);
    for (std::size_t i = 1; i < n; ++i) {
        const double drift = t[i] - (t.front() + double(i) * step);
        if (std::abs(t[i] - t[i - 1] - step) > 0.5 * step || std::abs(drift) > 0.5 * step)
            return i;
    }
    return std::nullopt;
}

bool rowBreaksTheRule(const std::vector<double> &t, std::size_t i)
{
    const double step = (t.back() - t.front()) / double(t.size() - 1);
    const bool badStep = i > 0 && std::abs(t[i] - t[i - 1] - step) > 0.5 * step;
    return badStep || std::abs(t[i] - (t.front() + double(i) * step)) > 0.5 * step;
}

UniformTimeGrid gridOf(const std::vector<double> &t)
{
    UniformTimeGrid g;
    for (double v : t)
        g.add(v);
    return g;
}

} // namespace

class TestUniformTimeGrid : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testRoundedTimesOfARealClockPass()
    {
        // 3 kHz written with 4 decimals: steps of 0.0003 and 0.0004.
        std::vector<double> t;
        for (int i = 0; i < 300000; ++i)
            t.push_back(std::round(i / 3000.0 * 1e4) / 1e4);
        const UniformTimeGrid g = gridOf(t);
        QVERIFY(!g.violation());
        QVERIFY(std::abs(1.0 / g.stepS() - 3000.0) < 0.01);
        QCOMPARE(g.first(), 0.0);
        QCOMPARE(g.count(), t.size());
    }

    void testOneJitteredRowIsNamed()
    {
        const std::vector<double> t{0, 0.001, 0.002, 0.0045, 0.005, 0.006};
        const auto v = gridOf(t).violation();
        QVERIFY(v);
        QCOMPARE(v->row, std::size_t(3));
        QCOMPARE(v->timeS, 0.0045);
        QCOMPARE(v->previousS, 0.002);
    }

    void testAGapIsNamedAtItsFirstRow()
    {
        std::vector<double> t;
        for (int i = 0; i < 2000; ++i)
            t.push_back(i < 1000 ? i * 0.01 : i * 0.01 + 5.0);
        const auto v = gridOf(t).violation();
        QVERIFY(v);
        QCOMPARE(v->row, std::size_t(1000));
        QVERIFY(rowBreaksTheRule(t, v->row));
    }

    void testASlowDriftOnlyTheGridRuleCatchesIsFound()
    {
        // Every step is within half a step of the mean; the times are not.
        std::vector<double> t;
        double now = 0.0;
        for (int i = 0; i < 10000; ++i) {
            t.push_back(now);
            now += i < 5000 ? 1.0 : 1.02;
        }
        QVERIFY(firstBadRow(t));
        const auto v = gridOf(t).violation();
        QVERIFY(v);
        QVERIFY(rowBreaksTheRule(t, v->row));
    }

    void testAClockThatStopsIsNotAGrid()
    {
        const UniformTimeGrid g = gridOf({1.0, 1.0, 1.0});
        QVERIFY(!(g.stepS() > 0));
    }

    void testAgreesWithTheStoredCheckOnRandomClocks()
    {
        // Random rates, jitter, glitches and drifts: the same verdict as the
        // stored check, and the row named breaks the rule.
        std::mt19937_64 rng(20261221);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        int failing = 0;
        for (int c = 0; c < 600; ++c) {
            const std::size_t n = 3 + std::size_t(unit(rng) * 3000);
            const double step = std::pow(10.0, -4.0 + 4.0 * unit(rng));
            const double jitter = unit(rng) < 0.5 ? 0.0 : step * 0.6 * unit(rng);
            const double drift = unit(rng) < 0.7 ? 0.0 : step * 0.01 * unit(rng);
            const std::size_t glitch = unit(rng) < 0.3 ? std::size_t(unit(rng) * double(n)) : n;
            std::vector<double> t;
            double clock = 100.0 * unit(rng);
            for (std::size_t i = 0; i < n; ++i) {
                t.push_back(clock + jitter * (unit(rng) - 0.5) + (i == glitch ? step * 0.8 : 0.0));
                clock += step + (i > n / 2 ? drift : 0.0);
            }
            const UniformTimeGrid g = gridOf(t);
            if (!(g.stepS() > 0))
                continue;
            const auto expected = firstBadRow(t);
            const auto got = g.violation();
            QCOMPARE(bool(got), bool(expected));
            if (got) {
                ++failing;
                QVERIFY2(rowBreaksTheRule(t, got->row), qPrintable(QString::number(c)));
                QCOMPARE(got->timeS, t[got->row]);
            }
        }
        QVERIFY2(failing > 60 && failing < 540, qPrintable(QString::number(failing))); // both verdicts tried
    }
};

QTEST_APPLESS_MAIN(TestUniformTimeGrid)
#include "tst_uniformtimegrid.moc"
