#pragma once
// Counts heap allocations (every malloc-family call and operator new) made on the threads that
// switch counting on; see CountingAllocator.cpp. For allocation tests only: link it into the
// one test executable that needs it, never into a library.

#include <cstdint>

namespace sare::test {

void countAllocationsOnThisThread(bool on);
std::uint64_t allocationsCounted(); // all threads, since the start of the process

// Counts the allocations of this thread while it lives.
class Measure {
public:
    Measure() : m_start(allocationsCounted()) { countAllocationsOnThisThread(true); }
    ~Measure() { countAllocationsOnThisThread(false); }
    Measure(const Measure &) = delete;
    Measure &operator=(const Measure &) = delete;
    std::uint64_t count() const { return allocationsCounted() - m_start; }
    void pause() { countAllocationsOnThisThread(false); }
    void resume() { countAllocationsOnThisThread(true); }

private:
    std::uint64_t m_start;
};

} // namespace sare::test
