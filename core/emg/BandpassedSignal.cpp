#include "core/emg/BandpassedSignal.h"

#include "core/emg/Lanes.h"

#include <cstring>

namespace sare::emg {

void BandpassedSignal::copyTo(std::size_t begin, std::span<double> out) const
{
    const double *v = m_values.data() + begin;
    if (!m_signs) {
        std::memcpy(out.data(), v, out.size() * sizeof(double));
        return;
    }
    // A word of sign bits at a time, two samples per step: their two bits
    // pick the mask that flips the sign bit of one, both or neither (the
    // Welch PSD reads every sample of the summary this way).
    using detail::LaneMask;
    constexpr long long sign = static_cast<long long>(0x8000000000000000ULL);
    const LaneMask masks[4] = {{0, 0}, {sign, 0}, {0, sign}, {sign, sign}};
    std::size_t bit = m_offset + begin;
    for (std::size_t i = 0; i < out.size();) {
        const std::uint64_t word = m_signs->word(bit >> 6) >> (bit & 63);
        const std::size_t take = std::min<std::size_t>(64 - (bit & 63), out.size() - i);
        std::size_t j = 0;
        for (; j + 2 <= take; j += 2) {
            LaneMask pair;
            std::memcpy(&pair, v + i + j, sizeof pair);
            pair ^= masks[(word >> j) & 3u];
            std::memcpy(out.data() + i + j, &pair, sizeof pair);
        }
        for (; j < take; ++j)
            out[i + j] =
                std::bit_cast<double>(std::bit_cast<std::uint64_t>(v[i + j]) ^ (((word >> j) & 1u) << 63));
        i += take;
        bit += take;
    }
}

} // namespace sare::emg
