#pragma once
// Encodes the suit's messages into CAN frames and decodes received frames back, rejecting
// and counting every frame that must not reach the controller.
//
// Counter policy (per frame ID; E-stop per ID and source node):
// - the first frame of an ID (or the first after resetCounters()) is accepted as a fresh start;
// - the same counter as the last accepted frame -> rejected, RepeatedCounter (a stale or
//   duplicated frame is never accepted);
// - a gap of up to maxLostFrames() missing frames -> accepted (the frame is fresh), the
//   missing frames are added to counters().lostFrames;
// - a larger gap -> rejected, SkippedCounter, and the counter resynchronises on it, so the
//   next consecutive frame is accepted again.
// A frame with a valid CRC and counter but a value outside its signal's [min, max] is rejected
// (OutOfRange) after its counter has been taken: it is authentic, only its content is bad.
//
// Not thread-safe: one codec per thread (the link owns one on its thread).
//
// Allocation-free once warm (DESIGN §11: nothing allocates per frame on the control path):
// decoding reads the payload in place and builds a detail string only to reject; encoding
// writes into a payload buffer of the frame ID no one else holds, which the returned frame
// shares. The first frames of each ID fill the counter tables and the buffers.

#include "core/control/FaultCode.h"
#include "devices/SuitMessages.h"
#include "devices/SuitProtocol.h"

#include <QCanBusFrame>
#include <QString>
#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <vector>

namespace sare::devices {

enum class RejectReason : std::uint8_t {
    WrongLength,
    BadCrc,
    RepeatedCounter,
    SkippedCounter,
    OutOfRange,
    UnknownId,
    UnsupportedFormat, // remote request, extended ID or CAN FD frame
};
constexpr int kRejectReasonCount = 7;
const char *toString(RejectReason reason);
// What the assist controller counts a rejected frame as (AssistController::onFrameRejected).
control::FrameRejectReason controllerRejectReason(RejectReason reason);

struct CodecCounters {
    std::uint64_t accepted = 0;
    std::uint64_t lostFrames = 0; // inferred from accepted counter gaps
    std::array<std::uint64_t, kRejectReasonCount> rejected{};
    std::uint64_t rejectedTotal() const;
    std::uint64_t rejectedFor(RejectReason reason) const { return rejected[static_cast<int>(reason)]; }
};

struct DecodeResult {
    bool accepted = false;
    RejectReason reason = RejectReason::UnknownId; // meaningful when !accepted
    QString detail;                                // why, naming frame and signal
    SuitMessage message;                           // valid when accepted
    int lostFrames = 0;                            // frames missing before this one
};

class FrameCodec {
public:
    explicit FrameCodec(int maxLostFrames = 2);

    // Encoders stamp the next counter of the frame's ID and the CRC. A value outside its
    // signal's [min, max] throws std::invalid_argument naming frame, signal and range.
    QCanBusFrame encode(const control::SksSample &sample);
    QCanBusFrame encode(const control::ActuatorCommand &command);
    QCanBusFrame encode(const control::ActuatorStatus &status);
    QCanBusFrame encode(const HostHeartbeat &heartbeat);
    QCanBusFrame encode(const EStop &stop);
    QCanBusFrame encode(const NodeIdentity &identity);
    QCanBusFrame encode(const IdentityRequest &request);

    // receivedUs is stamped into the decoded message.
    DecodeResult decode(const QCanBusFrame &frame, control::TimeUs receivedUs);

    const CodecCounters &counters() const { return m_counters; }
    void resetStatistics() { m_counters = {}; }
    // Forget the last counters seen (reconnect, node back online): next frames start fresh.
    void resetCounters() { m_rxCounters.clear(); }
    void resetCounters(std::uint32_t frameId);
    int maxLostFrames() const { return m_maxLostFrames; }

private:
    QCanBusFrame encodeValues(const CanFrameSpec &spec, std::span<const double> physical,
                              std::uint32_t counterKey);
    QByteArray &txPayload(const CanFrameSpec &spec);
    DecodeResult reject(RejectReason reason, QString detail);
    bool checkCounter(std::uint32_t key, std::uint8_t counter, const CanFrameSpec &spec,
                      DecodeResult &result);

    int m_maxLostFrames;
    CodecCounters m_counters;
    std::map<std::uint32_t, std::uint8_t> m_txCounters; // key -> next counter to send
    std::map<std::uint32_t, std::uint8_t> m_rxCounters; // key -> last accepted counter
    // Per entry of suitFrames(): a few reused buffers, so that a frame a bus still holds (not
    // yet delivered) keeps its bytes while the next one of that ID is written into another.
    static constexpr int kTxBuffers = 16; // 32 ms of commands a reader may lag by
    std::vector<std::array<QByteArray, kTxBuffers>> m_txPayloads;
};

} // namespace sare::devices
