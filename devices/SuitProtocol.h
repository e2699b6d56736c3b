#pragma once
// The suit's CAN protocol (DESIGN §5) as one table: the single source for the frame codec,
// `sare can dbc` and the check against resources/can/sare.dbc.
//
// Classic CAN, 1 Mbit/s, 11-bit IDs, every signal little-endian (Intel, DBC "@1").
// Every periodic frame ends in a CRC byte and carries a 4-bit rolling counter.
// CRC coverage (AUTOSAR E2E style, with the frame ID as data ID): CRC-8 SAE J1850 over
//   [ID bits 0-7, ID bits 8-10, data byte 0 .. data byte DLC-2]
// i.e. the two ID bytes low byte first, then every data byte before the CRC byte (the last
// byte). Covering the ID means a frame that arrives under another ID with the same length
// fails its CRC.

#include "devices/SuitMessages.h"

#include <QString>
#include <cstdint>
#include <span>
#include <vector>

namespace sare::devices {

constexpr int kBitrateBitsPerSecond = 1'000'000;

namespace frame_id {
constexpr std::uint32_t EStop = 0x010; // highest priority: any node
constexpr std::uint32_t ActuatorCommand = 0x100;
constexpr std::uint32_t SksPressure = 0x110;
constexpr std::uint32_t ActuatorStatus = 0x120;
constexpr std::uint32_t HostHeartbeat = 0x200;
constexpr std::uint32_t NodeIdentityBase = 0x700; // + NodeId: 0x701 SKS, 0x702 ACT, 0x703 HOST
constexpr std::uint32_t IdentityRequest = 0x7F0;
constexpr std::uint32_t nodeIdentity(NodeId node)
{
    return NodeIdentityBase + static_cast<std::uint32_t>(node);
}
} // namespace frame_id

enum class SignalRole : std::uint8_t { Value, Counter, Crc };

struct ValueName {
    int value;
    const char *name;
};

struct CanSignalSpec {
    const char *name;
    int startBit; // LSB position, Intel numbering (bit 0 = byte 0 bit 0)
    int lengthBits;
    bool isSigned;
    double factor; // physical = raw * factor + offset
    double offset;
    double minimum; // physical range; outside it the decoder rejects the frame
    double maximum;
    const char *unit;
    SignalRole role;
    const char *comment;
    std::span<const ValueName> valueNames = {}; // DBC VAL_ table, empty if none
};

// Sender: a NodeId, or 0 when any node may send the frame (E-stop).
constexpr std::uint8_t kAnySender = 0;

struct CanFrameSpec {
    std::uint32_t id;
    const char *name;
    std::uint8_t sender;   // NodeId value or kAnySender
    const char *receivers; // DBC receiver list, comma-separated node names
    int dlc;
    int cycleMs;              // default period; 0 = event-driven only
    bool countsInDefaultLoad; // false for frames sent only on an event (E-stop, request)
    const char *comment;
    std::span<const CanSignalSpec> signalSpecs;

    bool hasCounter() const;
    bool hasCrc() const;
    const CanSignalSpec *signal(const char *signalName) const;
    const CanSignalSpec *signalWithRole(SignalRole role) const;
};

// Every frame of the protocol, in ID order.
std::span<const CanFrameSpec> suitFrames();
const CanFrameSpec *findFrame(std::uint32_t id); // nullptr if not a suit frame
const char *senderName(std::uint8_t sender);     // "SKS", "ACT", "HOST" or "any"

// Worst-case bits on the wire of a classic 11-bit data frame with `dlc` data bytes, stuff
// bits included, plus the 3-bit interframe space: 47 + 8n + floor((34 + 8n - 1) / 4)
// (Davis et al., "CAN schedulability analysis refuted, revisited and revised", 2007).
// 8 bytes: 135 bits = 135 µs at 1 Mbit/s.
int worstCaseFrameBits(int dlc);

struct BusLoadLine {
    const CanFrameSpec *frame;
    double ratePerSecond;
    double bitsPerSecond;
};

struct BusLoad {
    std::vector<BusLoadLine> lines;
    double bitsPerSecond = 0.0;
    double fraction = 0.0; // bitsPerSecond / bitrate
};

// Load at the default cycle times of the periodic frames (event frames excluded), worst-case
// stuffing. includeEvents adds E-stop repeating at its cycle (the busiest fault case).
BusLoad defaultBusLoad(bool includeEvents = false);

} // namespace sare::devices
