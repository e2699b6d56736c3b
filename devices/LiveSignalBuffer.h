#pragma once
// Hands live samples from the link thread to the GUI without locks.
//
// One producer (the thread that decodes frames) pushes (time, value) pairs;
// one consumer (the GUI's refresh timer) drains whatever arrived since its
// last read. The producer never waits: when the consumer falls more than the
// capacity behind, the oldest samples are dropped for the consumer (and
// counted), so a frozen GUI can never stall control.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sare::devices {

struct LiveSample {
    double timeS = 0.0;
    double value = 0.0;
};

class LiveSignalBuffer {
public:
    // capacity is rounded up to a power of two
    explicit LiveSignalBuffer(std::size_t capacity = 1u << 16)
    {
        std::size_t c = 1;
        while (c < capacity)
            c <<= 1;
        m_slots = std::vector<Slot>(c);
        m_mask = c - 1;
    }

    LiveSignalBuffer(const LiveSignalBuffer &) = delete;
    LiveSignalBuffer &operator=(const LiveSignalBuffer &) = delete;

    // Producer side.
    void push(double timeS, double value)
    {
        const std::uint64_t head = m_head.load(std::memory_order_relaxed);
        // Orders the previous push's head store before this push's slot writes.
        std::atomic_thread_fence(std::memory_order_release);
        Slot &slot = m_slots[head & m_mask];
        slot.timeS.store(timeS, std::memory_order_relaxed);
        slot.value.store(value, std::memory_order_relaxed);
        m_head.store(head + 1, std::memory_order_release);
    }

    // Consumer side: appends every sample pushed since the previous call.
    // Returns the number appended.
    std::size_t drainInto(std::vector<LiveSample> &out)
    {
        const std::uint64_t head = m_head.load(std::memory_order_acquire);
        std::uint64_t tail = m_tail;
        const std::uint64_t capacity = m_mask + 1;
        if (head - tail > capacity) {
            m_dropped += head - tail - capacity;
            tail = head - capacity;
        }
        const std::size_t first = out.size();
        for (std::uint64_t i = tail; i < head; ++i) {
            const Slot &slot = m_slots[i & m_mask];
            out.push_back(
                {slot.timeS.load(std::memory_order_relaxed), slot.value.load(std::memory_order_relaxed)});
        }
        // Anything the producer overwrote while we copied is no longer valid. The fence keeps
        // the slot loads above before the head load below (seqlock reader); pairing with the
        // producer's fence, a slot write we saw means its push's head is seen too, except for
        // the one push that may be under way: hence the margin of one slot.
        std::atomic_thread_fence(std::memory_order_acquire);
        const std::uint64_t headAfter = m_head.load(std::memory_order_relaxed);
        if (headAfter + kInFlightMargin - tail > capacity) {
            const std::uint64_t overwritten = headAfter + kInFlightMargin - tail - capacity;
            const std::size_t drop = std::size_t(std::min<std::uint64_t>(overwritten, head - tail));
            out.erase(out.begin() + std::ptrdiff_t(first), out.begin() + std::ptrdiff_t(first + drop));
            m_dropped += drop;
        }
        m_tail = head;
        return out.size() - first;
    }

    std::uint64_t droppedForConsumer() const { return m_dropped; }
    std::uint64_t pushedCount() const { return m_head.load(std::memory_order_acquire); }

private:
    static constexpr std::uint64_t kInFlightMargin = 1; // the push that may be under way
    // Relaxed atomics: a slot the producer overwrites while the consumer
    // copies it is detected by the head check and discarded, not torn UB.
    struct Slot {
        std::atomic<double> timeS{0.0};
        std::atomic<double> value{0.0};
    };
    std::vector<Slot> m_slots;
    std::uint64_t m_mask = 0;
    std::atomic<std::uint64_t> m_head{0};
    std::uint64_t m_tail = 0;    // consumer only
    std::uint64_t m_dropped = 0; // consumer only
};

} // namespace sare::devices
