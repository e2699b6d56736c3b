#include "core/storage/UniformTimeGrid.h"

#include <cmath>

namespace sare::storage {

void UniformTimeGrid::add(double timeS)
{
    const std::size_t row = m_count++;
    if (row == 0) {
        m_first = m_last = timeS;
        return;
    }
    const double step = timeS - m_last;
    const double sinceFirst = timeS - m_first;
    const double i = double(row);
    const double lower = sinceFirst / (i + 0.5), upper = sinceFirst / (i - 0.5);
    const Violation here{row, timeS, m_last};
    if (row == 1) {
        m_smallestStep = m_largestStep = {step, here};
        m_lowestStepBound = {lower, here};
        m_highestStepBound = {upper, here};
    } else {
        if (step < m_smallestStep.value)
            m_smallestStep = {step, here};
        if (step > m_largestStep.value)
            m_largestStep = {step, here};
        if (lower > m_lowestStepBound.value)
            m_lowestStepBound = {lower, here};
        if (upper < m_highestStepBound.value)
            m_highestStepBound = {upper, here};
    }
    m_last = timeS;
}

double UniformTimeGrid::stepS() const
{
    return (m_last - m_first) / double(m_count - 1);
}

std::optional<UniformTimeGrid::Violation> UniformTimeGrid::violation() const
{
    const double step = stepS();
    std::optional<Violation> earliest;
    // A step off the grid is where a gap or a glitch is: named first.
    for (const Extreme *e : {&m_smallestStep, &m_largestStep}) {
        if (std::abs(e->value - step) > 0.5 * step && (!earliest || e->row.row < earliest->row))
            earliest = e->row;
    }
    if (earliest)
        return earliest;
    // A time more than half a step after its grid point, or before it.
    if (m_lowestStepBound.value > step)
        return m_lowestStepBound.row;
    if (m_highestStepBound.value < step)
        return m_highestStepBound.row;
    return std::nullopt;
}

} // namespace sare::storage
