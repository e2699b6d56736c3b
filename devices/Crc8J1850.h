#pragma once
// CRC-8 SAE J1850: polynomial 0x1D, initial value 0xFF, final XOR 0xFF, no reflection.
// Check value: crc8J1850("123456789") == 0x4B (AUTOSAR CRC library, Crc_CalculateCRC8).

#include <cstddef>
#include <cstdint>

namespace sare::devices {

// Continues a running CRC: pass the raw register (start with kCrc8J1850Init), XOR the
// result with kCrc8J1850FinalXor at the end. Lets a caller cover data that is not contiguous.
constexpr std::uint8_t kCrc8J1850Init = 0xFF;
constexpr std::uint8_t kCrc8J1850FinalXor = 0xFF;
std::uint8_t crc8J1850Update(std::uint8_t crcRegister, const std::uint8_t *data, std::size_t length);

// Whole CRC of one contiguous block.
std::uint8_t crc8J1850(const std::uint8_t *data, std::size_t length);

} // namespace sare::devices
