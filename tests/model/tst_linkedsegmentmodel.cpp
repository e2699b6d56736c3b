#include "core/model/Anthropometrics.h"
#include "core/model/LinkedSegmentModel.h"

#include <Eigen/Dense>
#include <QTest>
#include <cmath>
#include <numbers>
#include <stdexcept>

using sare::model::Anthropometrics;
using sare::model::JointState;
using sare::model::LiftLoads;
using sare::model::LinkedSegmentModel;
using sare::model::LinkedSegmentOptions;
using sare::model::TwoLinkBody;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TwoLinkBody paperSubject()
{
    return Anthropometrics(67.3, 1.79).twoLinkBody();
}

} // namespace

class TestLinkedSegmentModel : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testMassMatrixIsSymmetricPositiveDefinite()
    {
        const LinkedSegmentModel model(paperSubject());
        for (double q2 : {-0.5, 0.0, 0.7, 1.5}) {
            const Eigen::Matrix2d m = model.massMatrix({0.4, q2}, 5.0);
            QCOMPARE(m(0, 1), m(1, 0));
            QVERIFY(m(0, 0) > 0.0 && m.determinant() > 0.0);
        }
    }
    void testMassMatrixDerivativeMinusTwoCoriolisIsSkew()
    {
        const LinkedSegmentModel model(paperSubject());
        const Eigen::Vector2d q(0.6, 0.3), qd(1.2, -0.8);
        const double h = 1e-6;
        const Eigen::Matrix2d mDot =
            (model.massMatrix(q + h * qd, 5.0) - model.massMatrix(q - h * qd, 5.0)) / (2 * h);
        const Eigen::Matrix2d n = mDot - 2.0 * model.coriolisMatrix(q, qd, 5.0);
        QVERIFY((n + n.transpose()).norm() < 1e-6);
    }
    void testGravityIsTheGradientOfPotentialEnergy()
    {
        const LinkedSegmentModel model(paperSubject());
        const Eigen::Vector2d q(0.8, 0.2);
        const double h = 1e-6;
        for (int i = 0; i < 2; ++i) {
            Eigen::Vector2d dq = Eigen::Vector2d::Zero();
            dq(i) = h;
            const double numeric =
                (model.potentialEnergyJ(q + dq, 5.0) - model.potentialEnergyJ(q - dq, 5.0)) / (2 * h);
            QVERIFY(std::abs(model.gravityVector(q, 5.0)(i) - numeric) < 1e-5);
        }
    }
    void testHandJacobianMatchesFiniteDifference()
    {
        const LinkedSegmentModel model(paperSubject());
        const Eigen::Vector2d q(0.7, 0.4);
        const double h = 1e-6;
        for (int i = 0; i < 2; ++i) {
            Eigen::Vector2d dq = Eigen::Vector2d::Zero();
            dq(i) = h;
            const Eigen::Vector2d numeric =
                (model.handPositionM(q + dq) - model.handPositionM(q - dq)) / (2 * h);
            QVERIFY((model.handJacobian(q).col(i) - numeric).norm() < 1e-8);
        }
        QCOMPARE(LinkedSegmentModel::assistJacobian(), Eigen::RowVector2d(0.0, 1.0));
    }
    void testStaticHorizontalTrunkTorqueByHand()
    {
        const TwoLinkBody b = paperSubject();
        const LinkedSegmentModel model(b);
        const double g = 9.81, loadKg = 5.0;
        // Hips flexed 90°, lumbar straight: the whole upper body is a horizontal cantilever.
        const Eigen::Vector2d tau = model.inverseDynamics({90.0 * kDeg, 0.0}, Eigen::Vector2d::Zero(),
                                                          Eigen::Vector2d::Zero(), {loadKg, 0.0});
        const double lumbar =
            b.upperBody.massKg * g * b.upperBody.comFromProximalM + loadKg * g * b.upperBody.lengthM;
        const double hip = b.pelvis.massKg * g * b.pelvis.comFromProximalM +
                           b.upperBody.massKg * g * (b.pelvis.lengthM + b.upperBody.comFromProximalM) +
                           loadKg * g * (b.pelvis.lengthM + b.upperBody.lengthM);
        QVERIFY2(std::abs(tau(1) - lumbar) < 1e-9, qPrintable(QString("%1 vs %2").arg(tau(1)).arg(lumbar)));
        QVERIFY(std::abs(tau(0) - hip) < 1e-9);
        QVERIFY(tau(1) > 0.0); // extension demanded
        QVERIFY(std::abs(model.handPositionM({90.0 * kDeg, 0.0}).x() -
                         (b.pelvis.lengthM + b.upperBody.lengthM)) < 1e-12);
    }
    void testAssistLowersLumbarTorqueByForceTimesArm()
    {
        LinkedSegmentOptions options;
        options.assistMomentArmM = 0.075;
        const LinkedSegmentModel model(paperSubject(), options);
        const Eigen::Vector2d q(45.0 * kDeg, 10.0 * kDeg), qd(0.3, -0.2), qdd(1.0, 0.5);
        const Eigen::Vector2d without = model.inverseDynamics(q, qd, qdd, {5.0, 0.0});
        const Eigen::Vector2d with = model.inverseDynamics(q, qd, qdd, {5.0, 50.0});
        QVERIFY(std::abs((without(1) - with(1)) - 50.0 * 0.075) < 1e-12);
        QVERIFY(std::abs(without(0) - with(0)) < 1e-12); // J₂ = [0 1]: the hip does not see it
        QCOMPARE(model.assistTorqueNm(50.0), 50.0 * 0.075);
    }
    void testLesForceReproducesThePapersFigure()
    {
        // Paper (ref [22], DESIGN §4): 242 N of LES force at 45° hip flexion; the LES share
        // of the extensor moment is derived from it, so this pins the derivation.
        const LinkedSegmentModel model(paperSubject());
        const Eigen::Vector2d q(45.0 * kDeg, 0.0);
        const Eigen::Vector2d tau =
            model.inverseDynamics(q, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), {0.0, 0.0});
        QVERIFY2(std::abs(model.lesForceN(tau(1)) - 242.0) < 0.5,
                 qPrintable(QString::number(model.lesForceN(tau(1)))));
        QCOMPARE(model.lesForceN(tau(1)), 0.2001 * tau(1) / 0.06);
        // the 5 kg load raises it
        const Eigen::Vector2d loaded =
            model.inverseDynamics(q, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), {5.0, 0.0});
        QVERIFY(model.lesForceN(loaded(1)) > 242.0 + 10.0);
        QCOMPARE(model.lesForceN(-10.0), 0.0); // flexor moment: the LES does not push
    }
    void testAssistForceComesOffTheLesOneForOne()
    {
        // The MSAM lies over the LES: with equal arms, 50 N of assist is 50 N less LES force.
        const LinkedSegmentModel model(paperSubject());
        const Eigen::Vector2d q(60.0 * kDeg, 30.0 * kDeg);
        const Eigen::Vector2d without =
            model.inverseDynamics(q, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), {5.0, 0.0});
        const Eigen::Vector2d with =
            model.inverseDynamics(q, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), {5.0, 50.0});
        QVERIFY(std::abs(model.lesForceN(without(1)) - model.lesForceN(with(1), 50.0) - 50.0) < 1e-9);
        // more assist than the LES carries leaves it slack, never negative
        QCOMPARE(model.lesForceN(with(1), 5000.0), 0.0);
    }
    void testRejectsLesShareAboveOne()
    {
        LinkedSegmentOptions options;
        options.lesShareOfExtensorMoment = 1.5;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, LinkedSegmentModel(paperSubject(), options));
    }
    void testForwardDynamicsInvertsInverseDynamics()
    {
        LinkedSegmentOptions options;
        options.jointDampingNmsPerRad = {2.0, 3.0};
        const LinkedSegmentModel model(paperSubject(), options);
        const Eigen::Vector2d q(0.9, 0.3), qd(-0.4, 0.6), tau(80.0, 40.0);
        const LiftLoads loads{5.0, 30.0};
        const Eigen::Vector2d qdd = model.forwardDynamics(q, qd, tau, loads);
        QVERIFY((model.inverseDynamics(q, qd, qdd, loads) - tau).norm() < 1e-9);
    }
    void testEnergyIsConservedWithoutTorqueOrDamping()
    {
        const LinkedSegmentModel model(paperSubject());
        const LiftLoads loads{5.0, 0.0};
        // Unpowered, the body is a free double pendulum about the hip. A swing about the
        // hanging configuration: 10 s at 1 kHz, relative drift < 1e-6.
        JointState s;
        s.q = {std::numbers::pi - 0.6, 0.4};
        const double e0 = model.totalEnergyJ(s, loads.handLoadKg);
        double worst = 0.0, swing = 0.0;
        for (int i = 0; i < 10000; ++i) {
            s = model.stepRk4(s, Eigen::Vector2d::Zero(), loads, 1e-3);
            worst = std::max(worst, std::abs(model.totalEnergyJ(s, loads.handLoadKg) - e0));
            swing = std::max(swing, std::abs(s.q(0) - (std::numbers::pi - 0.6)));
        }
        qInfo("swing: E0 = %.4f J, worst drift %.3e J (relative %.3e)", e0, worst, worst / std::abs(e0));
        QVERIFY(swing > 0.5); // it really moved
        QVERIFY(worst / std::abs(e0) < 1e-6);
    }
    void testEnergyIsNearlyConservedInAFallFromUpright()
    {
        // Falling from near upright the light pelvis lets the trunk whip round at ~70 rad/s,
        // far beyond any lift; RK4 at 1 kHz still holds energy to about 1e-5.
        const LinkedSegmentModel model(paperSubject());
        JointState s;
        s.q = {0.3, 0.2};
        const double e0 = model.totalEnergyJ(s, 5.0);
        double worst = 0.0;
        for (int i = 0; i < 10000; ++i) {
            s = model.stepRk4(s, Eigen::Vector2d::Zero(), {5.0, 0.0}, 1e-3);
            worst = std::max(worst, std::abs(model.totalEnergyJ(s, 5.0) - e0));
        }
        qInfo("fall: E0 = %.4f J, relative drift %.3e", e0, worst / std::abs(e0));
        QVERIFY(worst / std::abs(e0) < 5e-5);
    }
    void testDampingDissipatesEnergy()
    {
        LinkedSegmentOptions options;
        options.jointDampingNmsPerRad = {5.0, 5.0};
        const LinkedSegmentModel model(paperSubject(), options);
        JointState s;
        s.q = {0.3, 0.2};
        const double e0 = model.totalEnergyJ(s);
        for (int i = 0; i < 2000; ++i)
            s = model.stepRk4(s, Eigen::Vector2d::Zero(), {}, 1e-3);
        QVERIFY(model.totalEnergyJ(s) < e0 - 1.0);
    }
    void testInverseDynamicsOfSimulatedTrajectoryReturnsAppliedTorques()
    {
        LinkedSegmentOptions options;
        options.jointDampingNmsPerRad = {1.5, 2.5};
        const LinkedSegmentModel model(paperSubject(), options);
        const LiftLoads loads{5.0, 40.0};
        const double dt = 1e-3;
        // A stoop lift driven by a PD law around a reference posture: gravity compensation
        // at the reference plus stiffness and damping, computed at each step start and held.
        JointState s;
        double worst = 0.0, maxFlexion = 0.0;
        for (int k = 0; k < 4000; ++k) {
            const double phase = 1.0 - std::cos(2.0 * k * dt);
            const Eigen::Vector2d reference(0.6 * phase, 0.15 * phase);
            const Eigen::Vector2d tau =
                model.inverseDynamics(reference, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), loads) +
                400.0 * (s.q - reference) + 60.0 * s.qd;
            const JointState next = model.stepRk4(s, tau, loads, dt);
            // θ̈ over the step from the integrated velocities; inverse dynamics at the midpoint.
            const Eigen::Vector2d qdd = (next.qd - s.qd) / dt;
            const Eigen::Vector2d qMid = 0.5 * (s.q + next.q), qdMid = 0.5 * (s.qd + next.qd);
            worst =
                std::max(worst, (model.inverseDynamics(qMid, qdMid, qdd, loads) - tau).cwiseAbs().maxCoeff());
            maxFlexion = std::max(maxFlexion, next.q(0));
            s = next;
        }
        qInfo("worst torque error %.3e N·m, hip flexion reached %.2f rad", worst, maxFlexion);
        QVERIFY(maxFlexion > 1.0);
        QVERIFY(worst < 1e-3);
    }
    void testRejectsBadInputs()
    {
        TwoLinkBody b = paperSubject();
        b.pelvis.massKg = 0.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, LinkedSegmentModel{b});
        const LinkedSegmentModel model(paperSubject());
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, model.stepRk4({}, Eigen::Vector2d::Zero(), {}, 0.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, model.massMatrix({0.0, 0.0}, -1.0));
    }
};

QTEST_APPLESS_MAIN(TestLinkedSegmentModel)
#include "tst_linkedsegmentmodel.moc"
