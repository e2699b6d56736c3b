// Counting replacements of the heap functions for tst_controlpathallocations (linked into that
// executable only). operator new/delete are replaced, and so are malloc and its family: Qt's
// containers (QByteArray, QList, QString) allocate with malloc, not operator new, so counting new
// alone would miss the allocations that matter. Under ASan or TSan, which own malloc, the
// sanitizer's allocator hook counts instead.
#include "tests/devices/CountingAllocator.h"

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SARE_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define SARE_SANITIZED 1
#endif
#endif

namespace {

thread_local bool t_counting = false; // static TLS of the executable: reading it never allocates
std::atomic<std::uint64_t> g_allocations{0};

void countAllocation()
{
    if (t_counting)
        g_allocations.fetch_add(1, std::memory_order_relaxed);
}

} // namespace

#ifdef SARE_SANITIZED
// Declared here: GCC ships the runtime function but not its header (allocator_interface.h).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void *,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void *));
namespace {
void onMalloc(const volatile void *, std::size_t)
{
    countAllocation();
}
void onFree(const volatile void *) {}
const int g_hooks = __sanitizer_install_malloc_and_free_hooks(onMalloc, onFree);
} // namespace
#else
extern "C" {
void *__libc_malloc(std::size_t size);
void *__libc_calloc(std::size_t count, std::size_t size);
void *__libc_realloc(void *p, std::size_t size);
void *__libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void *p);

// Interposed for the whole process (the executable's definitions come first); glibc's
// allocator does the work.
void *malloc(std::size_t size) noexcept
{
    countAllocation();
    return __libc_malloc(size);
}
void *calloc(std::size_t count, std::size_t size) noexcept
{
    countAllocation();
    return __libc_calloc(count, size);
}
void *realloc(void *p, std::size_t size) noexcept
{
    countAllocation();
    return __libc_realloc(p, size);
}
void *memalign(std::size_t alignment, std::size_t size) noexcept
{
    countAllocation();
    return __libc_memalign(alignment, size);
}
void *aligned_alloc(std::size_t alignment, std::size_t size) noexcept
{
    countAllocation();
    return __libc_memalign(alignment, size);
}
int posix_memalign(void **out, std::size_t alignment, std::size_t size) noexcept
{
    countAllocation();
    void *p = __libc_memalign(alignment, size);
    if (!p)
        return ENOMEM;
    *out = p;
    return 0;
}
void free(void *p) noexcept
{
    __libc_free(p);
}
}

namespace {
void *allocate(std::size_t size)
{
    countAllocation();
    if (void *p = __libc_malloc(size ? size : 1))
        return p;
    throw std::bad_alloc();
}
void *allocateAligned(std::size_t size, std::align_val_t alignment)
{
    countAllocation();
    if (void *p = __libc_memalign(std::size_t(alignment), size ? size : 1))
        return p;
    throw std::bad_alloc();
}
} // namespace

void *operator new(std::size_t size)
{
    return allocate(size);
}
void *operator new[](std::size_t size)
{
    return allocate(size);
}
void *operator new(std::size_t size, const std::nothrow_t &) noexcept
{
    countAllocation();
    return __libc_malloc(size ? size : 1);
}
void *operator new[](std::size_t size, const std::nothrow_t &) noexcept
{
    countAllocation();
    return __libc_malloc(size ? size : 1);
}
void *operator new(std::size_t size, std::align_val_t alignment)
{
    return allocateAligned(size, alignment);
}
void *operator new[](std::size_t size, std::align_val_t alignment)
{
    return allocateAligned(size, alignment);
}
void operator delete(void *p) noexcept
{
    __libc_free(p);
}
void operator delete[](void *p) noexcept
{
    __libc_free(p);
}
void operator delete(void *p, std::size_t) noexcept
{
    __libc_free(p);
}
void operator delete[](void *p, std::size_t) noexcept
{
    __libc_free(p);
}
void operator delete(void *p, std::align_val_t) noexcept
{
    __libc_free(p);
}
void operator delete[](void *p, std::align_val_t) noexcept
{
    __libc_free(p);
}
void operator delete(void *p, std::size_t, std::align_val_t) noexcept
{
    __libc_free(p);
}
void operator delete[](void *p, std::size_t, std::align_val_t) noexcept
{
    __libc_free(p);
}
#endif

namespace sare::test {

void countAllocationsOnThisThread(bool on)
{
    t_counting = on;
}

std::uint64_t allocationsCounted()
{
    return g_allocations.load();
}

} // namespace sare::test
