// The tracking-error check judges each actuator status against the commands that had reached the
// node when it sent it (CommandReference; docs/architecture.md, "Tracking error"). A host that
// was not scheduled for a while and then works through the statuses that waited for it must not
// blame the node for commands it is writing only now, nor for a setpoint that ran ahead during
// the stall; a node that does not follow the commands it did get is still caught in time.
#include "core/control/CommandReference.h"
#include "core/control/SafetyMonitor.h"

#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace sare::control;

namespace {

constexpr double kSpeedMmPerS = 80.0; // release at the actuator's full speed (ControllerSettings)
constexpr TimeUs kSksPeriodUs = 2'000;
constexpr TimeUs kStatusPeriodUs = 5'000;
constexpr double kStartMm = 36.0;

ActuatorCommand position(double targetMm, double speed = kSpeedMmPerS)
{
    return ActuatorCommand{targetMm, speed, ActuatorMode::Position};
}

// The host's setpoint: a release ramp in the time the host judges frames by.
double setpointAt(TimeUs t)
{
    return std::max(0.0, kStartMm - kSpeedMmPerS * double(t) * 1e-6);
}

// A node within its limits: it moves toward the last command it received at that command's speed.
struct Node {
    double positionMm = kStartMm;
    double targetMm = kStartMm;
    double speed = kSpeedMmPerS;
    TimeUs timeUs = 0;
    bool stuck = false;
    void advanceTo(TimeUs t)
    {
        if (!stuck) {
            const double reach = speed * double(t - timeUs) * 1e-6;
            const double error = targetMm - positionMm;
            positionMm += std::copysign(std::min(std::abs(error), reach), error);
        }
        timeUs = t;
    }
    void receive(const ActuatorCommand &c, TimeUs t)
    {
        advanceTo(t);
        targetMm = c.targetStrokeMm;
        speed = c.speedLimitMmPerS;
    }
};

ActuatorStatus statusOf(const Node &node, TimeUs t)
{
    ActuatorStatus s;
    s.receivedUs = t;
    s.positionMm = node.positionMm;
    s.state = ActuatorState::Moving;
    return s;
}

struct Frame {
    TimeUs timeUs;
    bool sks; // else a status
};

// A release in which the host's thread is not scheduled from stallFromUs to stallToUs. The
// simulated nodes keep their timeline: the node's statuses carry the time it sent them, and the
// SKS samples that wait for the host are answered only at stallToUs, in the order they were sent.
// Reports the largest error the monitor evaluated.
FaultMask releaseWithHostStall(bool reportBusTimes, TimeUs stallFromUs, TimeUs stallToUs, double *maxErrorMm)
{
    SafetyMonitor monitor;
    Node node;
    monitor.onCommand(position(kStartMm), 0);
    node.receive(position(kStartMm), 0);
    *maxErrorMm = 0.0;
    std::vector<Frame> backlog;
    const auto handle = [&](const Frame &f, TimeUs hostNowUs) {
        if (f.sks) {
            const ActuatorCommand c = position(setpointAt(f.timeUs));
            monitor.onCommand(c, f.timeUs); // judged at the frame's own time, as ControlLoop does
            if (reportBusTimes)
                monitor.onCommandSent(hostNowUs);
            node.receive(c, hostNowUs); // the node hears it when it is written
        } else {
            monitor.onActuatorStatus(statusOf(node, f.timeUs));
            *maxErrorMm = std::max(*maxErrorMm, monitor.trackingErrorMm());
        }
    };
    for (TimeUs t = kSksPeriodUs; t <= 1'000'000; t += 1'000) {
        if (t % kSksPeriodUs != 0 && t % kStatusPeriodUs != 0)
            continue;
        node.advanceTo(t);
        std::vector<Frame> now;
        if (t % kStatusPeriodUs == 0)
            now.push_back({t, false}); // the node sends its status before it hears the host
        if (t % kSksPeriodUs == 0)
            now.push_back({t, true});
        for (const Frame &f : now) {
            if (t > stallFromUs && t < stallToUs)
                backlog.push_back(f);
            else if (t == stallToUs) {
                backlog.push_back(f);
                for (const Frame &waiting : backlog)
                    handle(waiting, t);
                backlog.clear();
            } else
                handle(f, t);
        }
    }
    return monitor.latched();
}

} // namespace

class TestTrackingReference : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void testTheReferenceMovesAtTheSpeedLimit()
    {
        CommandReference r;
        QVERIFY(!r.strokeAt(0, 0.0)); // nothing commanded yet
        r.issued(position(10.0, 40.0), 0);
        QCOMPARE(*r.strokeAt(0, 0.0), 0.0); // starts where the node was
        QCOMPARE(*r.strokeAt(100'000, 4.0), 4.0);
        QCOMPARE(*r.strokeAt(1'000'000, 10.0), 10.0); // and stops at the target
        r.issued(position(2.0, 80.0), 1'000'000);
        QCOMPARE(*r.strokeAt(1'050'000, 6.0), 6.0);
    }

    void testAStatusIsJudgedAgainstTheCommandsOnTheBusByItsTime()
    {
        CommandReference r;
        r.issued(position(5.0, 100.0), 0);
        QCOMPARE(*r.strokeAt(0, 5.0), 5.0);
        r.issued(position(4.5, 100.0), 10'000);  // made at 10 ms...
        r.sent(50'000);                          // ...written at 50 ms
        r.issued(position(3.0, 100.0), 20'000);  // made next: it cannot reach the bus before 50 ms
        QCOMPARE(*r.strokeAt(30'000, 5.0), 5.0); // sent before the node could know either
        QCOMPARE(*r.strokeAt(60'000, 4.0), 4.0); // 10 ms of the newest command
        QCOMPARE(*r.strokeAt(70'000, 3.0), 3.0);
    }

    void testHoldAndHomeAreNotJudgedAndPositionStartsWhereTheNodeWas()
    {
        CommandReference r;
        r.issued(ActuatorCommand{0.0, 0.0, ActuatorMode::Hold}, 0);
        QVERIFY(!r.strokeAt(0, 12.0));
        r.issued(ActuatorCommand{0.0, 5.0, ActuatorMode::Home}, 10'000);
        QVERIFY(!r.strokeAt(20'000, 11.9));
        r.issued(position(20.0, 10.0), 30'000);
        QVERIFY(!r.strokeAt(25'000, 11.8)); // still homing then
        QCOMPARE(*r.strokeAt(130'000, 12.8), 11.8 + 1.0);
    }

    void testAFullBacklogStillGivesAReference()
    {
        CommandReference r;
        r.issued(position(0.0), 0);
        QCOMPARE(*r.strokeAt(0, 0.0), 0.0);
        for (int i = 1; i <= 1000; ++i) // far more than any backlog; none seen by a status
            r.issued(position(double(i % 30)), TimeUs(i) * 1'000);
        const std::optional<double> mm = r.strokeAt(2'000'000, 10.0);
        QVERIFY(mm && std::isfinite(*mm));
        QCOMPARE(*mm, double(1000 % 30)); // long since at the last target
    }

    void testAHostBacklogIsNoTrackingError()
    {
        // The soak test's case: the host's thread misses 150 ms in the middle of a release while
        // the node, heard nothing new, waits at its last target.
        double maxErrorMm = 0.0;
        const FaultMask latched = releaseWithHostStall(true, 100'000, 250'000, &maxErrorMm);
        QVERIFY2(!(latched & faultBit(FaultCode::TrackingError)), qPrintable(QString::number(maxErrorMm)));
        QVERIFY2(maxErrorMm < 0.5, qPrintable(QStringLiteral("largest error %1 mm").arg(maxErrorMm)));
        // Judged against the commands at their frame times, the same run latched a fault: the
        // node cannot have followed commands written 150 ms after the statuses.
        QVERIFY(releaseWithHostStall(false, 100'000, 250'000, &maxErrorMm) &
                faultBit(FaultCode::TrackingError));
        QVERIFY(maxErrorMm > 10.0);
    }

    void testASetpointThatJumpedWhileTheHostStalledIsNoTrackingError()
    {
        // On the host clock a stall makes the next command leap: 120 ms of an 80 mm/s ramp at once.
        SafetyMonitor monitor;
        Node node;
        monitor.onCommand(position(kStartMm), 0);
        monitor.onActuatorStatus(statusOf(node, 0));
        const ActuatorCommand leap = position(kStartMm - 9.6);
        monitor.onCommand(leap, 120'000);
        monitor.onCommandSent(120'000);
        node.receive(leap, 120'000);
        for (TimeUs t = 125'000; t <= 1'000'000; t += kStatusPeriodUs) {
            node.advanceTo(t);
            monitor.onActuatorStatus(statusOf(node, t));
        }
        QVERIFY(!monitor.faulted());
        QVERIFY(monitor.trackingErrorMm() < 1e-9);
    }

    void testANodeThatDoesNotFollowIsCaughtInTime()
    {
        // The same leap to a stuck node: the reference leaves it at 80 mm/s, 3 mm after 37.5 ms,
        // and the fault follows tracking_error_time_ms (200 ms) after the first status over it.
        SafetyMonitor monitor;
        Node node;
        node.stuck = true;
        monitor.onCommand(position(kStartMm), 0);
        monitor.onActuatorStatus(statusOf(node, 0));
        monitor.onCommand(position(kStartMm - 9.6), 120'000);
        monitor.onCommandSent(120'000);
        TimeUs detectedUs = -1;
        for (TimeUs t = 125'000; t <= 1'000'000 && detectedUs < 0; t += kStatusPeriodUs) {
            monitor.onActuatorStatus(statusOf(node, t));
            if (monitor.latched() & faultBit(FaultCode::TrackingError))
                detectedUs = t;
        }
        const TimeUs firstOverUs = 160'000; // first status after 120 + 37.5 ms
        QCOMPARE(detectedUs, firstOverUs + 200'000);
        QCOMPARE(monitor.firstFault().code, FaultCode::TrackingError);
        QVERIFY(monitor.firstFault().value > 3.0);
    }
};

QTEST_GUILESS_MAIN(TestTrackingReference)
#include "tst_trackingreference.moc"
