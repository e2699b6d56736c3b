#pragma once
// Reaction-latency histogram in whole microseconds: recording never allocates
// (it sits on the link thread's receive path); percentiles read it afterwards.

#include <array>
#include <cstdint>

namespace sare::sim {

class LatencyHistogram {
public:
    static constexpr int kBins = 20000; // 1 µs bins up to 20 ms; above counts in the last bin

    void record(std::int64_t latencyUs)
    {
        const std::int64_t bin = latencyUs < 0 ? 0 : (latencyUs >= kBins ? kBins - 1 : latencyUs);
        ++m_bins[std::size_t(bin)];
        ++m_count;
        if (latencyUs > m_maxUs)
            m_maxUs = latencyUs;
    }
    std::uint64_t count() const { return m_count; }
    std::int64_t maxUs() const { return m_maxUs; }
    // Smallest latency with at least `fraction` of the samples at or below it (0 if empty).
    std::int64_t percentileUs(double fraction) const;
    void merge(const LatencyHistogram &other);

private:
    std::array<std::uint32_t, kBins> m_bins{};
    std::uint64_t m_count = 0;
    std::int64_t m_maxUs = 0;
};

} // namespace sare::sim
