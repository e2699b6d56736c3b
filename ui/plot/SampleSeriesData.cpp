#include "ui/plot/SampleSeriesData.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sare::ui {

namespace {
using devices::LiveSample;
std::span<const LiveSample> between(std::span<const LiveSample> s, double t0S, double t1S)
{
    const auto lo =
        std::lower_bound(s.begin(), s.end(), t0S, [](const LiveSample &a, double t) { return a.timeS < t; });
    const auto hi =
        std::upper_bound(lo, s.end(), t1S, [](double t, const LiveSample &a) { return t < a.timeS; });
    return s.subspan(std::size_t(lo - s.begin()), std::size_t(hi - lo));
}
} // namespace

void SampleSeriesData::setSource(SampleSource source)
{
    m_source = std::move(source);
    m_held.clear();
    m_held.shrink_to_fit();
    m_stale = true;
}

std::vector<LiveSample> &SampleSeriesData::held()
{
    m_source = {};
    m_stale = true;
    return m_held;
}

void SampleSeriesData::setView(double t0S, double t1S)
{
    if (t0S == m_t0S && t1S == m_t1S)
        return;
    m_t0S = t0S;
    m_t1S = t1S;
    m_stale = true;
}

void SampleSeriesData::setRectOfInterest(const QRectF &rect)
{
    setView(rect.left(), rect.right());
}

std::span<const LiveSample> SampleSeriesData::span(double t0S, double t1S) const
{
    if (m_source.window)
        return m_source.window(t0S, t1S);
    return between(m_held, t0S, t1S);
}

std::span<const LiveSample> SampleSeriesData::inView() const
{
    const std::uint64_t revision = m_source.revision ? m_source.revision() : 0;
    if (m_stale || revision != m_revision) {
        // One sample period's margin beyond each edge is enough for the line to reach the border;
        // 2 % of the span costs nothing and covers any rate.
        const double lead = 0.02 * std::max(1e-6, m_t1S - m_t0S);
        m_inView = span(m_t0S - lead, m_t1S + lead);
        m_revision = revision;
        m_stale = false;
    }
    return m_inView;
}

QRectF SampleSeriesData::boundingRect() const
{
    const auto s = inView();
    double lower = 0.0, upper = 0.0;
    if (s.empty() || !valueRange(s.front().timeS, s.back().timeS, lower, upper))
        return QRectF(0.0, 0.0, -1.0, -1.0); // invalid: nothing to scale to
    return QRectF(s.front().timeS, lower, s.back().timeS - s.front().timeS, upper - lower);
}

bool SampleSeriesData::valueRange(double t0S, double t1S, double &lower, double &upper) const
{
    lower = std::numeric_limits<double>::infinity();
    upper = -lower;
    for (const LiveSample &s : between(inView(), t0S, t1S))
        if (std::isfinite(s.value)) {
            lower = std::min(lower, s.value);
            upper = std::max(upper, s.value);
        }
    return lower <= upper;
}

double SampleSeriesData::valueAt(double timeS) const
{
    if (!std::isfinite(timeS))
        return std::numeric_limits<double>::quiet_NaN();
    const auto s = span(-std::numeric_limits<double>::infinity(), timeS);
    return s.empty() ? std::numeric_limits<double>::quiet_NaN() : s.back().value;
}

} // namespace sare::ui
