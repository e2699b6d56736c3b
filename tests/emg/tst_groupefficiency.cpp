#include "core/emg/GroupEfficiency.h"

#include <QTest>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace sare::emg;

namespace {
bool near(double a, double b, double tol = 1e-9)
{
    return std::fabs(a - b) < tol;
}

SubjectTrials subject(const QString &code, const SubjectNormalisation &n, TrialAmplitude unloadedAssisted,
                      TrialAmplitude unloadedUnassisted, TrialAmplitude loadedAssisted,
                      TrialAmplitude loadedUnassisted)
{
    return {code, n.compare(unloadedAssisted, unloadedUnassisted),
            n.compare(loadedAssisted, loadedUnassisted)};
}

std::vector<SubjectTrials> threeSubjects()
{
    // E (peak, unloaded) = 0.1, 0.2, 0.3; E (peak, loaded) = 0.4, 0.3, 0.5;
    // E (iEMG, unloaded) = 0.25, 0.4, 0.5; E (iEMG, loaded) = 0.25, 0.4, 0.5.
    const SubjectNormalisation none = SubjectNormalisation::none();
    const SubjectNormalisation mvc = SubjectNormalisation::mvc(2.0); // E is scale-free
    return {subject("S01", none, {0.9, 3}, {1, 4}, {1.2, 6}, {2, 8}),
            subject("S02", mvc, {0.8, 3}, {1, 5}, {1.4, 6}, {2, 10}),
            subject("S03", none, {0.7, 3}, {1, 6}, {1.0, 6}, {2, 12})};
}
} // namespace

class TestGroupEfficiency : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testMeanAndSdAcrossSubjects()
    {
        const auto subjects = threeSubjects();
        const GroupEfficiency g = groupEfficiency(subjects);
        QCOMPARE(g.perSubject.size(), std::size_t(3));
        QVERIFY(near(g.perSubject[1].unloaded.peak, 0.2));
        QVERIFY(near(g.peakUnloaded.efficiency.mean, 0.2));
        QVERIFY(near(*g.peakUnloaded.efficiency.sd, 0.1));
        QVERIFY(near(g.peakLoaded.efficiency.mean, 0.4));
        QVERIFY(near(*g.peakLoaded.efficiency.sd, 0.1));
        QVERIFY(near(g.iemgUnloaded.efficiency.mean, (0.25 + 0.4 + 0.5) / 3));
        QVERIFY(near(g.iemgLoaded.efficiency.mean, (0.25 + 0.4 + 0.5) / 3));
        // 95 % CI with t(0.975, 2) = 4.302652729749464
        QVERIFY(near(*g.peakLoaded.efficiency.ciHalfWidth, 4.302652729749464 * 0.1 / std::sqrt(3.0)));
    }
    void testPairedTestOfAssistedAgainstUnassisted()
    {
        const auto subjects = threeSubjects();
        const GroupEfficiency g = groupEfficiency(subjects);
        QVERIFY(g.peakUnloaded.tTest.has_value());
        // Peak unloaded, amplitudes on each subject's own scale (S02 divided by its MVC 2):
        // differences -0.1, -0.1, -0.3: mean -1/6, SD sqrt(1/75), t = -2.5 exactly;
        // df = 2: p = 1 - 2.5 / sqrt(2 + 6.25) = 0.12961...
        QVERIFY(near(g.peakUnloaded.tTest->meanDifference, -1.0 / 6.0));
        QVERIFY(near(g.peakUnloaded.tTest->t, -2.5));
        QVERIFY(near(g.peakUnloaded.tTest->pTwoSided, 1 - 2.5 / std::sqrt(8.25)));
        QCOMPARE(g.peakUnloaded.tTest->degreesOfFreedom, 2.0);
    }
    void testSingleSubjectHasNoSdOrTest()
    {
        const auto subjects = threeSubjects();
        const GroupEfficiency g = groupEfficiency(std::span<const SubjectTrials>(subjects.data(), 1));
        QVERIFY(near(g.peakLoaded.efficiency.mean, 0.4));
        QVERIFY(!g.peakLoaded.efficiency.sd.has_value());
        QVERIFY(!g.peakLoaded.tTest.has_value());
    }
    void testErrorNamesTheSubject()
    {
        auto subjects = threeSubjects();
        subjects.push_back(subject("S04", SubjectNormalisation::none(), {1, 1}, {0, 1}, {1, 1}, {1, 1}));
        try {
            groupEfficiency(subjects);
            QFAIL("expected std::invalid_argument");
        } catch (const std::invalid_argument &e) {
            QVERIFY(QString::fromUtf8(e.what()).contains("S04"));
        }
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, groupEfficiency(std::vector<SubjectTrials>{}));
    }
};

QTEST_APPLESS_MAIN(TestGroupEfficiency)
#include "tst_groupefficiency.moc"
