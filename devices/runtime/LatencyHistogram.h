#pragma once
// Reaction-latency histogram in whole microseconds. One writer (the control
// thread) records without allocating or locking; any thread may copy it at
// any time (relaxed atomics: a copy taken mid-record is off by one sample at
// most, never torn).

#include <array>
#include <atomic>
#include <cstdint>

namespace sare::runtime {

class LatencyHistogram {
public:
    static constexpr int kBins = 20000; // 1 µs bins up to 20 ms; above counts in the last bin

    LatencyHistogram() = default;
    LatencyHistogram(const LatencyHistogram &other) { *this = other; }
    LatencyHistogram &operator=(const LatencyHistogram &other);

    void record(std::int64_t latencyUs) // single writer
    {
        const std::int64_t bin = latencyUs < 0 ? 0 : (latencyUs >= kBins ? kBins - 1 : latencyUs);
        auto &b = m_bins[std::size_t(bin)];
        b.store(b.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
        m_count.store(m_count.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
        if (latencyUs > m_maxUs.load(std::memory_order_relaxed))
            m_maxUs.store(latencyUs, std::memory_order_relaxed);
    }
    std::uint64_t count() const { return m_count.load(std::memory_order_relaxed); }
    std::int64_t maxUs() const { return m_maxUs.load(std::memory_order_relaxed); }
    // Smallest latency with at least `fraction` of the samples at or below it (0 if empty).
    std::int64_t percentileUs(double fraction) const;
    void merge(const LatencyHistogram &other);
    // What was recorded since `earlier`, a copy of this histogram taken before (max stays).
    void subtract(const LatencyHistogram &earlier);

private:
    std::array<std::atomic<std::uint32_t>, kBins> m_bins{};
    std::atomic<std::uint64_t> m_count{0};
    std::atomic<std::int64_t> m_maxUs{0};
};

} // namespace sare::runtime
