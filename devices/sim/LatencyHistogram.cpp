#include "devices/sim/LatencyHistogram.h"

#include <algorithm>
#include <cmath>

namespace sare::sim {

std::int64_t LatencyHistogram::percentileUs(double fraction) const
{
    if (m_count == 0)
        return 0;
    const double clamped = std::clamp(fraction, 0.0, 1.0);
    const auto needed = std::max<std::uint64_t>(1, std::uint64_t(std::ceil(clamped * double(m_count))));
    std::uint64_t seen = 0;
    for (int i = 0; i < kBins; ++i) {
        seen += m_bins[std::size_t(i)];
        if (seen >= needed)
            return i == kBins - 1 ? m_maxUs : i;
    }
    return m_maxUs;
}

void LatencyHistogram::merge(const LatencyHistogram &other)
{
    for (int i = 0; i < kBins; ++i)
        m_bins[std::size_t(i)] += other.m_bins[std::size_t(i)];
    m_count += other.m_count;
    m_maxUs = std::max(m_maxUs, other.m_maxUs);
}

} // namespace sare::sim
