#include "devices/FrameCodec.h"
#include "devices/FrameLayout.h"

#include <QTest>
#include <stdexcept>

using namespace sare::devices;
using sare::control::ActuatorCommand;
using sare::control::ActuatorMode;
using sare::control::ActuatorState;
using sare::control::ActuatorStatus;
using sare::control::SksSample;

namespace {

template <typename T> T decoded(FrameCodec &rx, const QCanBusFrame &frame)
{
    const DecodeResult r = rx.decode(frame, 42);
    if (!r.accepted)
        qFatal("frame rejected: %s", qPrintable(r.detail));
    return std::get<T>(r.message);
}

std::uint8_t counterOf(const QCanBusFrame &frame)
{
    const CanFrameSpec *spec = findFrame(frame.frameId());
    return std::uint8_t(frame_layout::extractRaw(frame_layout::toWord(frame.payload()),
                                                 *spec->signalWithRole(SignalRole::Counter)));
}

QCanBusFrame withCounter(QCanBusFrame frame, int counter)
{
    const CanFrameSpec *spec = findFrame(frame.frameId());
    std::uint64_t word = frame_layout::toWord(frame.payload());
    frame_layout::insertRaw(word, *spec->signalWithRole(SignalRole::Counter), counter & 0x0F);
    frame.setPayload(frame_layout::fromWord(word, spec->dlc));
    frame_layout::resealCrc(frame);
    return frame;
}

} // namespace

class TestFrameCodec : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testSksPressureRoundTrip()
    {
        FrameCodec tx, rx;
        const QCanBusFrame f = tx.encode(SksSample{0, 287.43, 0x05});
        QCOMPARE(f.frameId(), frame_id::SksPressure);
        QCOMPARE(f.payload().size(), 5);
        const auto s = decoded<SksSample>(rx, f);
        QCOMPARE(s.pressureKpa, 287.43);
        QCOMPARE(s.sensorStatus, std::uint8_t{5});
        QCOMPARE(s.receivedUs, sare::control::TimeUs{42});
    }
    void testPressureResolutionIsOneHundredthKpa()
    {
        FrameCodec tx, rx;
        QCOMPARE(decoded<SksSample>(rx, tx.encode(SksSample{0, 210.004, 0})).pressureKpa, 210.0);
        QCOMPARE(decoded<SksSample>(rx, tx.encode(SksSample{0, 600.0, 0})).pressureKpa, 600.0);
    }
    void testActuatorCommandRoundTrip()
    {
        FrameCodec tx, rx;
        const QCanBusFrame f = tx.encode(ActuatorCommand{36.1, 120.5, ActuatorMode::Position});
        QCOMPARE(f.frameId(), frame_id::ActuatorCommand);
        const auto c = decoded<ReceivedCommand>(rx, f);
        QCOMPARE(c.command.targetStrokeMm, 36.1);
        QCOMPARE(c.command.speedLimitMmPerS, 120.5);
        QCOMPARE(c.command.mode, ActuatorMode::Position);
    }
    void testActuatorStatusRoundTripWithNegativeThrust()
    {
        FrameCodec tx, rx;
        const ActuatorStatus in{
            0,
            12.34,
            -1055.0,
            3.81,
            ActuatorState::HeartbeatLost,
            std::uint8_t(sare::control::FaultOverPressure | sare::control::FaultCommandTimeout)};
        const auto s = decoded<ActuatorStatus>(rx, tx.encode(in));
        QCOMPARE(s.positionMm, 12.34);
        QCOMPARE(s.thrustN, -1055.0);
        QCOMPARE(s.linePressureMpa, 3.81);
        QCOMPARE(s.state, ActuatorState::HeartbeatLost);
        QCOMPARE(s.faultBits, in.faultBits);
        QCOMPARE(
            decoded<ActuatorStatus>(rx, tx.encode(ActuatorStatus{0, 0, 2000, 20, ActuatorState::Fault, 63}))
                .thrustN,
            2000.0);
    }
    void testHeartbeatEStopIdentityAndRequestRoundTrip()
    {
        FrameCodec tx, rx;
        QCOMPARE(decoded<HostHeartbeat>(rx, tx.encode(HostHeartbeat{0, HostState::Armed})).state,
                 HostState::Armed);
        const auto stop =
            decoded<EStop>(rx, tx.encode(EStop{0, NodeId::Actuator, EStopReason::OverPressure}));
        QCOMPARE(stop.source, NodeId::Actuator);
        QCOMPARE(stop.reason, EStopReason::OverPressure);
        const QCanBusFrame idFrame = tx.encode(NodeIdentity{0, NodeId::Sks, 1, 2, 3, 54321, 7});
        QCOMPARE(idFrame.frameId(), 0x701u);
        const auto id = decoded<NodeIdentity>(rx, idFrame);
        QCOMPARE(id.node, NodeId::Sks);
        QCOMPARE(id.firmwareMajor, std::uint8_t{1});
        QCOMPARE(id.firmwareMinor, std::uint8_t{2});
        QCOMPARE(id.firmwarePatch, std::uint8_t{3});
        QCOMPARE(id.serialNumber, std::uint16_t{54321});
        QCOMPARE(id.hardwareRevision, std::uint8_t{7});
        QCOMPARE(decoded<IdentityRequest>(rx, tx.encode(IdentityRequest{0, kAllNodes})).targetNode,
                 kAllNodes);
        QCOMPARE(rx.counters().accepted, std::uint64_t{4});
    }
    void testEncoderCountsPerIdAndWraps()
    {
        FrameCodec tx;
        for (int i = 0; i < 20; ++i) {
            QCOMPARE(counterOf(tx.encode(SksSample{0, 300, 0})), std::uint8_t(i % 16));
            QCOMPARE(counterOf(tx.encode(ActuatorCommand{})), std::uint8_t(i % 16));
        }
    }
    void testEncoderRejectsValueOutsideRangeNamingTheSignal()
    {
        FrameCodec tx;
        try {
            tx.encode(ActuatorCommand{250.0, 10.0, ActuatorMode::Position});
            QFAIL("expected std::invalid_argument");
        } catch (const std::invalid_argument &e) {
            QVERIFY2(QString(e.what()).contains("ActuatorCommand.TargetStroke"), e.what());
            QVERIFY2(QString(e.what()).contains("[0, 200]"), e.what());
        }
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, tx.encode(SksSample{0, -1.0, 0}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, tx.encode(SksSample{0, qQNaN(), 0}));
    }
    void testRejectsWrongLength()
    {
        FrameCodec tx, rx;
        QCanBusFrame f = tx.encode(SksSample{0, 300, 0});
        f.setPayload(f.payload() + QByteArray(1, '\0'));
        const DecodeResult r = rx.decode(f, 0);
        QVERIFY(!r.accepted);
        QCOMPARE(r.reason, RejectReason::WrongLength);
        QVERIFY2(r.detail.contains("SksPressure") && r.detail.contains("expected 5"), qPrintable(r.detail));
        QCOMPARE(rx.counters().rejectedFor(RejectReason::WrongLength), std::uint64_t{1});
    }
    void testRejectsBadCrcOnAnySingleBitFlip()
    {
        FrameCodec tx;
        const QCanBusFrame good = tx.encode(ActuatorStatus{0, 10, 100, 1, ActuatorState::Moving, 0});
        for (int bit = 0; bit < 64; ++bit) {
            FrameCodec rx;
            QByteArray p = good.payload();
            p[bit / 8] = char(p[bit / 8] ^ (1 << (bit % 8)));
            const DecodeResult r = rx.decode(QCanBusFrame(good.frameId(), p), 0);
            QVERIFY2(!r.accepted && r.reason == RejectReason::BadCrc, qPrintable(QString("bit %1").arg(bit)));
        }
    }
    void testRejectsFrameMovedToAnotherIdWithSameLength()
    {
        FrameCodec tx, rx;
        const QCanBusFrame id = tx.encode(NodeIdentity{0, NodeId::Sks, 1, 0, 0, 1, 0});
        const DecodeResult r = rx.decode(QCanBusFrame(0x702, id.payload()), 0);
        QCOMPARE(r.reason, RejectReason::BadCrc);
    }
    void testRejectsRepeatedCounterAndNeverAcceptsTheStaleFrame()
    {
        FrameCodec tx, rx;
        const QCanBusFrame f = tx.encode(SksSample{0, 250, 0});
        QVERIFY(rx.decode(f, 0).accepted);
        for (int i = 0; i < 3; ++i) {
            const DecodeResult r = rx.decode(f, 0);
            QVERIFY(!r.accepted);
            QCOMPARE(r.reason, RejectReason::RepeatedCounter);
        }
        QCOMPARE(rx.counters().rejectedFor(RejectReason::RepeatedCounter), std::uint64_t{3});
        QVERIFY(rx.decode(tx.encode(SksSample{0, 251, 0}), 0).accepted); // the next one is fine
    }
    void testAcceptsSmallGapAndCountsLostFrames()
    {
        FrameCodec tx, rx(2);
        QVERIFY(rx.decode(tx.encode(SksSample{0, 250, 0}), 0).accepted);
        tx.encode(SksSample{0, 250, 0}); // lost
        tx.encode(SksSample{0, 250, 0}); // lost
        const DecodeResult r = rx.decode(tx.encode(SksSample{0, 250, 0}), 0);
        QVERIFY(r.accepted);
        QCOMPARE(r.lostFrames, 2);
        QCOMPARE(rx.counters().lostFrames, std::uint64_t{2});
        QCOMPARE(rx.counters().rejectedTotal(), std::uint64_t{0});
    }
    void testRejectsLargeGapAsSkippedCounterThenResynchronises()
    {
        FrameCodec tx, rx(2);
        const QCanBusFrame first = tx.encode(SksSample{0, 250, 0});
        QVERIFY(rx.decode(first, 0).accepted);
        const DecodeResult jump = rx.decode(withCounter(first, counterOf(first) + 4), 0); // 3 lost
        QVERIFY(!jump.accepted);
        QCOMPARE(jump.reason, RejectReason::SkippedCounter);
        QCOMPARE(rx.counters().rejectedFor(RejectReason::SkippedCounter), std::uint64_t{1});
        QVERIFY(rx.decode(withCounter(first, counterOf(first) + 5), 0).accepted);
    }
    void testCountersAreTrackedPerId()
    {
        FrameCodec tx, rx;
        const QCanBusFrame sks = tx.encode(SksSample{0, 250, 0});
        const QCanBusFrame cmd = tx.encode(ActuatorCommand{});
        QCOMPARE(counterOf(sks), counterOf(cmd));
        QVERIFY(rx.decode(sks, 0).accepted);
        QVERIFY(rx.decode(cmd, 0).accepted); // same counter value, other ID: not a repeat
    }
    void testEStopCountersAreTrackedPerSourceNode()
    {
        FrameCodec sksNode, actNode, rx;
        QVERIFY(rx.decode(sksNode.encode(EStop{0, NodeId::Sks, EStopReason::SensorFault}), 0).accepted);
        QVERIFY(
            rx.decode(actNode.encode(EStop{0, NodeId::Actuator, EStopReason::ActuatorFault}), 0).accepted);
        const QCanBusFrame again = actNode.encode(EStop{0, NodeId::Actuator, EStopReason::ActuatorFault});
        QVERIFY(rx.decode(again, 0).accepted);
        QCOMPARE(rx.decode(again, 0).reason, RejectReason::RepeatedCounter);
    }
    void testResetCountersStartsAFreshSequence()
    {
        FrameCodec tx, rx;
        const QCanBusFrame f = tx.encode(SksSample{0, 250, 0});
        QVERIFY(rx.decode(f, 0).accepted);
        rx.resetCounters(frame_id::SksPressure);
        QVERIFY(rx.decode(f, 0).accepted);
    }
    void testRejectsValueOutsideSignalRangeAfterTakingItsCounter()
    {
        FrameCodec rx;
        const CanFrameSpec &spec = *findFrame(frame_id::SksPressure);
        // raw 65000 = 650 kPa: representable in 16 bits, above the 600 kPa maximum.
        const QCanBusFrame high = frame_layout::buildFrame(spec, {65000, 0, 0, 0}, 3);
        const DecodeResult r = rx.decode(high, 0);
        QVERIFY(!r.accepted);
        QCOMPARE(r.reason, RejectReason::OutOfRange);
        QVERIFY2(r.detail.contains("Pressure") && r.detail.contains("650"), qPrintable(r.detail));
        QVERIFY(rx.decode(frame_layout::buildFrame(spec, {30000, 0, 0, 0}, 4), 0).accepted);
        QCOMPARE(rx.decode(frame_layout::buildFrame(spec, {30000, 0, 0, 0}, 4), 0).reason,
                 RejectReason::RepeatedCounter);
    }
    void testRejectsUndefinedEnumValues()
    {
        FrameCodec rx;
        const CanFrameSpec &cmd = *findFrame(frame_id::ActuatorCommand);
        QCOMPARE(rx.decode(frame_layout::buildFrame(cmd, {0, 0, 3, 0, 0}, 0), 0).reason,
                 RejectReason::OutOfRange);
        const CanFrameSpec &status = *findFrame(frame_id::ActuatorStatus);
        QCOMPARE(rx.decode(frame_layout::buildFrame(status, {0, 0, 7, 0, 0, 0, 0}, 0), 0).reason,
                 RejectReason::OutOfRange);
        QCOMPARE(rx.decode(frame_layout::buildFrame(status, {0, 0, 0, 0, 0, 64, 0}, 1), 0).reason,
                 RejectReason::OutOfRange); // fault bit 6 is not defined
    }
    void testRejectsIdentityWhoseNodeDoesNotMatchItsId()
    {
        FrameCodec rx;
        const CanFrameSpec &spec = *findFrame(frame_id::nodeIdentity(NodeId::Sks));
        const DecodeResult r = rx.decode(frame_layout::buildFrame(spec, {2, 1, 0, 0, 1, 0, 0, 0}, 0), 0);
        QCOMPARE(r.reason, RejectReason::OutOfRange);
        QVERIFY2(r.detail.contains("NodeId"), qPrintable(r.detail));
    }
    void testRejectsUnknownId()
    {
        FrameCodec rx;
        const DecodeResult r = rx.decode(QCanBusFrame(0x123, QByteArray(8, '\0')), 0);
        QCOMPARE(r.reason, RejectReason::UnknownId);
        QVERIFY2(r.detail.contains("0x123"), qPrintable(r.detail));
        QCOMPARE(rx.counters().rejectedFor(RejectReason::UnknownId), std::uint64_t{1});
    }
    void testRejectsRemoteAndExtendedFrames()
    {
        FrameCodec tx, rx;
        QCanBusFrame remote(frame_id::SksPressure, QByteArray());
        remote.setFrameType(QCanBusFrame::RemoteRequestFrame);
        QCOMPARE(rx.decode(remote, 0).reason, RejectReason::UnsupportedFormat);
        QCanBusFrame extended = tx.encode(SksSample{0, 250, 0});
        extended.setExtendedFrameFormat(true);
        QCOMPARE(rx.decode(extended, 0).reason, RejectReason::UnsupportedFormat);
        QCOMPARE(rx.counters().rejectedTotal(), std::uint64_t{2});
        QCOMPARE(rx.counters().accepted, std::uint64_t{0});
    }
};

QTEST_APPLESS_MAIN(TestFrameCodec)
#include "tst_framecodec.moc"
