#include "core/model/SksSensorModel.h"

#include <QTest>
#include <cmath>
#include <numbers>
#include <stdexcept>

using sare::model::SksParameters;
using sare::model::SksSensorModel;

namespace {
double deg(double rad)
{
    return rad * 180.0 / std::numbers::pi;
}
} // namespace

class TestSksSensorModel : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testUprightPressureIs300Kpa()
    {
        const SksSensorModel sks;
        QVERIFY(std::abs(sks.pressureKpa(0.0) - 300.0) < 1e-9);
        QVERIFY(std::abs(sks.pathLengthRatio(0.0) - 1.0) < 1e-15);
    }
    void testPressureAtTwentyPercentIs210Kpa()
    {
        const SksSensorModel sks;
        // Paper: 300 kPa dropping by 90 kPa at 20 %; tolerance 0.05 kPa.
        const double p = sks.pressureKpa(20.0);
        QVERIFY2(std::abs(p - 210.0) < 0.05, qPrintable(QString::number(p, 'f', 4)));
    }
    void testAverageSensitivityIs4Point5KpaPerPercent()
    {
        const SksSensorModel sks;
        const double s = sks.averageSensitivityKpaPerPct(0.0, 20.0);
        QVERIFY2(std::abs(s - 4.50) < 0.005, qPrintable(QString::number(s, 'f', 5)));
    }
    void testUnstretchedGeometryIsTheTangentConstruction()
    {
        const SksSensorModel sks;
        const SksParameters &p = sks.parameters();
        const auto geo = sks.geometryAt(0.0);
        const double halfCentre = 0.5 * std::hypot(p.d1Mm, p.d2Mm);
        QCOMPARE(geo.loopRadiusMm, p.loopRadiusMm);
        QCOMPARE(geo.deltaDMm, 0.0);
        QVERIFY(std::abs(geo.inclinationDeg - deg(std::atan2(p.d1Mm, p.d2Mm))) < 1e-12);
        QVERIFY(std::abs(geo.departureDeg - deg(std::acos(p.loopRadiusMm / halfCentre))) < 1e-12);
        QVERIFY(std::abs(geo.tangentMm -
                         std::sqrt(halfCentre * halfCentre - p.loopRadiusMm * p.loopRadiusMm)) < 1e-12);
        // eq. 7 denominator: π g_i (180 - φ_d - φ_c - φ_i)/180 + tangent + 2 g_i π φ_c/180.
        const double arcMm = std::numbers::pi * p.loopRadiusMm *
                             (180.0 - geo.departureDeg - p.knotAngleDeg - geo.inclinationDeg) / 180.0;
        QVERIFY(std::abs(geo.arcMm - arcMm) < 1e-12);
        QVERIFY(std::abs(geo.knotMm - 2.0 * p.loopRadiusMm * std::numbers::pi * p.knotAngleDeg / 180.0) <
                1e-12);
    }
    void testStretchedGeometrySatisfiesEquationsFourAndFive()
    {
        const SksSensorModel sks;
        const SksParameters &p = sks.parameters();
        const double strain = 0.15;
        const auto geo = sks.geometryAt(15.0);
        // eq. 4
        const double dd =
            strain * (2.0 * p.loopRadiusMm * std::cos(p.knotAngleDeg * std::numbers::pi / 180.0) + p.d2Mm);
        QVERIFY(std::abs(geo.deltaDMm - dd) < 1e-12);
        // eq. 5 evaluated with the model's g_p gives back Δd.
        const double s = (p.d1Mm * p.d1Mm + p.d2Mm * p.d2Mm) / 4.0;
        const double eq5 =
            2.0 * std::sqrt((1.0 + strain) * (1.0 + strain) * (s - p.loopRadiusMm * p.loopRadiusMm) - s +
                            geo.loopRadiusMm * geo.loopRadiusMm);
        QVERIFY(std::abs(eq5 - geo.deltaDMm) < 1e-9);
        // Stretched angles use d_2 + Δd and g_p.
        QVERIFY(std::abs(geo.inclinationDeg - deg(std::atan2(p.d1Mm, p.d2Mm + dd))) < 1e-12);
    }
    void testPureBarlowUndershootsThePaperDrop()
    {
        // Exponent 1 (geometry + Barlow alone) stops near 261 kPa at 20 %, which is why the
        // default carries a calibrated exponent (documented in SksSensorModel.cpp).
        SksParameters p = SksParameters::paperDefaults();
        p.pressureExponent = 1.0;
        const SksSensorModel pure(p);
        QVERIFY(std::abs(pure.pressureKpa(20.0) - 300.0 / pure.pathLengthRatio(20.0)) < 1e-9);
        QVERIFY(pure.pressureKpa(20.0) > 255.0 && pure.pressureKpa(20.0) < 265.0);
    }
    void testPressureFallsMonotonicallyOverTheRange()
    {
        const SksSensorModel sks;
        double last = sks.pressureKpa(0.0);
        for (double e = 0.25; e <= 25.0; e += 0.25) {
            const double p = sks.pressureKpa(e);
            QVERIFY(p < last);
            last = p;
        }
    }
    void testLocalSensitivityIsTheDerivative()
    {
        const SksSensorModel sks;
        for (double e : {0.0, 5.0, 10.0, 20.0, 25.0}) {
            const double s = sks.sensitivityKpaPerPct(e);
            QVERIFY(s > 3.0 && s < 6.0);
        }
        const double numeric = (sks.pressureKpa(9.5) - sks.pressureKpa(10.5)) / 1.0;
        QVERIFY(std::abs(sks.sensitivityKpaPerPct(10.0) - numeric) < 0.01);
    }
    void testInverseRecoversStrain()
    {
        const SksSensorModel sks;
        for (double e : {0.0, 0.5, 7.0, 14.2, 20.0, 25.0})
            QVERIFY(std::abs(sks.strainPct(sks.pressureKpa(e)) - e) < 1e-8);
        QVERIFY(std::abs(sks.strainPct(210.0) - 20.0) < 0.02);
    }
    void testRejectsStrainBeyondRange()
    {
        const SksSensorModel sks;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sks.pressureKpa(25.5));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sks.pressureKpa(-0.1));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sks.pressureKpa(std::nan("")));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sks.strainPct(301.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sks.strainPct(150.0));
        try {
            sks.pressureKpa(30.0);
            QFAIL("expected std::invalid_argument");
        } catch (const std::invalid_argument &e) {
            QVERIFY(QString::fromUtf8(e.what()).contains("outside the model's range"));
        }
    }
    void testRejectsGeometryWithoutTangent()
    {
        SksParameters p = SksParameters::paperDefaults();
        p.d1Mm = 2.0;
        p.d2Mm = 2.0; // centres 2.8 mm apart, loops of radius 4 mm overlap
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SksSensorModel{p});
    }
};

QTEST_APPLESS_MAIN(TestSksSensorModel)
#include "tst_sksensormodel.moc"
