// The host control loop on the host clock: a stall of the host itself is reported as such and
// raises no sensor fault; a sensor that really falls silent still latches sensor-silence; other
// devices' frames on the bus are no link error.
#include "devices/LinkSettings.h"
#include "devices/MonotonicClock.h"
#include "devices/SuitLink.h"
#include "devices/runtime/ControlLoop.h"

#include <QThread>
#include <QtTest>

using namespace sare;
using namespace sare::runtime;

namespace {
struct Harness {
    devices::SuitLink link{
        devices::LinkSettings::fromConnectionString(QStringLiteral("inprocess:loop-test"))};
    MonotonicTimeSource time;
    SpscQueue<ControlEvent> events{256};
    SpscQueue<HostRecord> records{4096};
    ControlLoop loop{link, time, ControlLoopConfig{}, ControlOutputs{nullptr, &records, nullptr, &events}};

    void sample()
    {
        control::SksSample s;
        s.pressureKpa = 300.0 + 0.01 * double(n++ % 7); // noisy enough not to look frozen
        s.receivedUs = devices::monotonicNowUs();
        loop.onSksSample(s);
    }
    void status()
    {
        control::ActuatorStatus st;
        st.receivedUs = devices::monotonicNowUs();
        st.state = control::ActuatorState::Holding;
        loop.onActuatorStatus(st);
    }
    // ms of healthy traffic: a sample every 2 ms, a status every 4 ms, service between.
    void runHealthy(int ms)
    {
        for (int t = 0; t < ms; t += 2) {
            sample();
            if (t % 4 == 0)
                status();
            loop.service();
            QThread::usleep(2000);
        }
    }
    int n = 0;
};
} // namespace

class TestControlLoop : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testHostStallIsReportedNotASensorFault()
    {
        Harness h;
        h.runHealthy(100);
        QCOMPARE(h.loop.latchedFault(), control::FaultCode::None);
        const std::uint64_t before = h.loop.hostStalls();
        QThread::msleep(80); // the host thread is not scheduled: four sensor timeouts
        h.runHealthy(40);
        QVERIFY(h.loop.hostStalls() > before);
        QCOMPARE(h.loop.latchedFault(), control::FaultCode::None);
        bool reported = false;
        h.events.consume([&](const ControlEvent &e) {
            reported = reported || (e.kind == ControlEvent::Kind::HostStall && e.stallMs >= 70.0);
        });
        QVERIFY(reported);
    }

    void testSilentSensorStillLatches()
    {
        Harness h;
        h.runHealthy(100);
        // Status and service go on; SKS samples stop.
        for (int t = 0; t < 150; t += 2) {
            if (t % 4 == 0)
                h.status();
            h.loop.service();
            QThread::usleep(2000);
        }
        QCOMPARE(h.loop.latchedFault(), control::FaultCode::SensorSilence);
        bool transition = false;
        h.events.consume([&](const ControlEvent &e) {
            transition =
                transition || (e.kind == ControlEvent::Kind::Transition &&
                               e.fault.code == control::FaultCode::SensorSilence && e.fault.limit == 20.0);
        });
        QVERIFY(transition);
    }

    void testAnotherDevicesFramesAreNoLinkError()
    {
        // A shared bus: frames of IDs the suit does not use (the VM's flood of 0x7FF latched
        // link-errors before); damaged frames of the suit's own IDs still do.
        Harness h;
        h.runHealthy(20);
        for (int i = 0; i < 50; ++i)
            h.loop.onFrameRejected(devices::RejectReason::UnknownId, QString());
        h.runHealthy(10);
        QCOMPARE(h.loop.latchedFault(), control::FaultCode::None);
        for (int i = 0; i < 50; ++i)
            h.loop.onFrameRejected(devices::RejectReason::BadCrc, QString());
        h.runHealthy(4);
        QCOMPARE(h.loop.latchedFault(), control::FaultCode::LinkErrors);
    }

    void testRecordsOnlyWhileRecording()
    {
        Harness h;
        h.runHealthy(10);
        QCOMPARE(h.records.size(), std::size_t(0));
        h.loop.setRecording(true);
        h.runHealthy(10);
        QVERIFY(h.records.size() >= 5);
    }
};

QTEST_GUILESS_MAIN(TestControlLoop)
#include "tst_controlloop.moc"
