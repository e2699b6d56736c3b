// AssistController through whole lifts on a simulated suit (SuitLoop.h).
#include "core/control/AssistController.h"
#include "tests/control/SuitLoop.h"

#include <QtTest>
#include <random>

using namespace sare::control;
using namespace sare::control::test;

namespace {

// Names of the states in the order they were entered, from the transition log.
QStringList stateSequence(const AssistController &controller)
{
    QStringList states;
    const TransitionLog &log = controller.transitions();
    for (std::size_t i = 0; i < log.size(); ++i) {
        if (states.isEmpty())
            states << QString::fromLatin1(toString(log[i].from));
        states << QString::fromLatin1(toString(log[i].to));
    }
    return states;
}

QStringList names(std::initializer_list<ControllerState> states)
{
    QStringList result;
    for (ControllerState s : states)
        result << QString::fromLatin1(toString(s));
    return result;
}

// A lift that starts `startUs` after the current loop time.
std::function<double(TimeUs)> liftFrom(TimeUs startUs, double downS = 1.0, double bottomS = 0.3,
                                       double upS = 1.0, double bottomKpa = 210.0)
{
    return [=](TimeUs t) {
        return liftPressureKpa(double(t - startUs) / 1e6, 0.0, downS, bottomS, upS, bottomKpa);
    };
}

} // namespace

class TestAssistController : public QObject {
    Q_OBJECT

private slots:
    void testWholeLiftGoesArmedFollowingAssistingArmed();
    void testStrokeFollowsStrainWithinMaxStroke();
    void testSetpointIsRateLimitedByFollowSpeed();
    void testStrokeClampedToMaxStroke();
    void testAssistingReleasesAtAssistSpeed();
    void testHysteresisPreventsChatterOnNoisyThreshold();
    void testTooLittleHysteresisChatters();
    void testExtensionDetectedByStrainRate();
    void testExtensionDetectedByDropFromPeak();
    void testNoisyHoldAtBottomStaysFollowing();
    void testReFlexionWhileAssistingReturnsToFollowing();
    void testArmRefusedWithoutSamplesStatusOrUpright();
    void testArmRefusedWhenNotAtHome();
    void testDisarmTakesADisarmedActuatorOffHomeBackHome();
    void testDisarmWhileFollowingReturnsHomeSlowly();
    void testTransitionsRecordTimeAndReason();
    void testCustomStrainFunctionDrivesStroke();
    void testSettingsNeedingDisarmedRefusedWhileArmed();
    void testDisarmedCommandsHold();
    void testSensorTimeoutCannotChangeWhileArmed();
    void testAcknowledgeAtHomeStillSendsHome();
};

void TestAssistController::testWholeLiftGoesArmedFollowingAssistingArmed()
{
    AssistController controller(followBackSettings());
    SuitLoop loop(controller);
    QVERIFY(warmUpAndArm(loop, controller));
    loop.pressureKpa = liftFrom(loop.now() + 500'000);
    loop.runFor(3'500'000);

    const QStringList expected =
        names({ControllerState::Disarmed, ControllerState::Armed, ControllerState::Following,
               ControllerState::Assisting, ControllerState::Armed});
    QCOMPARE(stateSequence(controller), expected);
    QVERIFY(!controller.safety().faulted());

    // Following began when the pressure first crossed 280 kPa, not before.
    const TransitionLog &log = controller.transitions();
    const StateTransition &follow = log[1];
    QCOMPARE(follow.reason, TransitionReason::FlexionDetected);
    for (const LoopStep &s : loop.steps()) {
        if (s.timeUs < follow.timeUs)
            QVERIFY(s.pressureKpa >= 280.0);
        if (s.timeUs == follow.timeUs)
            QVERIFY(s.pressureKpa < 280.0);
    }
    // Assisting began during the extension (after the bottom, before upright).
    const StateTransition &assist = log[2];
    QVERIFY(assist.reason == TransitionReason::ExtensionRate ||
            assist.reason == TransitionReason::ExtensionDrop);
    const TimeUs liftStart = follow.timeUs - 1'000'000; // loose bound, the lift starts before the crossing
    QVERIFY(assist.timeUs > liftStart + 1'300'000);
    QVERIFY(assist.timeUs < liftStart + 2'600'000);
    QCOMPARE(log[3].reason, TransitionReason::ReleaseComplete);
    QCOMPARE(controller.setpointMm(), 0.0);
}

void TestAssistController::testStrokeFollowsStrainWithinMaxStroke()
{
    AssistController controller(followBackSettings());
    SuitLoop loop(controller);
    QVERIFY(warmUpAndArm(loop, controller));
    // Slow flexion (3 s to 20 %): the follow speed limit never binds, so the stroke is gain x strain.
    loop.pressureKpa = liftFrom(loop.now(), 3.0, 0.5, 3.0);
    double maxSetpoint = 0.0;
    int compared = 0;
    bool caughtUp = false;
    QStringList violations;
    loop.runUntil(
        [&](const LoopStep &s) {
            maxSetpoint = std::max(maxSetpoint, s.command.targetStrokeMm);
            if (s.command.targetStrokeMm > controller.settings().maxStrokeMm + 1e-9)
                violations << QStringLiteral("above max stroke at %1").arg(s.timeUs);
            if (s.state == ControllerState::Following) {
                // The filtered strain drives the target.
                // At activation the target jumps to gain x 4.4 % and the ramp catches up within 0.2 s.
                const double expected = std::clamp(1.805 * controller.strainPct(), 0.0, 36.1);
                const bool close = std::abs(s.command.targetStrokeMm - expected) <= 0.1;
                caughtUp = caughtUp || close;
                if (caughtUp && !close)
                    violations
                        << QStringLiteral("stroke %1 vs %2").arg(s.command.targetStrokeMm).arg(expected);
                if (s.command.mode != ActuatorMode::Position || s.command.speedLimitMmPerS != 40.0)
                    violations << QStringLiteral("mode/speed at %1").arg(s.timeUs);
                ++compared;
            }
            return s.state == ControllerState::Assisting;
        },
        7'000'000);
    QVERIFY2(violations.isEmpty(), qPrintable(violations.mid(0, 5).join(QLatin1String("; "))));
    QVERIFY(caughtUp);
    QVERIFY(compared > 500);
    // At the bottom (210 kPa = 20 % strain) the stroke reached the 36.1 mm design point.
    QVERIFY2(maxSetpoint > 35.5, qPrintable(QString::number(maxSetpoint)));
    QVERIFY(maxSetpoint <= 36.1 + 1e-9);
}

void TestAssistController::testSetpointIsRateLimitedByFollowSpeed()
{
    AssistController controller(followBackSettings());
    SuitLoop loop(controller);
    QVERIFY(warmUpAndArm(loop, controller));
    const TimeUs stepAt = loop.now();
    loop.pressureKpa = [stepAt](TimeUs t) { return t > stepAt ? 215.0 : 300.0; }; // sudden deep flexion
    loop.runFor(1'500'000);
    double previous = 0.0;
    bool first = true;
    const double maxStepMm = 40.0 * 0.002 + 1e-9;
    for (const LoopStep &s : loop.steps()) {
        if (s.timeUs <= stepAt || s.command.mode != ActuatorMode::Position)
            continue;
        if (!first)
            QVERIFY2(std::abs(s.command.targetStrokeMm - previous) <= maxStepMm,
                     qPrintable(QStringLiteral("jump %1 mm at %2 us")
                                    .arg(s.command.targetStrokeMm - previous)
                                    .arg(s.timeUs)));
        previous = s.command.targetStrokeMm;
        first = false;
    }
    // 215 kPa -> 18.9 % strain -> 34.1 mm; at 40 mm/s the ramp takes about 0.85 s.
    QCOMPARE(controller.state(), ControllerState::Following);
    QVERIFY(std::abs(controller.setpointMm() - 1.805 * (300.0 - 215.0) / 4.5) < 0.2);
    const LoopStep &half = loop.steps()[loop.steps().size() - 1 - 500]; // 0.5 s after the step
    QVERIFY2(half.command.targetStrokeMm < 40.0 * 0.5 + 0.5,
             qPrintable(QString::number(half.command.targetStrokeMm)));
}

void TestAssistController::testStrokeClampedToMaxStroke()
{
    ControllerSettings settings = followBackSettings();
    settings.maxStrokeMm = 30.0;
    settings.followGainMmPerPct = 2.0; // 20 % -> 40 mm before the clamp
    AssistController controller(settings);
    SuitLoop loop(controller);
    QVERIFY(warmUpAndArm(loop, controller));
    loop.pressureKpa = liftFrom(loop.now(), 1.0, 1.0, 1.0);
    loop.runFor(2'000'000);
    QCOMPARE(controller.state(), ControllerState::Following);
    QVERIFY(controller.targetStrokeMm() <= 30.0);
    QVERIFY(std::abs(controller.setpointMm() - 30.0) < 1e-9);
    for (const LoopStep &s : loop.steps())
        QVERIFY(s.command.targetStrokeMm <= 30.0 + 1e-9);
}

void TestAssistController::testAssistingReleasesAtAssistSpeed()
{
    ControllerSettings settings = followBackSettings();
    settings.assistSpeedMmPerS = 20.0;
    AssistController controller(settings);
    SuitLoop loop(controller);
    QVERIFY(warmUpAndArm(loop, controller));
    loop.pressureKpa = liftFrom(loop.now());
    QVERIFY(
        loop.runUntil([](const LoopStep &s) { return s.state == ControllerState::Assisting; }, 3'000'000));
    double previous = loop.steps().back().command.targetStrokeMm;
    const double startMm = previous;
    QVERIFY(startMm > 30.0);
    QStringList violations;
    QVERIFY(loop.runUntil(
        [&](const LoopStep &s) {
            const double step = previous - s.command.targetStrokeMm;
            previous = s.command.targetStrokeMm;
            if (s.state == ControllerState::Assisting) {
                if (step < -1e-9) // only ever released
                    violations << QStringLiteral("stroke rose at %1").arg(s.timeUs);
                if (step > 20.0 * 0.002 + 1e-9) // at the assist speed
                    violations << QStringLiteral("released %1 mm in one period").arg(step);
                if (s.command.speedLimitMmPerS != 20.0)
                    violations << QStringLiteral("speed limit %1").arg(s.command.speedLimitMmPerS);
            }
            return s.state == ControllerState::Armed;
        },
        4'000'000));
    QVERIFY2(violations.isEmpty(), qPrintable(violations.mid(0, 5).join(QLatin1String("; "))));
    QCOMPARE(controller.setpointMm(), 0.0);
}

void TestAssistController::testHysteresisPreventsChatterOnNoisyThreshold()
{
    AssistController controller(followBackSettings()); // hysteresis 5 kPa
    SuitLoop loop(controller);
    QVERIFY(warmUpAndArm(loop, controller));
    const TimeUs start = loop.now();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jitter(-3.0, 3.0);
    loop.noiseKpa = 0.0;
    // Ramp down to the threshold, then sit on it with +-3 kPa of noise for two seconds.
    loop.pressureKpa = [&, start](TimeUs t) {
        const double rampS = double(t - start) / 1e6;
        return std::max(280.0, 300.0 - 40.0 * rampS) + jitter(rng);
    };
    loop.runFor(2'500'000);
    const QStringList expected =
        names({ControllerState::Disarmed, ControllerState::Armed, ControllerState::Following});
    QCOMPARE(stateSequence(controller), expected);
}

void TestAssistController::testTooLittleHysteresisChatters()
{
    // The same trace with the smallest allowed hysteresis: the controller flips back and forth,
    // which is what the 5 kPa default exists to prevent.
    ControllerSettings settings = followBackSettings();
    settings.activationHysteresisKpa = 0.5;
    AssistController controller(settings);
    SuitLoop loop(controller);
    QVERIFY(warmUpAndArm(loop, controller));
    const TimeUs start = loop.now();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jitter(-3.0, 3.0);
    loop.noiseKpa = 0.0;
    loop.pressureKpa = [&, start](TimeUs t) {
        return std::max(280.0, 300.0 - 40.0 * double(t - start) / 1e6) + jitter(rng);
    };
    loop.runFor(2'500'000);
    QVERIFY2(controller.transitions().totalCount() > 6,
             qPrintable(QString::number(controller.transitions().totalCount())));
}

void TestAssistController::testExtensionDetectedByStrainRate()
{
    ControllerSettings settings = followBackSettings();
    settings.extensionDropPct = 10.0; // only the rate can trigger first
    AssistController controller(settings);
    SuitLoop loop(controller);
    QVERIFY(warmUpAndArm(loop, controller));
    loop.pressureKpa = liftFrom(loop.now());
    QVERIFY(
        loop.runUntil([](const LoopStep &s) { return s.state == ControllerState::Assisting; }, 3'000'000));
    QCOMPARE(controller.transitions().back().reason, TransitionReason::ExtensionRate);
    QVERIFY(controller.strainRatePctPerS() < -5.0);
}

void TestAssistController::testExtensionDetectedByDropFromPeak()
{
    ControllerSettings settings = followBackSettings();
    settings.extensionRatePctPerS = 100.0; // a slow extension never reaches this rate
    AssistController controller(settings);
    SuitLoop loop(controller);
    QVERIFY(warmUpAndArm(loop, controller));
    loop.pressureKpa = liftFrom(loop.now(), 1.0, 0.3, 3.0);
    QVERIFY(
        loop.runUntil([](const LoopStep &s) { return s.state == ControllerState::Assisting; }, 5'000'000));
    QCOMPARE(controller.transitions().back().reason, TransitionReason::ExtensionDrop);
    // About 2 % of strain below the 20 % peak, i.e. about 219 kPa.
    QVERIFY(std::abs(controller.strainPct() - 18.0) < 0.3);
}

void TestAssistController::testNoisyHoldAtBottomStaysFollowing()
{
    AssistController controller(followBackSettings());
    SuitLoop loop(controller);
    loop.noiseKpa = 0.5;
    QVERIFY(warmUpAndArm(loop, controller));
    loop.pressureKpa = liftFrom(loop.now(), 1.0, 100.0, 1.0); // stays bent for a long time
    loop.runFor(4'000'000);
    QCOMPARE(controller.state(), ControllerState::Following);
    QCOMPARE(controller.transitions().totalCount(), std::uint64_t(2));
}

void TestAssistController::testReFlexionWhileAssistingReturnsToFollowing()
{
    AssistController controller(followBackSettings());
    SuitLoop loop(controller);
    QVERIFY(warmUpAndArm(loop, controller));
    const TimeUs start = loop.now();
    // Down to 210 kPa, half-way back up to 240 kPa, then down again to 210 kPa.
    loop.pressureKpa = [start](TimeUs t) {
        const double s = double(t - start) / 1e6;
        if (s < 1.0)
            return 300.0 - 90.0 * s;
        if (s < 1.5)
            return 210.0 + 60.0 * (s - 1.0);
        if (s < 2.0)
            return 240.0 - 60.0 * (s - 1.5);
        return 210.0;
    };
    loop.runFor(2'500'000);
    const QStringList expected =
        names({ControllerState::Disarmed, ControllerState::Armed, ControllerState::Following,
               ControllerState::Assisting, ControllerState::Following});
    QCOMPARE(stateSequence(controller), expected);
    QCOMPARE(controller.transitions().back().reason, TransitionReason::ReFlexion);
}

void TestAssistController::testArmRefusedWithoutSamplesStatusOrUpright()
{
    AssistController controller(followBackSettings());
    QCOMPARE(controller.arm(0).refusal, OperatorRefusal::NoSensorSample);
    controller.step(SksSample{1000, 300.0, 0}, 1000);
    QCOMPARE(controller.arm(1000).refusal, OperatorRefusal::NoActuatorStatus);
    ActuatorStatus status;
    status.receivedUs = 1000;
    controller.onActuatorStatus(status);
    controller.step(SksSample{3000, 282.0, 0}, 3000); // bent: inside the hysteresis band
    const OperatorResult bent = controller.arm(3000);
    QVERIFY(!bent.accepted);
    QCOMPARE(bent.refusal, OperatorRefusal::SubjectNotUpright);
    controller.step(SksSample{5000, 299.0, 0}, 5000);
    QVERIFY(controller.arm(5000).accepted);
    QCOMPARE(controller.state(), ControllerState::Armed);
    QCOMPARE(controller.arm(5000).refusal, OperatorRefusal::NotDisarmed);
    // A sample older than the sensor timeout is not "recent".
    AssistController stale(followBackSettings());
    stale.step(SksSample{0, 300.0, 0}, 0);
    status.receivedUs = 0;
    stale.onActuatorStatus(status);
    QCOMPARE(stale.arm(25'000).refusal, OperatorRefusal::NoSensorSample);
}

void TestAssistController::testArmRefusedWhenNotAtHome()
{
    AssistController controller(followBackSettings());
    SuitLoop loop(controller);
    loop.setPositionMm(5.0);
    loop.runFor(100'000);
    QCOMPARE(controller.arm(loop.now()).refusal, OperatorRefusal::NotAtHome);
    loop.setPositionMm(0.4);
    loop.runFor(20'000);
    QVERIFY(controller.arm(loop.now()).accepted);
}

void TestAssistController::testDisarmTakesADisarmedActuatorOffHomeBackHome()
{
    // Without it an actuator found off home while disarmed could never be armed again.
    AssistController controller{ControllerSettings{}}; // the release strategy
    SuitLoop loop(controller);
    loop.setPositionMm(5.0);
    loop.runFor(100'000);
    QCOMPARE(controller.state(), ControllerState::Disarmed);
    QCOMPARE(controller.arm(loop.now()).refusal, OperatorRefusal::NotAtHome);
    QVERIFY(controller.disarm(loop.now()).accepted);
    QCOMPARE(controller.state(), ControllerState::ReturningHome);
    QVERIFY(
        loop.runUntil([](const LoopStep &s) { return s.state == ControllerState::Disarmed; }, 10'000'000));
    QVERIFY(loop.positionMm() <= 0.5);
    QVERIFY(controller.arm(loop.now()).accepted);
    // At home, disarming a disarmed controller changes nothing.
    QVERIFY(controller.disarm(loop.now()).accepted);
    QVERIFY(controller.state() != ControllerState::ReturningHome);
}

void TestAssistController::testDisarmWhileFollowingReturnsHomeSlowly()
{
    AssistController controller(followBackSettings());
    SuitLoop loop(controller);
    QVERIFY(warmUpAndArm(loop, controller));
    loop.pressureKpa = liftFrom(loop.now(), 1.0, 5.0, 1.0);
    loop.runFor(1'500'000);
    QCOMPARE(controller.state(), ControllerState::Following);
    const double startMm = loop.positionMm();
    QVERIFY(startMm > 30.0);
    QVERIFY(controller.disarm(loop.now()).accepted);
    QCOMPARE(controller.state(), ControllerState::ReturningHome);
    const TimeUs t0 = loop.now();
    int wrongCommands = 0;
    QVERIFY(loop.runUntil(
        [&](const LoopStep &s) {
            if (s.state == ControllerState::ReturningHome &&
                (s.command.mode != ActuatorMode::Home || s.command.speedLimitMmPerS != 5.0))
                ++wrongCommands;
            return s.state == ControllerState::Disarmed;
        },
        10'000'000));
    QCOMPARE(wrongCommands, 0);
    // At 5 mm/s from above 30 mm the return takes about 6 s: it is slow.
    const double seconds = double(loop.now() - t0) / 1e6;
    QVERIFY2(seconds >= (startMm - 0.5) / 5.0 - 0.02, qPrintable(QString::number(seconds)));
    QCOMPARE(controller.transitions().back().reason, TransitionReason::HomeReached);
    QCOMPARE(loop.steps().back().command.mode, ActuatorMode::Hold);
}

void TestAssistController::testTransitionsRecordTimeAndReason()
{
    AssistController controller(followBackSettings());
    SuitLoop loop(controller);
    QVERIFY(warmUpAndArm(loop, controller));
    const TimeUs armedAt = loop.now();
    const StateTransition &arm = controller.transitions().back();
    QCOMPARE(arm.from, ControllerState::Disarmed);
    QCOMPARE(arm.to, ControllerState::Armed);
    QCOMPARE(arm.timeUs, armedAt);
    QCOMPARE(arm.reason, TransitionReason::OperatorArm);
    QCOMPARE(QString::fromLatin1(toString(arm.reason)), QStringLiteral("operator-arm"));
    // The ring keeps the newest 64 and counts all.
    TransitionLog log;
    for (int i = 0; i < 100; ++i)
        log.push(StateTransition{ControllerState::Armed, ControllerState::Following, i,
                                 TransitionReason::FlexionDetected, FaultCode::None});
    QCOMPARE(log.size(), TransitionLog::kCapacity);
    QCOMPARE(log.totalCount(), std::uint64_t(100));
    QCOMPARE(log[0].timeUs, TimeUs(36));
    QCOMPARE(log.back().timeUs, TimeUs(99));
}

void TestAssistController::testCustomStrainFunctionDrivesStroke()
{
    // A subject whose sensor is twice as sensitive: 210 kPa reads as 40 % strain.
    AssistController controller(followBackSettings(), linearStrain(300.0, 2.25));
    SuitLoop loop(controller);
    QVERIFY(warmUpAndArm(loop, controller));
    const TimeUs stepAt = loop.now();
    loop.pressureKpa = [stepAt](TimeUs t) { return t > stepAt ? 270.0 : 300.0; };
    loop.runFor(1'000'000);
    QCOMPARE(controller.state(), ControllerState::Following);
    QVERIFY(std::abs(controller.strainPct() - 30.0 / 2.25) < 0.2);
    QVERIFY(std::abs(controller.setpointMm() - 1.805 * 30.0 / 2.25) < 0.5);
    QVERIFY(!controller.setStrainFunction(linearStrain())); // only while Disarmed
}

void TestAssistController::testSettingsNeedingDisarmedRefusedWhileArmed()
{
    AssistController controller(followBackSettings());
    SuitLoop loop(controller);
    QVERIFY(warmUpAndArm(loop, controller));
    ControllerSettings changed = controller.settings();
    changed.maxStrokeMm = 30.0;
    const SettingsApplyResult refused = controller.applySettings(changed);
    QVERIFY(!refused.applied);
    QCOMPARE(refused.state, ControllerState::Armed);
    QVERIFY(refused.refused != 0);
    QCOMPARE(controller.settings().maxStrokeMm, 36.1);
    // The stroke mapping may be tuned while armed: the controller says so, not the caller.
    ControllerSettings tuned = controller.settings();
    tuned.followGainMmPerPct = 1.5;
    QVERIFY(controller.applySettings(tuned).applied);
    QCOMPARE(controller.settings().followGainMmPerPct, 1.5);
}

void TestAssistController::testSensorTimeoutCannotChangeWhileArmed()
{
    // The hole this closes: a caller that claimed "no disarm needed" could widen the
    // sensor timeout from 20 to 500 ms on an armed suit.
    AssistController controller(followBackSettings());
    SuitLoop loop(controller);
    QVERIFY(warmUpAndArm(loop, controller));
    ControllerSettings wider = controller.settings();
    wider.sensorTimeoutMs = 500.0;
    wider.followGainMmPerPct = 1.6; // mixed with a tunable change: the whole change is refused
    const SettingsApplyResult r = controller.applySettings(wider);
    QVERIFY(!r.applied);
    QCOMPARE(controller.settings().sensorTimeoutMs, 20.0);
    QCOMPARE(controller.settings().followGainMmPerPct, 1.805);
    QVERIFY(controller.disarm(loop.now()).accepted);
    QVERIFY(
        loop.runUntil([](const LoopStep &s) { return s.state == ControllerState::Disarmed; }, 10'000'000));
    QVERIFY(controller.applySettings(wider).applied);
    QCOMPARE(controller.settings().sensorTimeoutMs, 500.0);
}

void TestAssistController::testAcknowledgeAtHomeStillSendsHome()
{
    // E-stop from Disarmed at stroke 0, then acknowledge: the controller must send Home
    // (which clears the actuator's E-stop latch) and wait for the latch to clear.
    AssistController controller(followBackSettings());
    SuitLoop loop(controller);
    loop.runFor(200'000);
    QCOMPARE(controller.state(), ControllerState::Disarmed);
    controller.estop(EStopSource::Operator, loop.now());
    QCOMPARE(controller.state(), ControllerState::EStop);
    loop.actuatorState = ActuatorState::EStopLatched;
    loop.runFor(100'000);
    controller.clearEStop(EStopSource::Operator, loop.now());
    QVERIFY(controller.acknowledgeFault(loop.now()).accepted);
    QCOMPARE(controller.state(), ControllerState::ReturningHome);
    loop.runFor(100'000);
    QCOMPARE(controller.state(), ControllerState::ReturningHome); // latch still reported
    QCOMPARE(loop.steps().back().command.mode, ActuatorMode::Home);
    loop.actuatorState = ActuatorState::Holding; // the Home command cleared it
    QVERIFY(loop.runUntil([](const LoopStep &s) { return s.state == ControllerState::Disarmed; }, 1'000'000));
    QVERIFY(warmUpAndArm(loop, controller));
}

void TestAssistController::testDisarmedCommandsHold()
{
    AssistController controller(followBackSettings());
    SuitLoop loop(controller);
    loop.setPositionMm(0.2);
    loop.pressureKpa = [](TimeUs) { return 250.0; }; // bent, but not armed
    loop.runFor(500'000);
    QCOMPARE(controller.state(), ControllerState::Disarmed);
    for (const LoopStep &s : loop.steps())
        QCOMPARE(s.command.mode, ActuatorMode::Hold);
}

QTEST_GUILESS_MAIN(TestAssistController)
#include "tst_assistcontroller.moc"
