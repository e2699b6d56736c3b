#pragma once
// A bounded single-producer/single-consumer queue that never blocks and never
// allocates after construction (docs/architecture.md, "Rings"). The producer
// is the control thread; when the consumer has fallen a whole capacity behind,
// tryPush() refuses the newest item and counts it, so the producer's timing
// never depends on the consumer. Consumers turn the count into an annotated
// gap: nothing is lost silently.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace sare::runtime {

template <typename T> class SpscQueue {
    static_assert(std::is_trivially_copyable_v<T>, "items are copied without construction");

public:
    explicit SpscQueue(std::size_t capacity)
    {
        std::size_t c = 1;
        while (c < capacity)
            c <<= 1;
        m_slots.resize(c);
        m_mask = c - 1;
    }
    SpscQueue(const SpscQueue &) = delete;
    SpscQueue &operator=(const SpscQueue &) = delete;

    // Producer. False (and counted) when full.
    bool tryPush(const T &item)
    {
        const std::uint64_t head = m_head.load(std::memory_order_relaxed);
        if (head - m_tail.load(std::memory_order_acquire) > m_mask) {
            m_dropped.fetch_add(1, std::memory_order_relaxed);
            return false;
        }
        m_slots[head & m_mask] = item;
        m_head.store(head + 1, std::memory_order_release);
        return true;
    }

    // Consumer: calls f(item) for everything pushed so far, at most maxItems; returns the count.
    template <typename F> std::size_t consume(F &&f, std::size_t maxItems = SIZE_MAX)
    {
        const std::uint64_t tail = m_tail.load(std::memory_order_relaxed);
        const std::uint64_t head = m_head.load(std::memory_order_acquire);
        std::uint64_t n = head - tail;
        if (n > maxItems)
            n = maxItems;
        for (std::uint64_t i = 0; i < n; ++i)
            f(m_slots[(tail + i) & m_mask]);
        m_tail.store(tail + n, std::memory_order_release);
        return std::size_t(n);
    }

    std::size_t capacity() const { return m_mask + 1; }
    // Either side; exact only on the consumer's side.
    std::size_t size() const
    {
        return std::size_t(m_head.load(std::memory_order_acquire) - m_tail.load(std::memory_order_acquire));
    }
    std::uint64_t pushed() const { return m_head.load(std::memory_order_acquire); }
    std::uint64_t dropped() const { return m_dropped.load(std::memory_order_relaxed); }

private:
    std::vector<T> m_slots;
    std::uint64_t m_mask = 0;
    alignas(64) std::atomic<std::uint64_t> m_head{0};
    alignas(64) std::atomic<std::uint64_t> m_tail{0};
    std::atomic<std::uint64_t> m_dropped{0};
};

} // namespace sare::runtime
