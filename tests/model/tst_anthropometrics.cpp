#include "core/model/Anthropometrics.h"

#include <QTest>
#include <cmath>
#include <stdexcept>

using sare::model::Anthropometrics;
using sare::model::Segment;

class TestAnthropometrics : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testSegmentMassesSumToBodyMass()
    {
        const Anthropometrics a(67.3, 1.79);
        const double limbsKg = a.segment(Segment::UpperArm).massKg + a.segment(Segment::Forearm).massKg +
                               a.segment(Segment::Hand).massKg + a.segment(Segment::Thigh).massKg +
                               a.segment(Segment::Shank).massKg + a.segment(Segment::Foot).massKg;
        const double totalKg =
            a.segment(Segment::Head).massKg + a.segment(Segment::Trunk).massKg + 2.0 * limbsKg;
        QVERIFY(std::abs(totalKg - 67.3) < 1e-9);
    }
    void testTrunkPartsAddUpToTheTrunk()
    {
        const Anthropometrics a(73.0, 1.741); // de Leva's reference male
        const auto up = a.segment(Segment::UpperTrunk), mid = a.segment(Segment::MiddleTrunk),
                   low = a.segment(Segment::LowerTrunk), trunk = a.segment(Segment::Trunk);
        QVERIFY(std::abs(up.massKg + mid.massKg + low.massKg - trunk.massKg) < 1e-9);
        QVERIFY(std::abs(up.lengthM + mid.lengthM + low.lengthM - trunk.lengthM) < 1e-9);
        // Reference subject: the table's own lengths in metres.
        QVERIFY(std::abs(trunk.lengthM - 0.6033) < 1e-9);
        QVERIFY(std::abs(a.segment(Segment::Thigh).lengthM - 0.4222) < 1e-9);
    }
    void testScalesWithMassAndHeight()
    {
        const Anthropometrics small(60.0, 1.60), large(120.0, 1.92);
        const auto s = small.segment(Segment::MiddleTrunk), l = large.segment(Segment::MiddleTrunk);
        QVERIFY(std::abs(l.massKg / s.massKg - 2.0) < 1e-12);
        QVERIFY(std::abs(l.lengthM / s.lengthM - 1.2) < 1e-12);
        QVERIFY(std::abs(l.inertiaAboutComKgM2 / s.inertiaAboutComKgM2 - 2.0 * 1.44) < 1e-12);
        QVERIFY(std::abs(l.comFromProximalM / l.lengthM - 0.4502) < 1e-12);
    }
    void testTwoLinkBodyFollowsTheTable()
    {
        const double massKg = 67.3, heightM = 1.79, scale = heightM / 1.741;
        const Anthropometrics a(massKg, heightM);
        const auto body = a.twoLinkBody();
        // Pelvis = lower trunk; CoM 61.15 % from OMPH, so 38.85 % above the hip.
        QVERIFY(std::abs(body.pelvis.massKg - 0.1117 * massKg) < 1e-9);
        QVERIFY(std::abs(body.pelvis.lengthM - 0.1457 * scale) < 1e-9);
        QVERIFY(std::abs(body.pelvis.comFromProximalM - (1.0 - 0.6115) * 0.1457 * scale) < 1e-9);
        // Upper body = middle + upper trunk + head + two arms = 49.11 % of body mass.
        QVERIFY(std::abs(body.upperBody.massKg - 0.4911 * massKg) < 1e-9);
        QVERIFY(std::abs(body.armsMassKg - 2.0 * (0.0271 + 0.0162 + 0.0061) * massKg) < 1e-9);
        // Shoulder at the suprasternale level: OMPH -> SUPR = 215.5 + 170.7 mm (reference).
        QVERIFY(std::abs(body.upperBody.lengthM - 0.3862 * scale) < 1e-9);
        // Composite CoM by hand (reference mm, from OMPH): middle 118.52, upper 335.04, head 579.0, arms
        // 386.2.
        const double comRefMm = (16.33 * (215.5 * (1 - 0.4502)) + 15.96 * (457.6 - 242.1 * 0.5066) +
                                 6.94 * (457.6 + 242.9 * (1 - 0.5002)) + 9.88 * 386.2) /
                                49.11;
        QVERIFY(std::abs(body.upperBody.comFromProximalM - comRefMm / 1000.0 * scale) < 1e-9);
        QVERIFY(body.upperBody.inertiaAboutComKgM2 > 0.5 && body.upperBody.inertiaAboutComKgM2 < 5.0);
        QVERIFY(std::abs(body.armLengthM - (0.2817 + 0.2689 + 0.79 * 0.0862) * scale) < 1e-9);
    }
    void testRejectsImplausibleInputs()
    {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Anthropometrics(-5.0, 1.79));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Anthropometrics(67.0, 0.3));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Anthropometrics(std::nan(""), 1.79));
        try {
            Anthropometrics(400.0, 1.79);
            QFAIL("expected std::invalid_argument");
        } catch (const std::invalid_argument &e) {
            QVERIFY(QString::fromUtf8(e.what()).contains("body mass"));
        }
    }
};

QTEST_APPLESS_MAIN(TestAnthropometrics)
#include "tst_anthropometrics.moc"
