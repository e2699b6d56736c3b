// The control path allocates nothing per frame (DESIGN §11): SKS and actuator status frames
// through SuitLink's receive path -> FrameCodec -> ControlLoop -> AssistController -> command
// (and heartbeat) encoded and written to the bus device, with every output a session has on
// (live view, recorder, frame log, events), over a lift cycle that arms, assists and
// re-pressurises.
//
// Every heap allocation of the measured thread is counted, malloc and operator new alike
// (CountingAllocator: Qt's containers allocate with malloc).
#include "devices/FrameCodec.h"
#include "devices/InProcessCanBus.h"
#include "devices/LinkSettings.h"
#include "devices/LiveSignals.h"
#include "devices/SuitLink.h"
#include "devices/SuitLinkThread.h"
#include "devices/runtime/ControlLoop.h"
#include "tests/devices/CountingAllocator.h"

#include <QtTest>
#include <cmath>
#include <vector>

using namespace sare;
using namespace sare::runtime;
using sare::test::Measure;

namespace {

// The session's time source in a frame-timestamped run: the newest frame time.
class SteppedTime final : public TimeSource {
public:
    control::TimeUs nowUs() const override { return m_nowUs; }
    void set(control::TimeUs t) { m_nowUs = t; }

private:
    control::TimeUs m_nowUs = 0;
};

QCanBusFrame stamped(QCanBusFrame frame, control::TimeUs timeUs)
{
    frame.setTimeStamp(QCanBusFrame::TimeStamp::fromMicroSeconds(timeUs));
    return frame;
}

// A link alone on an in-process bus (its writes go nowhere, so the bus adds nothing), a
// control loop with a session's outputs, and the suit played by this test: an SKS node whose
// wearer stoops every 2 s, and an actuator that follows the commands it reads back from the
// frame log at their speed limit. The suit's work runs with counting paused.
struct Rig {
    static devices::LinkSettings linkSettings()
    {
        devices::LinkSettings s =
            devices::LinkSettings::fromConnectionString(QStringLiteral("inprocess:allocation-test"));
        s.frameTimestamps = true; // the suit's timeline: the test runs faster than real time
        s.heartbeatIntervalMs = 0;
        s.identityIntervalMs = 0;
        return s;
    }
    static ControlLoopConfig loopConfig()
    {
        ControlLoopConfig c;
        c.frameTimestamps = true;
        return c;
    }

    devices::SuitLink link{linkSettings()};
    SteppedTime time;
    devices::LiveSignals live;
    SpscQueue<HostRecord> records{1u << 12};
    SpscQueue<FrameLogEntry> frames{1u << 12};
    SpscQueue<ControlEvent> events{256};
    ControlLoop loop{link, time, loopConfig(), ControlOutputs{&live, &records, &frames, &events}};

    devices::FrameCodec sksNode, actuatorNode, commandReader;
    control::ActuatorCommand command;
    control::ActuatorStatus actuator;
    control::TimeUs nowUs = 1'000'000;
    int tick = 0;
    std::uint64_t commandsSeen = 0;
    int assists = 0;

    Rig()
    {
        link.setSampleSink(&loop);
        loop.setRecording(true);
        loop.setFrameLogging(true);
        link.open(); // the in-process device connects at once, on this thread
    }
    ~Rig() { link.setSampleSink(nullptr); }

    // One 2 ms step: an SKS frame, an actuator status every other step, a service tick.
    void step(Measure &m)
    {
        m.pause();
        nowUs += 2000;
        time.set(nowUs);
        const double t = double(nowUs) * 1e-6;
        const double dither = 0.03 * double(tick % 5); // never frozen
        control::SksSample sample;
        sample.pressureKpa = 300.0 - 50.0 * (1.0 - std::cos(2.0 * M_PI * t / 2.0)) + dither;
        const QCanBusFrame sks = stamped(sksNode.encode(sample), nowUs);
        m.resume();
        link.handleFrame(sks);
        if (tick % 2 == 0) {
            m.pause();
            followCommands();
            const QCanBusFrame status = stamped(actuatorNode.encode(actuator), nowUs);
            m.resume();
            link.handleFrame(status);
        }
        loop.service();
        m.pause();
        records.consume([](const HostRecord &) {});
        events.consume([this](const ControlEvent &e) {
            if (e.kind == ControlEvent::Kind::Transition &&
                e.transition.to == control::ControllerState::Assisting)
                ++assists;
        });
        ++tick;
        m.resume();
    }

    void followCommands()
    {
        frames.consume([this](const FrameLogEntry &e) {
            if (!e.transmitted || e.id != devices::frame_id::ActuatorCommand)
                return;
            const QCanBusFrame f(e.id, QByteArray(reinterpret_cast<const char *>(e.data.data()), e.length));
            const devices::DecodeResult r = commandReader.decode(f, nowUs);
            if (const auto *c = std::get_if<devices::ReceivedCommand>(&r.message); r.accepted && c) {
                command = c->command;
                ++commandsSeen;
            }
        });
        const double dtS = 0.004;
        const double target = command.mode == control::ActuatorMode::Home ? 0.0 : command.targetStrokeMm;
        if (command.mode != control::ActuatorMode::Hold) {
            const double reach = command.speedLimitMmPerS * dtS;
            actuator.positionMm += std::clamp(target - actuator.positionMm, -reach, reach);
        }
        actuator.state =
            std::abs(target - actuator.positionMm) < 0.01 || command.mode == control::ActuatorMode::Hold
                ? control::ActuatorState::Holding
                : control::ActuatorState::Moving;
        actuator.linePressureMpa = 0.1 * actuator.positionMm;
        actuator.thrustN = 25.0 * actuator.positionMm;
    }
};

} // namespace

class TestControlPathAllocations : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testCounterSeesQtAndStandardAllocations()
    {
        // A passing test below means something only if Qt's malloc-based allocations count.
        Measure m;
        QByteArray payload(8, '\0');
        payload[0] = 1;
        std::vector<double> values{1.0, 2.0};
        QVERIFY2(m.count() >= 2, qPrintable(QString::number(m.count())));
    }

    void testSteadyStateAllocatesNothingPerFrame()
    {
        Rig rig;
        QCOMPARE(rig.link.state(), devices::SuitLink::State::Connected);
        {
            Measure warmUp;               // first frames of each ID fill the counter and traffic tables
            for (int i = 0; i < 500; ++i) // upright again at the end
                rig.step(warmUp);
            rig.loop.requestArm();
            for (int i = 0; i < 500; ++i) // a whole lift, assisted
                rig.step(warmUp);
        }
        QVERIFY2(rig.assists == 1, control::toString(rig.loop.lastRefusal()));
        const std::uint64_t framesBefore = rig.loop.framesHandled();
        const std::uint64_t writtenBefore = rig.loop.framesWritten();
        const int assistsBefore = rig.assists;
        Measure m;
        for (int i = 0; i < 3000; ++i) // 6 s of the suit's time: three lifts
            rig.step(m);
        const std::uint64_t allocations = m.count();
        m.pause();
        const std::uint64_t handled = rig.loop.framesHandled() - framesBefore;
        const std::uint64_t written = rig.loop.framesWritten() - writtenBefore;
        QCOMPARE(handled, std::uint64_t(4500));
        QVERIFY(written >= 3000); // a command per SKS frame, heartbeats
        QVERIFY(rig.commandsSeen > 3000);
        QVERIFY2(rig.loop.latchedFault() == control::FaultCode::None,
                 control::toString(rig.loop.latchedFault()));
        QVERIFY(rig.assists - assistsBefore >= 2);
        QVERIFY(rig.live.strokeMm.pushedCount() > 0);
        QVERIFY2(
            allocations == 0,
            qPrintable(QStringLiteral("%1 heap allocations over %2 frames handled and %3 written (%4 per "
                                      "frame handled)")
                           .arg(allocations)
                           .arg(handled)
                           .arg(written)
                           .arg(double(allocations) / double(handled), 0, 'f', 2)));
    }

    void testLinkThreadOverTheInProcessBusAllocatesNothing()
    {
        // The whole link thread, event loop included, as `sare bench control` runs it: the suit
        // writes from this thread at 500 Hz over the in-process bus; the link wakes on its
        // eventfd, reads, decodes, steps the controller and writes the command back to the
        // suit's device. Statistics (a queued signal that copies a map) are pushed out of the
        // window; everything else on that thread counts.
        devices::LinkSettings settings = devices::LinkSettings::fromConnectionString(
            QStringLiteral("inprocess:") + devices::InProcessCanBus::uniqueName());
        settings.heartbeatIntervalMs = 0;
        settings.identityIntervalMs = 0;
        settings.statisticsIntervalMs = 1'000'000;
        devices::InProcessCanDevice suit(settings.interfaceName);
        QVERIFY(suit.connectDevice());
        int commands = 0;
        connect(&suit, &QCanBusDevice::framesReceived, this, [&] {
            while (suit.framesAvailable())
                commands += suit.readFrame().frameId() == devices::frame_id::ActuatorCommand;
        });
        devices::SuitLinkThread linkThread(settings);
        devices::SuitLink *link = linkThread.link();
        MonotonicTimeSource time;
        SpscQueue<ControlEvent> events{256};
        ControlLoop loop(*link, time, ControlLoopConfig{},
                         ControlOutputs{nullptr, nullptr, nullptr, &events});
        link->setSampleSink(&loop);
        linkThread.start();
        QVERIFY(QTest::qWaitFor([&] { return link->state() == devices::SuitLink::State::Connected; }, 5000));

        devices::FrameCodec sks, actuator;
        int tick = 0;
        const auto writeSteps = [&](int steps) { // 2 ms apart, as the SKS node sends
            for (int i = 0; i < steps; ++i) {
                control::SksSample sample;
                sample.pressureKpa = 300.0 + 0.03 * double(tick % 5);
                QVERIFY(suit.writeFrame(sks.encode(sample)));
                if (tick++ % 2 == 0) {
                    control::ActuatorStatus status;
                    status.state = control::ActuatorState::Holding;
                    QVERIFY(suit.writeFrame(actuator.encode(status)));
                }
                QTest::qWait(2);
            }
        };
        const auto measureOnLink = [&](bool on) {
            std::uint64_t count = 0;
            QMetaObject::invokeMethod(
                link,
                [on, &count] {
                    sare::test::countAllocationsOnThisThread(on);
                    count = sare::test::allocationsCounted();
                },
                Qt::BlockingQueuedConnection);
            return count;
        };
        // Warm-up: counter and traffic tables filled, and a burst, because Qt's own receive queue
        // (QCanBusDevice's private list) grows to the largest batch it has been handed and then
        // stays: the window below sees the steady state, not that growth.
        writeSteps(150);
        for (int i = 0; i < 256; ++i) {
            control::SksSample sample;
            sample.pressureKpa = 300.0 + 0.03 * double(i % 5);
            QVERIFY(suit.writeFrame(sks.encode(sample)));
        }
        writeSteps(50);
        const std::uint64_t handledBefore = loop.framesHandled();
        const int commandsBefore = commands;
        const std::uint64_t start = measureOnLink(true);
        writeSteps(500);
        QVERIFY(QTest::qWaitFor([&] { return loop.framesHandled() >= handledBefore + 750; }, 5000));
        const std::uint64_t allocations = measureOnLink(false) - start;
        const std::uint64_t handled = loop.framesHandled() - handledBefore;
        linkThread.stop();
        QVERIFY(commands - commandsBefore >= 300); // the commands did reach the suit
        QVERIFY2(allocations == 0,
                 qPrintable(QStringLiteral("%1 heap allocations on the link thread over %2 frames handled")
                                .arg(allocations)
                                .arg(handled)));
    }
};

QTEST_GUILESS_MAIN(TestControlPathAllocations)
#include "tst_controlpathallocations.moc"
