#include "core/storage/SampleMemory.h"

#include <cstdint>
#include <sys/mman.h>

namespace sare::storage {

namespace {
constexpr std::uintptr_t kHugePageBytes = std::uintptr_t(2) << 20;
}

void reserveSamples(std::vector<double> &v, std::size_t n)
{
    v.reserve(n);
#ifdef MADV_HUGEPAGE
    // Only whole huge pages inside the block: the advice must not reach memory
    // the allocator hands to anyone else. Failure just means small pages.
    const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
    const std::uintptr_t end = begin + v.capacity() * sizeof(double);
    const std::uintptr_t first = (begin + kHugePageBytes - 1) & ~(kHugePageBytes - 1);
    const std::uintptr_t last = end & ~(kHugePageBytes - 1);
    if (last > first)
        ::madvise(reinterpret_cast<void *>(first), last - first, MADV_HUGEPAGE);
#endif
}

} // namespace sare::storage
