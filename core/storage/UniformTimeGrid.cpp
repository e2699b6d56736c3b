#include "core/storage/UniformTimeGrid.h"

#include <cmath>

namespace sare::storage {

namespace {

// > 0 when o -> a -> b turns left.
template <class P> double cross(const P &o, const P &a, const P &b)
{
    return (a.x - o.x) * (b.residual - o.residual) - (a.residual - o.residual) * (b.x - o.x);
}

} // namespace

void UniformTimeGrid::add(double timeS)
{
    const std::size_t row = m_count++;
    if (row == 0) {
        m_first = m_last = timeS;
        m_upper.push_back({0.0, 0.0, {0, timeS, timeS}});
        m_lower.push_back(m_upper.back());
        return;
    }
    const double step = timeS - m_last;
    const Violation here{row, timeS, m_last};
    if (row == 1) {
        m_referenceStep = step;
        m_smallest = m_largest = {step, here};
    } else if (step < m_smallest.step) {
        m_smallest = {step, here};
    } else if (step > m_largest.step) {
        m_largest = {step, here};
    }
    const Point p{double(row), timeS - m_first - double(row) * m_referenceStep, here};
    extend(m_upper, p, 1.0);
    extend(m_lower, p, -1.0);
    m_last = timeS;
}

// Andrew's monotone chain, one side: rows arrive in order, so each point is
// pushed once and popped at most once (amortised constant time per row).
void UniformTimeGrid::extend(std::vector<Point> &hull, const Point &p, double side)
{
    while (hull.size() >= 2 && side * cross(hull[hull.size() - 2], hull.back(), p) >= 0.0)
        hull.pop_back();
    hull.push_back(p);
}

double UniformTimeGrid::stepS() const
{
    return (m_last - m_first) / double(m_count - 1);
}

std::optional<UniformTimeGrid::Violation> UniformTimeGrid::violation() const
{
    const double step = stepS();
    const double tolerance = 0.5 * step;
    std::optional<Violation> earliest;
    auto consider = [&](const Violation &v) {
        if (!earliest || v.row < earliest->row)
            earliest = v;
    };
    // A step off the grid is where a gap or a glitch is: named first.
    for (const Step *s : {&m_smallest, &m_largest}) {
        if (std::abs(s->step - step) > tolerance)
            consider(s->row);
    }
    if (earliest)
        return earliest;
    // A time's distance from first + i x step, from its residual.
    const double slope = step - m_referenceStep;
    const Point *highest = nullptr, *lowest = nullptr;
    for (const Point &p : m_upper) {
        if (!highest || p.residual - p.x * slope > highest->residual - highest->x * slope)
            highest = &p;
    }
    for (const Point &p : m_lower) {
        if (!lowest || p.residual - p.x * slope < lowest->residual - lowest->x * slope)
            lowest = &p;
    }
    if (highest->residual - highest->x * slope > tolerance)
        consider(highest->row);
    if (lowest->residual - lowest->x * slope < -tolerance)
        consider(lowest->row);
    return earliest;
}

} // namespace sare::storage
