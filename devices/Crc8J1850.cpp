#include "devices/Crc8J1850.h"

#include <array>

namespace sare::devices {

namespace {

constexpr std::uint8_t kPolynomial = 0x1D;

// Byte-wise table: one lookup per byte keeps the 500 Hz receive path cheap.
constexpr std::array<std::uint8_t, 256> makeTable()
{
    std::array<std::uint8_t, 256> table{};
    for (unsigned value = 0; value < 256; ++value) {
        auto crc = static_cast<std::uint8_t>(value);
        for (int bit = 0; bit < 8; ++bit)
            crc = (crc & 0x80u) ? static_cast<std::uint8_t>((crc << 1) ^ kPolynomial)
                                : static_cast<std::uint8_t>(crc << 1);
        table[value] = crc;
    }
    return table;
}

constexpr std::array<std::uint8_t, 256> kTable = makeTable();

} // namespace

std::uint8_t crc8J1850Update(std::uint8_t crcRegister, const std::uint8_t *data, std::size_t length)
{
    for (std::size_t i = 0; i < length; ++i)
        crcRegister = kTable[crcRegister ^ data[i]];
    return crcRegister;
}

std::uint8_t crc8J1850(const std::uint8_t *data, std::size_t length)
{
    return static_cast<std::uint8_t>(crc8J1850Update(kCrc8J1850Init, data, length) ^ kCrc8J1850FinalXor);
}

} // namespace sare::devices
