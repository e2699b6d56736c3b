// SafetyMonitor and host stalls (docs/architecture.md, "Time"): a stall of the host's own thread
// restarts the silence and status timeouts once, so a slow machine raises no fault of its own
// making; but a second stall with no frame in between excuses nothing, so a host that keeps
// stalling still sees a silent sensor (in the SocketCAN VM, stalls every few tens of ms had
// delayed detection without bound).
#include "core/control/SafetyMonitor.h"

#include <QtTest>

using namespace sare::control;

namespace {
constexpr TimeUs kT0 = 10'000'000;
constexpr TimeUs kSensorTimeoutUs = 20'000; // the default sensor timeout

void sample(SafetyMonitor &m, TimeUs t)
{
    m.onSample(SksSample{t, 300.0, 0}, t);
}
} // namespace

class TestSafetyMonitorStalls : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void testAStallRestartsTheSilenceTimeoutOnce()
    {
        SafetyMonitor m;
        sample(m, kT0);
        m.excuseHostStall(kT0 + 50'000); // the host was not scheduled for 50 ms
        m.check(kT0 + 50'000 + kSensorTimeoutUs);
        QVERIFY(!m.faulted()); // one timeout from the stall's end
        m.check(kT0 + 50'000 + kSensorTimeoutUs + 1);
        QCOMPARE(m.firstFault().code, FaultCode::SensorSilence);
    }

    void testAnotherStallWithoutAFrameExcusesNothing()
    {
        SafetyMonitor m;
        sample(m, kT0);
        m.excuseHostStall(kT0 + 15'000);
        m.excuseHostStall(kT0 + 30'000); // no frame came between the two stalls
        m.check(kT0 + 15'000 + kSensorTimeoutUs + 1);
        QCOMPARE(m.firstFault().code, FaultCode::SensorSilence);
    }

    void testAStallsExcuseReturnsWithTheNextFrame()
    {
        SafetyMonitor m;
        sample(m, kT0);
        m.excuseHostStall(kT0 + 15'000);
        sample(m, kT0 + 20'000); // the node is alive
        m.excuseHostStall(kT0 + 60'000);
        m.check(kT0 + 60'000 + kSensorTimeoutUs);
        QVERIFY(!m.faulted());
    }

    void testAKeptStallingHostStillSeesASilentSensor()
    {
        // A stall every 12 ms (the VM's median) and no frame after kT0: caught within one timeout
        // of the first stall's end, not never.
        SafetyMonitor m;
        sample(m, kT0);
        TimeUs t = kT0;
        for (int i = 0; i < 100 && !m.faulted(); ++i) {
            t += 12'000;
            m.excuseHostStall(t);
            m.check(t);
        }
        QVERIFY(m.faulted());
        QCOMPARE(m.firstFault().code, FaultCode::SensorSilence);
        QVERIFY2(t <= kT0 + 12'000 + kSensorTimeoutUs + 12'000, qPrintable(QString::number(t - kT0)));
    }

    void testStatusTimeoutIsExcusedOncePerStatusToo()
    {
        SafetyMonitor m;
        ActuatorStatus status;
        status.receivedUs = kT0;
        m.onActuatorStatus(status);
        sample(m, kT0);
        TimeUs t = kT0;
        for (int i = 0; i < 100 && !m.faulted(); ++i) {
            t += 12'000;
            sample(m, t); // the sensor is fine; only the actuator's status is gone
            m.excuseHostStall(t);
            m.check(t);
        }
        QCOMPARE(m.firstFault().code, FaultCode::ActuatorStatusLost);
    }
};

QTEST_MAIN(TestSafetyMonitorStalls)
#include "tst_safetymonitorstalls.moc"
