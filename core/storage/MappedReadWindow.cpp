#include "core/storage/MappedReadWindow.h"

#include <algorithm>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace sare::storage {

namespace {

// Ahead: enough that one madvise call serves many rows; behind: kept, so an
// error message quoting the current line never faults a page back in.
constexpr std::size_t kAheadBytes = 16u << 20;
constexpr std::size_t kBehindBytes = 1u << 20;

std::size_t pageSize()
{
#if defined(__linux__)
    static const auto size = std::size_t(::sysconf(_SC_PAGESIZE));
    return size;
#else
    return 4096;
#endif
}

} // namespace

// A mapping starts on a page boundary, so offsets rounded down to a page
// never reach before it; anything else is never touched.
MappedReadWindow::MappedReadWindow(std::string_view bytes, bool mapped, std::size_t wholeFileBytes)
    : m_begin(bytes.data()), m_size(bytes.size()), m_wholeFileBytes(wholeFileBytes),
      m_active(mapped && reinterpret_cast<std::uintptr_t>(bytes.data()) % pageSize() == 0 && !bytes.empty())
{
    if (m_active)
        advance(0);
}

void MappedReadWindow::advance(std::size_t offset)
{
#if defined(__linux__)
    char *const base = const_cast<char *>(m_begin);
    const std::size_t page = pageSize();
    const std::size_t ahead = m_size <= m_wholeFileBytes ? m_size : std::min(m_size, offset + kAheadBytes);
    if (ahead > m_populated) {
#ifdef MADV_POPULATE_READ
        const std::size_t from = m_populated & ~(page - 1);
        ::madvise(base + from, ahead - from, MADV_POPULATE_READ); // a hint: failure only costs page faults
#endif
        m_populated = ahead;
    }
    if (m_size > m_wholeFileBytes && offset > kBehindBytes) {
        const std::size_t to = (offset - kBehindBytes) & ~(page - 1);
        if (to > m_released) {
            ::madvise(base + m_released, to - m_released, MADV_DONTNEED);
            m_released = to;
        }
    }
#endif
    m_next = offset + kAheadBytes / 2;
    if (m_next >= m_size || m_size <= m_wholeFileBytes)
        m_active = false; // everything is asked in; what is left behind goes with the mapping
}

} // namespace sare::storage
