#include "core/emg/AmplitudeNormalisation.h"
#include "core/emg/Efficiency.h"

#include <QTest>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace sare::emg;

namespace {
bool near(double a, double b, double tol = 1e-12)
{
    return std::fabs(a - b) < tol;
}
} // namespace

class TestEfficiency : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testEquationNineOnPlainValues()
    {
        QVERIFY(near(efficiency(0.68, 1.0), 0.32));
        QVERIFY(near(efficiency(3.0, 4.0), 0.25));
        QVERIFY(near(efficiency(5.0, 4.0), -0.25)); // more activity with the suit: negative E
        QCOMPARE(efficiency(0.0, 2.0), 1.0);
    }
    void testRejectsZeroOrNegativeUnassisted()
    {
        try {
            efficiency(1.0, 0.0, "peak (loaded)");
            QFAIL("expected std::invalid_argument");
        } catch (const std::invalid_argument &e) {
            const QString message = QString::fromUtf8(e.what());
            QVERIFY(message.contains("peak (loaded)"));
            QVERIFY(message.contains("unassisted"));
        }
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, efficiency(1.0, -2.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, efficiency(1.0, NAN));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, efficiency(-1.0, 2.0));
    }
    void testComparisonGivesBothMeasures()
    {
        const AssistComparison c = SubjectNormalisation::none().compare({0.6, 2.0}, {0.8, 2.5});
        const EfficiencyPair e = efficiencyOf(c, "loaded");
        QVERIFY(near(e.peak, 0.25));
        QVERIFY(near(e.iemg, 0.2));
    }
    void testComparisonNamesConditionWhenUnassistedIsZero()
    {
        const AssistComparison c = SubjectNormalisation::none().compare({0.6, 2.0}, {0.8, 0.0});
        try {
            efficiencyOf(c, "unloaded");
            QFAIL("expected std::invalid_argument");
        } catch (const std::invalid_argument &e) {
            QVERIFY(QString::fromUtf8(e.what()).contains("iEMG (unloaded)"));
        }
    }
    void testMvcScalesBothTrialsAndKeepsEfficiency()
    {
        const SubjectNormalisation mvc = SubjectNormalisation::mvc(0.4);
        const AssistComparison c = mvc.compare({0.2, 1.0}, {0.3, 1.6});
        QCOMPARE(c.method(), NormalisationMethod::Mvc);
        QCOMPARE(c.reference(), 0.4);
        QVERIFY(near(c.assisted().peak, 0.5));
        QVERIFY(near(c.unassisted().peak, 0.75));
        QVERIFY(near(c.unassisted().iemg, 4.0));
        const EfficiencyPair normalised = efficiencyOf(c);
        const EfficiencyPair raw = efficiencyOf(SubjectNormalisation::none().compare({0.2, 1.0}, {0.3, 1.6}));
        QVERIFY(near(normalised.peak, raw.peak));
        QVERIFY(near(normalised.iemg, raw.iemg));
        QVERIFY(near(normalised.peak, 1.0 / 3.0));
    }
    void testMvcNormalisesSamples()
    {
        const std::vector<double> x{0.1, 0.2, 0.4};
        const std::vector<double> y = SubjectNormalisation::mvc(0.4).apply(std::span<const double>(x));
        QCOMPARE(y.size(), std::size_t(3));
        QVERIFY(near(y[0], 0.25) && near(y[1], 0.5) && near(y[2], 1.0));
        QCOMPARE(SubjectNormalisation::none().apply(0.7), 0.7);
    }
    void testRejectsBadMvcReference()
    {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SubjectNormalisation::mvc(0.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SubjectNormalisation::mvc(-1.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SubjectNormalisation::mvc(INFINITY));
    }
    void testSubjectEfficiencyLoadedAndUnloaded()
    {
        const SubjectNormalisation n = SubjectNormalisation::mvc(2.0);
        const SubjectEfficiency s =
            subjectEfficiency(n.compare({0.9, 3.0}, {1.0, 4.0}), n.compare({1.2, 6.0}, {2.0, 8.0}));
        QVERIFY(near(s.unloaded.peak, 0.1));
        QVERIFY(near(s.unloaded.iemg, 0.25));
        QVERIFY(near(s.loaded.peak, 0.4));
        QVERIFY(near(s.loaded.iemg, 0.25));
    }
    void testSubjectEfficiencyRejectsMixedReferences()
    {
        const AssistComparison unloaded = SubjectNormalisation::mvc(2.0).compare({0.9, 3.0}, {1.0, 4.0});
        const AssistComparison loaded = SubjectNormalisation::mvc(3.0).compare({1.2, 6.0}, {2.0, 8.0});
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, subjectEfficiency(unloaded, loaded));
        const AssistComparison raw = SubjectNormalisation::none().compare({1.2, 6.0}, {2.0, 8.0});
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, subjectEfficiency(unloaded, raw));
    }
};

QTEST_APPLESS_MAIN(TestEfficiency)
#include "tst_efficiency.moc"
