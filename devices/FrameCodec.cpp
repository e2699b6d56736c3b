#include "devices/FrameCodec.h"

#include "devices/FrameLayout.h"

#include <numeric>
#include <stdexcept>

namespace sare::devices {

using control::ActuatorCommand;
using control::ActuatorMode;
using control::ActuatorState;
using control::ActuatorStatus;
using control::SksSample;

namespace {

constexpr std::uint32_t kCounterKeySourceShift = 16;

std::uint32_t counterKey(std::uint32_t frameId, std::uint8_t source = 0)
{
    return frameId | (std::uint32_t(source) << kCounterKeySourceShift);
}

const CanFrameSpec &spec(std::uint32_t id)
{
    const CanFrameSpec *f = findFrame(id);
    if (!f)
        throw std::logic_error("suit frame table has no frame " + std::to_string(id));
    return *f;
}

QString hexId(std::uint32_t id)
{
    return QStringLiteral("0x%1").arg(id, 3, 16, QLatin1Char('0'));
}

} // namespace

control::FrameRejectReason controllerRejectReason(RejectReason reason)
{
    switch (reason) {
    case RejectReason::BadCrc: return control::FrameRejectReason::Crc;
    case RejectReason::RepeatedCounter:
    case RejectReason::SkippedCounter: return control::FrameRejectReason::Counter;
    case RejectReason::WrongLength: return control::FrameRejectReason::Length;
    default: return control::FrameRejectReason::Other;
    }
}

const char *toString(RejectReason reason)
{
    switch (reason) {
    case RejectReason::WrongLength: return "wrong-length";
    case RejectReason::BadCrc: return "bad-crc";
    case RejectReason::RepeatedCounter: return "repeated-counter";
    case RejectReason::SkippedCounter: return "skipped-counter";
    case RejectReason::OutOfRange: return "out-of-range";
    case RejectReason::UnknownId: return "unknown-id";
    case RejectReason::UnsupportedFormat: return "unsupported-format";
    }
    return "unknown";
}

std::uint64_t CodecCounters::rejectedTotal() const
{
    return std::accumulate(rejected.begin(), rejected.end(), std::uint64_t{0});
}

FrameCodec::FrameCodec(int maxLostFrames)
    : m_maxLostFrames(std::clamp(maxLostFrames, 0, 14)), m_txPayloads(suitFrames().size())
{
    for (std::size_t i = 0; i < m_txPayloads.size(); ++i)
        for (QByteArray &b : m_txPayloads[i])
            b.resize(suitFrames()[i].dlc); // allocated now, not on a first send
}

QCanBusFrame FrameCodec::encodeValues(const CanFrameSpec &frame, std::span<const double> physical,
                                      std::uint32_t key)
{
    std::uint64_t word = 0;
    std::size_t next = 0;
    for (const CanSignalSpec &s : frame.signalSpecs) {
        if (s.role != SignalRole::Value)
            continue;
        if (next == physical.size())
            throw std::logic_error(std::string("encoder gives too few values for ") + frame.name);
        const double value = physical[next++];
        const auto r = frame_layout::toRaw(s, value);
        if (!frame_layout::inRange(s, value) || !r)
            throw std::invalid_argument(QStringLiteral("%1.%2 = %3 %4 is outside [%5, %6]")
                                            .arg(QLatin1String(frame.name), QLatin1String(s.name))
                                            .arg(value)
                                            .arg(QLatin1String(s.unit))
                                            .arg(s.minimum)
                                            .arg(s.maximum)
                                            .trimmed()
                                            .toStdString());
        frame_layout::insertRaw(word, s, *r);
    }
    std::uint8_t &counter = m_txCounters[key];
    if (const CanSignalSpec *c = frame.signalWithRole(SignalRole::Counter))
        frame_layout::insertRaw(word, *c, counter & 0x0F);
    counter = static_cast<std::uint8_t>((counter + 1) & 0x0F);
    QByteArray &payload = txPayload(frame);
    frame_layout::writePayload(frame, word, payload);
    return QCanBusFrame(frame.id, payload); // shares the buffer: no copy
}

QByteArray &FrameCodec::txPayload(const CanFrameSpec &frame)
{
    auto &buffers = m_txPayloads[std::size_t(&frame - suitFrames().data())];
    for (QByteArray &b : buffers)
        if (b.isDetached())
            return b;
    return buffers[0]; // all still held: writing detaches it (allocates), correct if not free
}

QCanBusFrame FrameCodec::encode(const SksSample &sample)
{
    const std::array values{sample.pressureKpa, double(sample.sensorStatus)};
    return encodeValues(spec(frame_id::SksPressure), values, counterKey(frame_id::SksPressure));
}

QCanBusFrame FrameCodec::encode(const ActuatorCommand &command)
{
    const std::array values{command.targetStrokeMm, command.speedLimitMmPerS, double(command.mode)};
    return encodeValues(spec(frame_id::ActuatorCommand), values, counterKey(frame_id::ActuatorCommand));
}

QCanBusFrame FrameCodec::encode(const ActuatorStatus &status)
{
    const std::array values{status.positionMm, status.thrustN, double(status.state), status.linePressureMpa,
                            double(status.faultBits)};
    return encodeValues(spec(frame_id::ActuatorStatus), values, counterKey(frame_id::ActuatorStatus));
}

QCanBusFrame FrameCodec::encode(const HostHeartbeat &heartbeat)
{
    const std::array values{double(heartbeat.state)};
    return encodeValues(spec(frame_id::HostHeartbeat), values, counterKey(frame_id::HostHeartbeat));
}

QCanBusFrame FrameCodec::encode(const EStop &stop)
{
    const auto source = static_cast<std::uint8_t>(stop.source);
    const std::array values{double(source), double(stop.reason)};
    return encodeValues(spec(frame_id::EStop), values, counterKey(frame_id::EStop, source));
}

QCanBusFrame FrameCodec::encode(const NodeIdentity &identity)
{
    const std::uint32_t id = frame_id::nodeIdentity(identity.node);
    const std::array values{double(identity.node),          double(identity.firmwareMajor),
                            double(identity.firmwareMinor), double(identity.firmwarePatch),
                            double(identity.serialNumber),  double(identity.hardwareRevision)};
    return encodeValues(spec(id), values, counterKey(id));
}

QCanBusFrame FrameCodec::encode(const IdentityRequest &request)
{
    const std::array values{double(request.targetNode)};
    return encodeValues(spec(frame_id::IdentityRequest), values, counterKey(frame_id::IdentityRequest));
}

void FrameCodec::resetCounters(std::uint32_t frameId)
{
    for (auto it = m_rxCounters.begin(); it != m_rxCounters.end();)
        it = (it->first & 0xFFFFu) == frameId ? m_rxCounters.erase(it) : std::next(it);
}

DecodeResult FrameCodec::reject(RejectReason reason, QString detail)
{
    ++m_counters.rejected[static_cast<int>(reason)];
    DecodeResult r;
    r.reason = reason;
    r.detail = std::move(detail);
    return r;
}

bool FrameCodec::checkCounter(std::uint32_t key, std::uint8_t counter, const CanFrameSpec &frame,
                              DecodeResult &result)
{
    const auto last = m_rxCounters.find(key);
    if (last == m_rxCounters.end()) {
        m_rxCounters[key] = counter;
        return true;
    }
    const int delta = (counter - last->second) & 0x0F;
    if (delta == 0) {
        result = reject(RejectReason::RepeatedCounter, QStringLiteral("%1 (%2): counter %3 repeated")
                                                           .arg(QLatin1String(frame.name), hexId(frame.id))
                                                           .arg(counter));
        return false;
    }
    const int lost = delta - 1;
    last->second = counter; // accepted or resynchronised
    if (lost > m_maxLostFrames) {
        result = reject(RejectReason::SkippedCounter,
                        QStringLiteral("%1 (%2): counter jumped by %3 (more than %4 lost)")
                            .arg(QLatin1String(frame.name), hexId(frame.id))
                            .arg(delta)
                            .arg(m_maxLostFrames));
        return false;
    }
    result.lostFrames = lost;
    return true;
}

DecodeResult FrameCodec::decode(const QCanBusFrame &frame, control::TimeUs receivedUs)
{
    if (frame.frameType() != QCanBusFrame::DataFrame || frame.hasExtendedFrameFormat() ||
        frame.hasFlexibleDataRateFormat())
        return reject(
            RejectReason::UnsupportedFormat,
            QStringLiteral("frame %1: not a classic 11-bit data frame").arg(hexId(frame.frameId())));
    const CanFrameSpec *f = findFrame(frame.frameId());
    if (!f)
        return reject(RejectReason::UnknownId,
                      QStringLiteral("unknown frame ID %1").arg(hexId(frame.frameId())));
    const QByteArray payload = frame.payload();
    if (payload.size() != f->dlc)
        return reject(RejectReason::WrongLength, QStringLiteral("%1 (%2): %3 data bytes, expected %4")
                                                     .arg(QLatin1String(f->name), hexId(f->id))
                                                     .arg(payload.size())
                                                     .arg(f->dlc));
    if (f->hasCrc()) {
        const auto got = static_cast<std::uint8_t>(payload[payload.size() - 1]);
        const std::uint8_t want = frame_layout::frameCrc(f->id, payload);
        if (got != want)
            return reject(RejectReason::BadCrc, QStringLiteral("%1 (%2): CRC 0x%3, computed 0x%4")
                                                    .arg(QLatin1String(f->name), hexId(f->id))
                                                    .arg(got, 2, 16, QLatin1Char('0'))
                                                    .arg(want, 2, 16, QLatin1Char('0')));
    }

    const std::uint64_t word = frame_layout::toWord(payload);
    DecodeResult result;
    if (const CanSignalSpec *c = f->signalWithRole(SignalRole::Counter)) {
        const auto source =
            f->id == frame_id::EStop ? static_cast<std::uint8_t>(word & 0xFFu) : std::uint8_t{0};
        if (!checkCounter(counterKey(f->id, source),
                          static_cast<std::uint8_t>(frame_layout::extractRaw(word, *c)), *f, result))
            return result;
    }

    // A classic frame's 64 bits hold at most 64 signals: no table can overflow this.
    std::array<double, 64> v{};
    std::size_t n = 0;
    for (const CanSignalSpec &s : f->signalSpecs) {
        if (s.role != SignalRole::Value || n == v.size())
            continue;
        const double physical = frame_layout::toPhysical(s, frame_layout::extractRaw(word, s));
        if (!frame_layout::inRange(s, physical))
            return reject(RejectReason::OutOfRange,
                          QStringLiteral("%1 (%2): %3 = %4 %5 outside [%6, %7]")
                              .arg(QLatin1String(f->name), hexId(f->id), QLatin1String(s.name))
                              .arg(physical)
                              .arg(QLatin1String(s.unit))
                              .arg(s.minimum)
                              .arg(s.maximum));
        v[n++] = physical;
    }

    switch (f->id) {
    case frame_id::SksPressure:
        result.message = SksSample{receivedUs, v[0], static_cast<std::uint8_t>(v[1])};
        break;
    case frame_id::ActuatorCommand:
        result.message =
            ReceivedCommand{receivedUs, ActuatorCommand{v[0], v[1], static_cast<ActuatorMode>(v[2])}};
        break;
    case frame_id::ActuatorStatus:
        result.message = ActuatorStatus{
            receivedUs, v[0], v[1], v[3], static_cast<ActuatorState>(v[2]), static_cast<std::uint8_t>(v[4])};
        break;
    case frame_id::HostHeartbeat:
        result.message = HostHeartbeat{receivedUs, static_cast<HostState>(v[0])};
        break;
    case frame_id::EStop:
        result.message = EStop{receivedUs, static_cast<NodeId>(v[0]), static_cast<EStopReason>(v[1])};
        break;
    case frame_id::IdentityRequest:
        result.message = IdentityRequest{receivedUs, static_cast<std::uint8_t>(v[0])};
        break;
    default: { // node identity 0x701..0x703
        const auto node = static_cast<std::uint32_t>(v[0]);
        if (f->id != frame_id::NodeIdentityBase + node)
            return reject(RejectReason::OutOfRange,
                          QStringLiteral("%1 (%2): NodeId = %3 does not match the frame ID")
                              .arg(QLatin1String(f->name), hexId(f->id))
                              .arg(node));
        result.message = NodeIdentity{receivedUs,
                                      static_cast<NodeId>(node),
                                      static_cast<std::uint8_t>(v[1]),
                                      static_cast<std::uint8_t>(v[2]),
                                      static_cast<std::uint8_t>(v[3]),
                                      static_cast<std::uint16_t>(v[4]),
                                      static_cast<std::uint8_t>(v[5])};
        break;
    }
    }
    result.accepted = true;
    ++m_counters.accepted;
    m_counters.lostFrames += static_cast<std::uint64_t>(result.lostFrames);
    return result;
}

} // namespace sare::devices
