#pragma once
// Reproducible noise for test signals: a 64-bit linear congruential generator (Knuth's MMIX
// constants) whose numbers are the same on every platform and standard library, unlike
// <random>'s distributions, so a test's golden values never move with the toolchain.

#include <cstdint>

namespace sare::test {

class SeededNoise {
public:
    explicit SeededNoise(std::uint64_t seed) : m_state(seed) {}
    std::uint64_t nextBits()
    {
        m_state = m_state * 6364136223846793005ULL + 1442695040888963407ULL;
        return m_state;
    }
    double unit() { return double(nextBits() >> 11) * 0x1.0p-53; } // uniform in [0, 1)
    double next() { return 2.0 * unit() - 1.0; }                   // uniform in [-1, 1)

private:
    std::uint64_t m_state;
};

} // namespace sare::test
