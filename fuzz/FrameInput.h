#pragma once
// The byte format of the CAN frame codec fuzz inputs, shared by fuzz_frame_codec and the
// regression test that replays its finds (tests/fuzzregressions).
//
// An input is a sequence of frames, each [flags][id low][id high][length][payload...]:
//   flags bit 0  reseal the CRC (so the fuzzer gets past the CRC into counters and ranges)
//   flags bit 1  extended (29-bit) ID; bits 6-7 then become ID bits 27-28
//   flags bit 2  CAN FD        bit 3  remote request        bit 5  error frame
//   flags bit 4  resetCounters(ID) before decoding this frame
// length is taken modulo 65 (CAN FD carries up to 64 bytes) and cut to what is left.

#include "devices/FrameCodec.h"
#include "devices/FrameLayout.h"

#include <QCanBusFrame>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace sare::fuzz {

struct FuzzFrame {
    QCanBusFrame frame;
    bool resetCounters = false;
};

inline std::vector<FuzzFrame> framesFromInput(const std::uint8_t *data, std::size_t size)
{
    std::vector<FuzzFrame> frames;
    std::size_t pos = 0;
    while (pos + 4 <= size) {
        const std::uint8_t flags = data[pos];
        std::uint32_t id = data[pos + 1] | (std::uint32_t(data[pos + 2]) << 8);
        std::size_t length = data[pos + 3] % 65;
        pos += 4;
        if (length > size - pos)
            length = size - pos;
        const QByteArray payload(reinterpret_cast<const char *>(data + pos), qsizetype(length));
        pos += length;

        if (flags & 0x02)
            id |= std::uint32_t(flags & 0xC0) << 21;
        FuzzFrame f{QCanBusFrame(id, payload), (flags & 0x10) != 0};
        f.frame.setExtendedFrameFormat(flags & 0x02);
        f.frame.setFlexibleDataRateFormat(flags & 0x04);
        if (flags & 0x08)
            f.frame.setFrameType(QCanBusFrame::RemoteRequestFrame);
        else if (flags & 0x20)
            f.frame.setFrameType(QCanBusFrame::ErrorFrame);
        if (flags & 0x01) {
            const devices::CanFrameSpec *spec = devices::findFrame(f.frame.frameId());
            if (spec && spec->hasCrc())
                devices::frame_layout::resealCrc(f.frame);
        }
        frames.push_back(f);
    }
    return frames;
}

// Decodes the frames on one codec, as the link does. Returns the first broken property
// (an accepted message the encoder refuses, a rejection without a reason), if any.
inline std::optional<std::string> decodeAll(const std::vector<FuzzFrame> &frames)
{
    devices::FrameCodec codec;
    control::TimeUs now = 0;
    for (const FuzzFrame &f : frames) {
        if (f.resetCounters)
            codec.resetCounters(f.frame.frameId());
        now += 1000;
        const devices::DecodeResult result = codec.decode(f.frame, now);
        if (!result.accepted) {
            if (result.detail.isEmpty())
                return std::string("rejected frame without a reason text");
            continue;
        }
        devices::FrameCodec encoder;
        try {
            std::visit(
                [&encoder](const auto &m) {
                    using T = std::decay_t<decltype(m)>;
                    if constexpr (std::is_same_v<T, devices::ReceivedCommand>)
                        (void)encoder.encode(m.command);
                    else
                        (void)encoder.encode(m);
                },
                result.message);
        } catch (const std::invalid_argument &e) {
            return std::string("accepted frame does not re-encode: ") + e.what();
        }
    }
    (void)codec.counters().rejectedTotal();
    return std::nullopt;
}

} // namespace sare::fuzz
