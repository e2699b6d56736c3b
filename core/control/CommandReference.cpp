#include "core/control/CommandReference.h"

#include <algorithm>
#include <cmath>

namespace sare::control {

void CommandReference::issued(const ActuatorCommand &command, TimeUs issuedUs)
{
    if (m_count == kCapacity) {
        apply(m_pending[std::size_t(m_first)]);
        m_first = (m_first + 1) % kCapacity;
        --m_count;
    }
    // Bus times never go back: a command cannot reach the node before the one written before it.
    TimeUs busUs = issuedUs;
    if (m_count > 0)
        busUs = std::max(busUs, m_pending[std::size_t((m_first + m_count - 1) % kCapacity)].busUs);
    m_pending[std::size_t((m_first + m_count) % kCapacity)] = Pending{command, busUs};
    ++m_count;
}

void CommandReference::sent(TimeUs busUs)
{
    if (m_count == 0)
        return;
    Pending &newest = m_pending[std::size_t((m_first + m_count - 1) % kCapacity)];
    newest.busUs = std::max(newest.busUs, busUs);
}

std::optional<double> CommandReference::strokeAt(TimeUs timeUs, double actualMm)
{
    while (m_count > 0 && m_pending[std::size_t(m_first)].busUs <= timeUs) {
        apply(m_pending[std::size_t(m_first)]);
        m_first = (m_first + 1) % kCapacity;
        --m_count;
    }
    if (!m_following) {
        m_lastActualMm = actualMm;
        return std::nullopt;
    }
    advanceTo(timeUs);
    m_lastActualMm = actualMm;
    return m_strokeMm;
}

void CommandReference::apply(const Pending &pending)
{
    if (pending.command.mode != ActuatorMode::Position) {
        m_following = false;
        return;
    }
    if (m_following) {
        advanceTo(pending.busUs);
    } else {
        // From another mode the node starts where it was; before any status, from the target.
        m_strokeMm = m_lastActualMm.value_or(pending.command.targetStrokeMm);
        m_timeUs = pending.busUs;
        m_following = true;
    }
    m_command = pending.command;
}

void CommandReference::advanceTo(TimeUs timeUs)
{
    if (timeUs <= m_timeUs)
        return;
    const double speed =
        std::isfinite(m_command.speedLimitMmPerS) ? std::max(m_command.speedLimitMmPerS, 0.0) : 0.0;
    const double reach = speed * double(timeUs - m_timeUs) * 1e-6;
    const double error = m_command.targetStrokeMm - m_strokeMm;
    m_strokeMm += std::copysign(std::min(std::abs(error), reach), error);
    m_timeUs = timeUs;
}

} // namespace sare::control
