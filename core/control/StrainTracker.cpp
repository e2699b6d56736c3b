#include "core/control/StrainTracker.h"

#include <algorithm>
#include <cmath>

namespace sare::control {

void StrainTracker::configure(double filterTimeConstantMs, double rateWindowMs)
{
    m_tauUs = std::max(0.0, filterTimeConstantMs * 1000.0);
    m_windowUs = TimeUs(std::llround(std::max(0.0, rateWindowMs) * 1000.0));
}

void StrainTracker::reset()
{
    m_next = 0;
    m_count = 0;
    m_filtered = m_rate = m_peak = m_trough = 0.0;
}

void StrainTracker::update(double strainPct, TimeUs now)
{
    if (m_count == 0) {
        m_filtered = strainPct;
        m_peak = m_trough = strainPct;
    } else {
        // First-order low-pass, exact for the actual sample interval.
        const double dtUs = double(std::max<TimeUs>(0, now - m_lastUs));
        const double alpha = m_tauUs > 0.0 ? 1.0 - std::exp(-dtUs / m_tauUs) : 1.0;
        m_filtered += alpha * (strainPct - m_filtered);
    }
    m_lastUs = now;
    m_peak = std::max(m_peak, m_filtered);
    m_trough = std::min(m_trough, m_filtered);

    // Oldest point at least one window back (or the oldest held) gives the slope.
    const Point *reference = nullptr;
    for (int i = 0; i < m_count; ++i) {
        const Point &p = m_history[(m_next - 1 - i + kHistory) % kHistory];
        reference = &p;
        if (now - p.timeUs >= m_windowUs)
            break;
    }
    if (reference && now > reference->timeUs)
        m_rate = (m_filtered - reference->strainPct) * 1e6 / double(now - reference->timeUs);
    else
        m_rate = 0.0;

    m_history[m_next] = Point{now, m_filtered};
    m_next = (m_next + 1) % kHistory;
    m_count = std::min(m_count + 1, kHistory);
}

} // namespace sare::control
