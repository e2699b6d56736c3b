// Cascade filtering (sosFilter) and SciPy's steady-state initial conditions
// (sosStepState = scipy.signal.sosfilt_zi) against golden vectors and by hand.

#include "GoldenData.h"
#include "core/emg/EmgMeasures.h"
#include "core/emg/SosFilter.h"

#include <QtTest>
#include <cmath>

using namespace sare::emg;

class TestSosFilter : public QObject {
    Q_OBJECT

private slots:
    void testStepStateMatchesScipySosfiltZi()
    {
        const QStringList lines = golden::readLines(QStringLiteral("sosfilt_zi.csv"));
        int rows = 0;
        for (qsizetype i = 1; i < lines.size(); ++i) {
            const QStringList f = lines[i].split(QLatin1Char(','));
            const SosState zi = sosStepState(golden::cascadeFromSpec(f[0], golden::toDouble(f[1])));
            const std::size_t s = f[2].toULongLong();
            for (int k = 0; k < 2; ++k) {
                const double expected = golden::toDouble(f[3 + k]);
                QVERIFY2(std::abs(zi[s][std::size_t(k)] - expected) <=
                             1e-12 * std::max(1.0, std::abs(expected)),
                         qPrintable(lines[i]));
            }
            ++rows;
        }
        QVERIFY(rows >= 30);
    }

    void testFilterWithInitialStateMatchesScipySosfilt()
    {
        int checked = 0;
        for (const golden::FilterCase &c : golden::readFilterCases()) {
            if (c.op != QLatin1String("sosfilt"))
                continue;
            const SosCascade sos = golden::cascadeFromSpec(c.filter, c.fs);
            const std::vector<double> x = c.input();
            SosState state = sosStepState(sos);
            for (auto &z : state)
                z = {z[0] * x[0], z[1] * x[0]};
            const std::vector<double> y = sosFilter(sos, x, state);
            const double tolerance = 1e-9 * c.scalar(QStringLiteral("rms"));
            QVERIFY2(golden::maxDifference(c.series.value(QStringLiteral("y")), y) <= tolerance,
                     qPrintable(c.name));
            const QStringList zf = c.scalars.value(QStringLiteral("final_state"));
            QCOMPARE(std::size_t(zf.size()), 2 * sos.size());
            for (std::size_t s = 0; s < sos.size(); ++s) {
                for (std::size_t k = 0; k < 2; ++k)
                    QVERIFY(std::abs(state[s][k] - golden::toDouble(zf[qsizetype(2 * s + k)])) <= tolerance);
            }
            ++checked;
        }
        QCOMPARE(checked, 3);
    }

    void testStepStateGivesConstantOutputForConstantInput()
    {
        // Started in the steady state of a step of height c, the cascade outputs c * H(1) at once.
        const SosCascade sos = golden::cascadeFromSpec(QStringLiteral("butter:lowpass:5:40"), 1000.0);
        SosState state = sosStepState(sos);
        const double c = 3.25;
        for (auto &z : state)
            z = {z[0] * c, z[1] * c};
        const std::vector<double> y = sosFilter(sos, std::vector<double>(200, c), state);
        for (double v : y)
            QVERIFY(std::abs(v - c) < 1e-12);
    }

    void testSingleSectionFollowsItsDifferenceEquation()
    {
        const Biquad s{0.5, 0.25, -0.125, 1.0, -0.5, 0.25};
        const std::vector<double> x{1.0, 2.0, -1.0, 0.5, 0.0, 3.0};
        const std::vector<double> y = sosFilter({s}, x);
        std::vector<double> expected(x.size());
        for (std::size_t n = 0; n < x.size(); ++n) {
            auto at = [](const std::vector<double> &v, std::size_t n, std::size_t back) {
                return n >= back ? v[n - back] : 0.0;
            };
            expected[n] = s.b0 * x[n] + s.b1 * at(x, n, 1) + s.b2 * at(x, n, 2) - s.a1 * at(expected, n, 1) -
                          s.a2 * at(expected, n, 2);
        }
        for (std::size_t n = 0; n < x.size(); ++n)
            QVERIFY(std::abs(y[n] - expected[n]) < 1e-15);
    }

    void testRejectsUnnormalisedSectionAndWrongStateSize()
    {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 sosFilter({Biquad{1, 0, 0, 2.0, 0, 0}}, std::vector<double>{1.0}));
        SosState wrong(3, {0.0, 0.0});
        const SosCascade sos = golden::cascadeFromSpec(QStringLiteral("butter:lowpass:4:10"), 1000.0);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sosFilter(sos, std::vector<double>{1.0, 2.0}, wrong));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sosFilter({}, std::vector<double>{1.0}));
    }
};

QTEST_GUILESS_MAIN(TestSosFilter)
#include "tst_sosfilter.moc"
