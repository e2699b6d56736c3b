#pragma once
// Bit-level helpers for the suit frames: Intel signal packing, raw <-> physical, CRC and
// counter slots. FrameCodec builds on these; tests and fault injection use them to craft
// frames the encoder would refuse (out-of-range values, wrong counters).

#include "devices/SuitProtocol.h"

#include <QByteArray>
#include <QCanBusFrame>
#include <cstdint>
#include <optional>
#include <vector>

namespace sare::devices::frame_layout {

// Payload (up to 8 bytes) as a little-endian 64-bit word: Intel signals are bit ranges of it.
std::uint64_t toWord(const QByteArray &payload);
QByteArray fromWord(std::uint64_t word, int dlc);

std::int64_t extractRaw(std::uint64_t word, const CanSignalSpec &signal); // sign-extended if signed
void insertRaw(std::uint64_t &word, const CanSignalSpec &signal, std::int64_t raw);

double toPhysical(const CanSignalSpec &signal, std::int64_t raw);
// Nearest raw value; nullopt if the value is not finite or does not fit the signal's bits.
std::optional<std::int64_t> toRaw(const CanSignalSpec &signal, double physical);
bool inRange(const CanSignalSpec &signal, double physical);

// The frame's CRC over its two ID bytes and the data bytes before the CRC byte (see SuitProtocol.h).
std::uint8_t frameCrc(std::uint32_t frameId, const QByteArray &payload);

// Writes the frame's DLC bytes of `word` into `payload` and seals the CRC byte (if the frame
// has one). The payload keeps its buffer when no one else holds it, so an encoder that reuses
// one QByteArray per frame ID does not allocate (a copy still held elsewhere, e.g. by a bus
// that has not delivered it yet, makes the write detach: correct, only not free).
void writePayload(const CanFrameSpec &spec, std::uint64_t word, QByteArray &payload);

// Builds a complete frame from raw values (one per signal, in table order); counter and CRC
// slots are overwritten with `counter` and the computed CRC.
QCanBusFrame buildFrame(const CanFrameSpec &spec, const std::vector<std::int64_t> &rawValues,
                        std::uint8_t counter);
// Recomputes the CRC byte of a frame (after a test edits the payload).
void resealCrc(QCanBusFrame &frame);

} // namespace sare::devices::frame_layout
