#pragma once
// Deterministic random numbers for the simulation: the same seed gives the same
// subject, noise and EMG on every platform (std::normal_distribution is not
// specified bit-exactly across standard libraries, so the Gaussian is ours).

#include <cmath>
#include <cstdint>
#include <numbers>

namespace sare::sim {

class SimRandom {
public:
    explicit SimRandom(std::uint64_t seed) { reseed(seed); }

    void reseed(std::uint64_t seed)
    {
        // splitmix64 expands the seed into xoshiro256** state (never all zero).
        for (auto &word : m_state) {
            seed += 0x9E3779B97F4A7C15ull;
            std::uint64_t z = seed;
            z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
            z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
            word = z ^ (z >> 31);
        }
        m_hasSpare = false;
    }

    std::uint64_t nextU64()
    {
        const std::uint64_t result = rotl(m_state[1] * 5, 7) * 9;
        const std::uint64_t t = m_state[1] << 17;
        m_state[2] ^= m_state[0];
        m_state[3] ^= m_state[1];
        m_state[1] ^= m_state[2];
        m_state[0] ^= m_state[3];
        m_state[2] ^= t;
        m_state[3] = rotl(m_state[3], 45);
        return result;
    }

    // Uniform in [0, 1).
    double uniform() { return double(nextU64() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

    // Standard normal (Box-Muller, polar form avoided so the draw count is fixed).
    double gaussian()
    {
        if (m_hasSpare) {
            m_hasSpare = false;
            return m_spare;
        }
        const double u1 = 1.0 - uniform(); // (0, 1]
        const double u2 = uniform();
        const double r = std::sqrt(-2.0 * std::log(u1));
        const double phi = 2.0 * std::numbers::pi * u2;
        m_spare = r * std::sin(phi);
        m_hasSpare = true;
        return r * std::cos(phi);
    }
    double gaussian(double mean, double sd) { return mean + sd * gaussian(); }

private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

    std::uint64_t m_state[4] = {};
    double m_spare = 0.0;
    bool m_hasSpare = false;
};

} // namespace sare::sim
