#pragma once
// Keeps a memory-mapped text file resident only around where a parser is
// reading it, front to back. Pages ahead are mapped in one call per window
// (MADV_POPULATE_READ: a page fault per 64 KiB cost as much as the parsing);
// pages left behind are dropped from the process (MADV_DONTNEED: the page
// cache keeps them, so reading one again is a minor fault). Without it the
// whole file counted in the importer's memory until the import ended: 510 MB
// for a 30-minute two-channel 10 kHz CSV, more than its decoded samples.

#include <cstddef>
#include <string_view>

namespace sare::storage {

class MappedReadWindow {
public:
    // A file up to this size is asked in whole and kept: dropping pages costs
    // more (a system call and TLB flushes per window) than its memory is worth.
    static constexpr std::size_t kWholeFileBytes = std::size_t(64) << 20;

    // `bytes` must be a read-only mapping of a file when `mapped` is true:
    // dropping pages of ordinary memory would lose them. When false, nothing is done.
    MappedReadWindow(std::string_view bytes, bool mapped, std::size_t wholeFileBytes = kWholeFileBytes);

    // The parser has read everything before `position` (a pointer into bytes).
    void reached(const char *position)
    {
        if (m_active && std::size_t(position - m_begin) >= m_next)
            advance(std::size_t(position - m_begin));
    }

private:
    void advance(std::size_t offset);

    const char *m_begin;
    std::size_t m_size;
    std::size_t m_wholeFileBytes;
    bool m_active;
    std::size_t m_populated = 0; // bytes before this offset were asked in
    std::size_t m_released = 0;  // page-aligned: bytes before this offset were dropped
    std::size_t m_next = 0;      // the next offset worth acting on
};

} // namespace sare::storage
