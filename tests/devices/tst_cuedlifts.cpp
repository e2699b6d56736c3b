// LiftTrajectory following a trial's cues (docs/trials.md, "The simulated worker"): upright until
// cued, each lift a reaction time after its cue and never sooner than one period after the last
// one, one cue waiting at most; a lift under way at the switch completes; back to the own cadence
// one period after the last lift, the lift numbers (and so the depths) running on.
#include "devices/sim/LiftTrajectory.h"

#include <QtTest>
#include <stdexcept>

using namespace sare::sim;

namespace {
LiftProfile profile()
{
    LiftProfile p; // 1 s upright, a lift every 4.5 s: 1.5 + 0.4 + 1.5 s movement
    p.cueReactionS = 0.3;
    return p;
}

bool upright(const JointState &s)
{
    return s.phase == LiftPhase::Rest && s.lumbarRad == 0.0 && s.hipRad == 0.0;
}
} // namespace

class TestCuedLifts : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void uprightUntilCuedThenOneLiftAReactionTimeLater()
    {
        LiftTrajectory t(profile(), 7);
        t.followCues(true, 0.0);
        QVERIFY(t.followsCues());
        for (double time = 0.0; time < 10.0; time += 0.01)
            QVERIFY2(upright(t.at(time)), qPrintable(QString::number(time))); // no own-cadence lift
        t.cue(10.0);
        QVERIFY(upright(t.at(10.29)));
        const JointState bending = t.at(10.31);
        QCOMPARE(bending.phase, LiftPhase::Flexion);
        QCOMPARE(bending.liftIndex, 0);
        QCOMPARE(t.at(10.3 + 1.6).phase, LiftPhase::Hold);
        QCOMPARE(t.at(10.3 + 2.0).phase, LiftPhase::Extension);
        QVERIFY(upright(t.at(10.3 + 3.41)));
        QVERIFY(upright(t.at(30.0))); // one cue, one lift
        QCOMPARE(t.liftsStartedBy(30.0), 1);
    }

    void aCueTooSoonWaitsForTheSubjectsPaceAndASecondWaitingCueIsTheSameLift()
    {
        LiftTrajectory t(profile(), 7);
        t.followCues(true, 0.0);
        t.cue(1.0); // lift 0 at 1.3
        t.cue(2.0); // too soon: lift 1 at 1.3 + 4.5 = 5.8, not 2.3
        t.cue(3.0); // lift 1 still waiting: ignored
        QCOMPARE(t.at(5.79).liftIndex, 0);
        QCOMPARE(t.at(5.81).liftIndex, 1);
        QCOMPARE(t.at(5.81).phase, LiftPhase::Flexion);
        QCOMPARE(t.liftsStartedBy(20.0), 2);
        t.cue(20.0); // later cues: a reaction time after each
        QCOMPARE(t.at(20.31).liftIndex, 2);
    }

    void aLiftUnderWayAtTheSwitchCompletesAndTheNumbersRunOn()
    {
        const LiftProfile p = profile();
        LiftTrajectory own(p, 7);
        LiftTrajectory t(p, 7);
        const double midLift = p.startDelayS + p.periodS + 1.0; // in own lift 1, flexing
        QCOMPARE(t.at(midLift).liftIndex, 1);
        t.followCues(true, midLift);
        for (double time = midLift; time < midLift + 2.0; time += 0.01) // the same movement
            QCOMPARE(t.at(time).lumbarRad, own.at(time).lumbarRad);
        QVERIFY(upright(t.at(p.startDelayS + 2 * p.periodS + 0.5))); // own lift 2 never comes
        t.cue(20.0);
        const JointState cued = t.at(20.3 + 1.5); // the bottom of the next lift, number 2
        QCOMPARE(cued.liftIndex, 2);
        double hip = 0.0, lumbar = 0.0;
        t.depthOf(2, hip, lumbar);
        QCOMPARE(cued.lumbarRad, lumbar); // its depth is lift 2's of the seed
    }

    void backToTheOwnCadenceOnePeriodAfterTheLastLift()
    {
        const LiftProfile p = profile();
        LiftTrajectory t(p, 7);
        t.followCues(true, 0.0);
        t.cue(2.0); // lift 0 at 2.3
        t.followCues(false, 3.0);
        QVERIFY(!t.followsCues());
        QCOMPARE(t.at(3.0).liftIndex, 0); // still in it
        QVERIFY(upright(t.at(2.3 + p.periodS - 0.01)));
        QCOMPARE(t.at(2.3 + p.periodS + 0.01).liftIndex, 1);
        QCOMPARE(t.at(2.3 + 2 * p.periodS + 0.01).liftIndex, 2);
        const int before = t.liftsStartedBy(40.0);
        t.cue(30.0); // not following: a cue changes nothing
        QCOMPARE(t.liftsStartedBy(40.0), before);
        QCOMPARE(before, 2 + int((40.0 - (2.3 + p.periodS)) / p.periodS));
    }

    void rejectsANegativeReactionTime()
    {
        LiftProfile p = profile();
        p.cueReactionS = -0.1;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, LiftTrajectory(p, 1));
    }
};

QTEST_APPLESS_MAIN(TestCuedLifts)
#include "tst_cuedlifts.moc"
