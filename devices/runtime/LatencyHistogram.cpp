#include "devices/runtime/LatencyHistogram.h"

#include <algorithm>
#include <cmath>

namespace sare::runtime {

LatencyHistogram &LatencyHistogram::operator=(const LatencyHistogram &other)
{
    if (this == &other)
        return *this;
    std::uint64_t total = 0;
    for (int i = 0; i < kBins; ++i) {
        const std::uint32_t n = other.m_bins[std::size_t(i)].load(std::memory_order_relaxed);
        m_bins[std::size_t(i)].store(n, std::memory_order_relaxed);
        total += n;
    }
    m_count.store(total, std::memory_order_relaxed); // consistent with the bins just copied
    m_maxUs.store(other.maxUs(), std::memory_order_relaxed);
    return *this;
}

std::int64_t LatencyHistogram::percentileUs(double fraction) const
{
    const std::uint64_t n = count();
    if (n == 0)
        return 0;
    const double clamped = std::clamp(fraction, 0.0, 1.0);
    const auto needed = std::max<std::uint64_t>(1, std::uint64_t(std::ceil(clamped * double(n))));
    std::uint64_t seen = 0;
    for (int i = 0; i < kBins; ++i) {
        seen += m_bins[std::size_t(i)].load(std::memory_order_relaxed);
        if (seen >= needed)
            return i == kBins - 1 ? maxUs() : i;
    }
    return maxUs();
}

void LatencyHistogram::merge(const LatencyHistogram &other)
{
    for (int i = 0; i < kBins; ++i)
        m_bins[std::size_t(i)].fetch_add(other.m_bins[std::size_t(i)].load(std::memory_order_relaxed),
                                         std::memory_order_relaxed);
    m_count.fetch_add(other.count(), std::memory_order_relaxed);
    m_maxUs.store(std::max(maxUs(), other.maxUs()), std::memory_order_relaxed);
}

void LatencyHistogram::subtract(const LatencyHistogram &earlier)
{
    std::uint64_t total = 0;
    for (int i = 0; i < kBins; ++i) {
        const std::uint32_t now = m_bins[std::size_t(i)].load(std::memory_order_relaxed);
        const std::uint32_t then = earlier.m_bins[std::size_t(i)].load(std::memory_order_relaxed);
        const std::uint32_t left = now > then ? now - then : 0;
        m_bins[std::size_t(i)].store(left, std::memory_order_relaxed);
        total += left;
    }
    m_count.store(total, std::memory_order_relaxed);
}

} // namespace sare::runtime
