// MuscleFatigueModel: reproduces its sources' protocol, recovers at rest, monotone in
// activation, bounded, exact whatever the step.
#include "devices/sim/MuscleFatigueModel.h"

#include <QtTest>
#include <cmath>
#include <stdexcept>
#include <vector>

using sare::sim::MuscleFatigueModel;
using sare::sim::MuscleFatigueParameters;

namespace {
// Least-squares slope of equally spaced samples (spacing dtS).
double slopeOf(const std::vector<double> &y, double dtS)
{
    const double n = double(y.size());
    double st = 0, sy = 0, stt = 0, sty = 0;
    for (std::size_t i = 0; i < y.size(); ++i) {
        const double t = double(i) * dtS;
        st += t;
        sy += y[i];
        stt += t * t;
        sty += t * y[i];
    }
    return (n * sty - st * sy) / (n * stt - st * st);
}

void hold(MuscleFatigueModel &m, double activation, double seconds, double dtS = 1e-3)
{
    for (int i = 0; i < int(std::lround(seconds / dtS)); ++i)
        m.advance(activation, dtS);
}
} // namespace

class TestMuscleFatigueModel : public QObject {
    Q_OBJECT
private slots:
    void testSimulatedSourceProtocolGivesTheSourceSlopeAndHalfTime()
    {
        // Run the sources' test step by step (Elfving et al. 2000, 2002: 45 s at 80 % MVC, then
        // rest) and measure as they did: the regression slope, then the recovery half-time.
        MuscleFatigueModel m;
        std::vector<double> during;
        for (int i = 0; i <= 450; ++i) {
            during.push_back(m.conductionVelocityRatio());
            hold(m, 0.8, 0.1);
        }
        const double slope = slopeOf(during, 0.1);
        QVERIFY2(std::abs(slope + 0.0044) < 0.0044 * 0.01, qPrintable(QString::number(slope)));

        const double deficit = 1.0 - m.conductionVelocityRatio();
        double restS = 0.0;
        while (1.0 - m.conductionVelocityRatio() > deficit / 2.0) {
            hold(m, 0.0, 0.01);
            restS += 0.01;
        }
        QVERIFY2(std::abs(restS - 35.0) < 0.05, qPrintable(QString::number(restS)));
    }

    void testDeclineRateIsDerivedNotSlopeOverActivation()
    {
        // Recovery acts during the contraction too, so k must exceed the naive slope / activation.
        MuscleFatigueModel m;
        QVERIFY(m.declinePerS() > 0.0044 / 0.8);
        QCOMPARE(
            MuscleFatigueModel::sustainedSlopePerS(m.declinePerS(), m.recoveryTimeConstantS(), 0.8, 45.0) +
                1.0,
            -0.0044 + 1.0);
    }

    void testRecoversTowardsFreshAtRest()
    {
        MuscleFatigueModel m;
        hold(m, 0.6, 60.0);
        const double tired = m.conductionVelocityRatio();
        QVERIFY(tired < 0.9);
        double previous = tired;
        for (int i = 0; i < 600; ++i) {
            hold(m, 0.0, 1.0);
            QVERIFY(m.conductionVelocityRatio() > previous);
            previous = m.conductionVelocityRatio();
        }
        QVERIFY2(1.0 - m.conductionVelocityRatio() < 1e-3 * (1.0 - tired),
                 qPrintable(QString::number(m.conductionVelocityRatio())));
        m.reset();
        QCOMPARE(m.conductionVelocityRatio(), 1.0);
    }

    void testMoreActivationMoreDecline()
    {
        double previous = 1.0;
        for (double a : {0.0, 0.05, 0.1, 0.2, 0.4, 0.6, 0.8, 1.0}) {
            MuscleFatigueModel m;
            hold(m, a, 30.0);
            if (a == 0.0)
                QCOMPARE(m.conductionVelocityRatio(), 1.0);
            else
                QVERIFY2(m.conductionVelocityRatio() < previous, qPrintable(QString::number(a)));
            previous = m.conductionVelocityRatio();
        }
    }

    void testBoundedAtSustainedMaximumAndClampsActivation()
    {
        MuscleFatigueModel m;
        const double floor = m.minimumRatio();
        QVERIFY(floor > 0.5 && floor < 0.8);
        for (int i = 0; i < 3600; ++i) {
            m.advance(2.0, 1.0); // clamped to 1
            QVERIFY(m.conductionVelocityRatio() >= floor);
            QVERIFY(m.conductionVelocityRatio() <= 1.0);
        }
        QVERIFY(std::abs(m.conductionVelocityRatio() - floor) < 1e-9);
        MuscleFatigueModel rested;
        rested.advance(-1.0, 100.0);
        QCOMPARE(rested.conductionVelocityRatio(), 1.0);
    }

    void testStepIsExactWhateverItsLength()
    {
        MuscleFatigueModel coarse, fine;
        coarse.advance(0.5, 20.0);
        hold(fine, 0.5, 20.0, 1e-4);
        QVERIFY(std::abs(coarse.conductionVelocityRatio() - fine.conductionVelocityRatio()) < 1e-12);
    }

    void testRejectsParametersThatCannotWork()
    {
        MuscleFatigueParameters p;
        p.recoveryHalfTimeS = 0.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MuscleFatigueModel{p});
        p = {};
        p.referenceActivation = 1.5;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MuscleFatigueModel{p});
        p = {};
        p.referenceSlopePerS = -0.01;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MuscleFatigueModel{p});
        p = {};
        p.referenceSlopePerS = 0.0199; // a 90 % fall in 45 s cannot come from this model's form
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MuscleFatigueModel{p});
    }
};

QTEST_APPLESS_MAIN(TestMuscleFatigueModel)
#include "tst_musclefatiguemodel.moc"
