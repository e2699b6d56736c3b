#include "core/model/SpineCurvature.h"

#include <QTest>
#include <cmath>
#include <stdexcept>

using sare::model::SpineCurvature;
using sare::model::SpineCurvatureParameters;

class TestSpineCurvature : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testCurvatureIsStrainOverHeight()
    {
        const SpineCurvature spine;
        // κ = 0.20 / 0.060 m = 3.333 1/m.
        QVERIFY(std::abs(spine.curvaturePerM(20.0) - 10.0 / 3.0) < 1e-12);
        QCOMPARE(spine.curvaturePerM(0.0), 0.0);
    }
    void testTwentyPercentGivesAboutFiftySevenDegrees()
    {
        const SpineCurvature spine;
        // κ L = 3.333 1/m × 0.3 m = 1 rad = 57.30°; DESIGN: "≈ 57°", tolerance 0.5°.
        QVERIFY(std::abs(spine.lumbarFlexionRad(20.0) - 1.0) < 1e-12);
        QVERIFY(std::abs(spine.lumbarFlexionDeg(20.0) - 57.0) < 0.5);
    }
    void testUsesPerSubjectHeightAndLength()
    {
        const SpineCurvature spine(SpineCurvatureParameters{50.0, 250.0});
        QVERIFY(std::abs(spine.curvaturePerM(10.0) - 2.0) < 1e-12);
        QVERIFY(std::abs(spine.lumbarFlexionRad(10.0) - 0.5) < 1e-12);
    }
    void testFlexionInvertsToStrain()
    {
        const SpineCurvature spine;
        for (double strain : {0.0, 3.5, 12.0, 20.0})
            QVERIFY(std::abs(spine.strainPctForFlexionDeg(spine.lumbarFlexionDeg(strain)) - strain) < 1e-12);
    }
    void testRejectsNonPositiveGeometry()
    {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SpineCurvature(SpineCurvatureParameters{0.0, 300.0}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SpineCurvature(SpineCurvatureParameters{60.0, -1.0}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SpineCurvature().curvaturePerM(std::nan("")));
    }
};

QTEST_APPLESS_MAIN(TestSpineCurvature)
#include "tst_spinecurvature.moc"
