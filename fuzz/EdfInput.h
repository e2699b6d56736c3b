#pragma once
// The byte format of the EDF fuzz inputs, shared by fuzz_edf and the regression test that
// replays its finds (tests/fuzzregressions).
//
// Inputs starting with 'E' are expanded, so that headers with many signals (kilobytes of
// header, beyond what mutation reaches) get fuzzed too: 'E', the 256-byte fixed header, one
// signal's 256 bytes in field order (label 16, transducer 80, unit 8, physical min/max 8+8,
// digital min/max 8+8, prefiltering 80, samples per record 8, reserved 32), then data. The
// signal is repeated as many times as the fixed header's signal count says (up to 2000), laid
// out field by field as EDF stores it, and the header-size field is set to match. Any other
// input is the file as it is.

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sare::fuzz {

constexpr std::size_t kFieldWidths[] = {16, 80, 8, 8, 8, 8, 8, 80, 8, 32};
constexpr int kMaxExpandedSignals = 2000;

inline std::vector<std::uint8_t> expandEdfInput(const std::uint8_t *data, std::size_t size)
{
    if (size < 1 + 512)
        return {data + 1, data + size};
    std::vector<std::uint8_t> out(data + 1, data + 257);
    int signalCount = 0;
    const char *count = reinterpret_cast<const char *>(out.data() + 252);
    const char *countEnd = count + 4;
    while (count < countEnd && *count == ' ')
        ++count;
    (void)std::from_chars(count, countEnd, signalCount);
    if (signalCount < 1 || signalCount > kMaxExpandedSignals)
        signalCount = 1;
    const std::string headerBytes = std::to_string(256 * (signalCount + 1));
    for (std::size_t i = 0; i < 8; ++i)
        out[184 + i] = i < headerBytes.size() ? std::uint8_t(headerBytes[i]) : std::uint8_t(' ');
    const std::uint8_t *signal = data + 257;
    std::size_t offset = 0;
    for (const std::size_t width : kFieldWidths) {
        for (int s = 0; s < signalCount; ++s)
            out.insert(out.end(), signal + offset, signal + offset + width);
        offset += width;
    }
    out.insert(out.end(), data + 513, data + size);
    return out;
}

// The file the reader gets for a fuzz input.
inline std::vector<std::uint8_t> edfFileFromInput(const std::uint8_t *data, std::size_t size)
{
    if (size > 0 && data[0] == 'E')
        return expandEdfInput(data, size);
    return {data, data + size};
}

} // namespace sare::fuzz
