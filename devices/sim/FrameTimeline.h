#pragma once
// Simulated send times of the frames the host's sample sink will see, in bus
// order (TCP and the virtualcan relay keep the order of one sender). The
// simulated suit pushes a time as it writes each such frame; the host pops one
// per sink callback and uses it as "now", so in fast mode every sample, status
// and timeout is judged at the simulated time the frame was sent, even when the
// suit has run a few milliseconds ahead. Single producer, single consumer,
// lock-free.

#include "core/control/SuitSignals.h"

#include <atomic>
#include <cstdint>
#include <vector>

namespace sare::sim {

class FrameTimeline {
public:
    explicit FrameTimeline(std::size_t capacity = 1u << 16) : m_times(capacity) {}

    bool push(control::TimeUs timeUs)
    {
        const std::uint64_t head = m_head.load(std::memory_order_relaxed);
        if (head - m_tail.load(std::memory_order_acquire) >= m_times.size())
            return false;
        m_times[head % m_times.size()] = timeUs;
        m_head.store(head + 1, std::memory_order_release);
        return true;
    }
    bool pop(control::TimeUs &timeUs)
    {
        const std::uint64_t tail = m_tail.load(std::memory_order_relaxed);
        if (tail == m_head.load(std::memory_order_acquire))
            return false;
        timeUs = m_times[tail % m_times.size()];
        m_tail.store(tail + 1, std::memory_order_release);
        return true;
    }
    std::uint64_t pending() const { return m_head.load() - m_tail.load(); }

private:
    std::vector<control::TimeUs> m_times;
    std::atomic<std::uint64_t> m_head{0};
    std::atomic<std::uint64_t> m_tail{0};
};

} // namespace sare::sim
