#include "core/model/MsamModel.h"

#include <QTest>
#include <cmath>
#include <numbers>
#include <stdexcept>

using sare::model::MsamModel;
using sare::model::MsamParameters;

class TestMsamModel : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testTotalForceAtTwentyPercentIsFiftyNewtons()
    {
        const MsamModel msam;
        // DESIGN §4: 50 N at x = 60 mm (eq. 2, five muscles); tolerance 0.01 N.
        QVERIFY(std::abs(msam.forceTotalN(60.0) - 50.0) < 0.01);
        QVERIFY(std::abs(msam.forcePerMuscleN(60.0) - 10.0) < 0.002);
    }
    void testForceSplitsIntoTubeAndCoilTerms()
    {
        const MsamModel msam;
        // eq. 2 by hand at x = 30 mm: αEA_t (1 - 1/1.1) + 0.126 N/mm... in N/m × m.
        const MsamParameters &p = msam.parameters();
        const double expected =
            p.preStretch * p.youngsModulusMpa * p.tubeAreaMm2 * (1.0 - 1.0 / 1.1) + 126.0 * 0.030;
        QVERIFY(std::abs(msam.forcePerMuscleN(30.0) - expected) < 1e-12);
        QCOMPARE(msam.forcePerMuscleN(0.0), 0.0);
    }
    void testInternalPressureRoundsToPaperFigure()
    {
        const MsamModel msam;
        // Paper: 3.81 MPa (three figures): |P - 3.81| < 0.005 MPa.
        const double p = msam.internalPressureMpa(60.0);
        QVERIFY2(std::abs(p - 3.81) < 0.005, qPrintable(QString::number(p, 'f', 6)));
    }
    void testThrustForFiveSyringesIsPaperFigure()
    {
        const MsamModel msam;
        QCOMPARE(msam.totalPistonAreaMm2(), 5 * 55.4);
        // Paper: 1055.2 N (five figures): tolerance 0.05 N. (3.81 MPa × 277 mm² would give
        // 1055.4 N: the paper rounded the pressure, not the thrust.)
        const double thrust = msam.actuatorThrustN(msam.internalPressureMpa(60.0));
        QVERIFY2(std::abs(thrust - 1055.2) < 0.05, qPrintable(QString::number(thrust, 'f', 4)));
        QCOMPARE(msam.actuatorThrustN(1.0), 277.0);
    }
    void testTwoMillilitresGiveThirtySixPointOneMmStroke()
    {
        const MsamModel msam;
        QVERIFY(std::abs(msam.volumeMlForStrain(0.20) - 2.0) < 1e-12);
        QVERIFY(std::abs(msam.totalVolumeMlForStrain(0.20) - 10.0) < 1e-12);
        // 2000 mm³ / 55.4 mm² = 36.10 mm; paper 36.1 mm, tolerance 0.05 mm.
        QVERIFY(std::abs(msam.strokeMmForVolume(2.0) - 36.1) < 0.05);
        QVERIFY(std::abs(msam.strokeMmForStrain(0.20) - 36.1) < 0.05);
    }
    void testTwentyPercentStrainIs360MmLong()
    {
        const MsamModel msam;
        QCOMPARE(msam.parameters().initialLengthMm + msam.elongationMmForStrain(0.20), 360.0);
        QCOMPARE(msam.strainForElongationMm(60.0), 0.20);
    }
    void testDerivedTubeIsAPhysicalAnnulus()
    {
        const MsamParameters p;
        // A_t = π/4 (d_o² - d_i²) must leave a real, positive inner diameter.
        const double innerSq =
            p.tubeOuterDiameterMm * p.tubeOuterDiameterMm - 4.0 * p.tubeAreaMm2 / std::numbers::pi;
        QVERIFY(innerSq > 0.0);
        const double innerMm = std::sqrt(innerSq);
        QVERIFY(innerMm > 0.5 && innerMm < p.tubeOuterDiameterMm);
    }
    void testForceAndPressureGrowWithElongation()
    {
        const MsamModel msam;
        double lastF = -1.0, lastP = -1.0;
        for (double x = 0.0; x <= msam.maxElongationMm(); x += 4.0) {
            const double f = msam.forceTotalN(x), p = msam.internalPressureMpa(x);
            QVERIFY(f > lastF);
            QVERIFY(p > lastP);
            lastF = f;
            lastP = p;
        }
    }
    void testStrokeAndStrainRoundTrip()
    {
        const MsamModel msam;
        for (double strain : {0.0, 0.05, 0.2, 0.24})
            QVERIFY(std::abs(msam.strainForStrokeMm(msam.strokeMmForStrain(strain)) - strain) < 1e-12);
    }
    void testRejectsElongationOutsideRange()
    {
        const MsamModel msam;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, msam.forcePerMuscleN(-0.1));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, msam.forcePerMuscleN(72.1));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, msam.internalPressureMpa(std::nan("")));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, msam.volumeMlForStrain(0.3));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, msam.strainForStrokeMm(-1.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, msam.actuatorThrustN(-1.0));
        try {
            msam.forceTotalN(100.0);
            QFAIL("expected std::invalid_argument");
        } catch (const std::invalid_argument &e) {
            QVERIFY(QString::fromUtf8(e.what()).contains("elongation"));
        }
    }
    void testRejectsTubeWithoutPressureArea()
    {
        MsamParameters p;
        p.tubeOuterDiameterMm = 3.0; // π/4 × 9 = 7.07 mm² < α A_t
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MsamModel{p});
        MsamParameters q;
        q.muscleCount = 0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MsamModel{q});
    }
};

QTEST_APPLESS_MAIN(TestMsamModel)
#include "tst_msammodel.moc"
