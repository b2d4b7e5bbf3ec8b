#include "alloc_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> g_counting{false};
std::atomic<size_t> g_count{0};
void note() {
    if (g_counting.load(std::memory_order_relaxed)) g_count.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
#define DC_COUNT_MALLOC 0
#else
#define DC_COUNT_MALLOC 1
extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void __libc_free(void*);
// glibc lets the executable interpose the C allocator; forwarding to its internal entry points
// counts every malloc, including those of the C library itself.
void* malloc(size_t n) {
    note();
    return __libc_malloc(n);
}
void* calloc(size_t n, size_t m) {
    note();
    return __libc_calloc(n, m);
}
void* realloc(void* p, size_t n) {
    note();
    return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
}
#endif

void* operator new(size_t n) {
    note();
#if DC_COUNT_MALLOC
    void* p = __libc_malloc(n ? n : 1);
#else
    void* p = std::malloc(n ? n : 1);
#endif
    if (p == nullptr) throw std::bad_alloc();
    return p;
}
void* operator new[](size_t n) { return operator new(n); }
void* operator new(size_t n, const std::nothrow_t&) noexcept {
    try {
        return operator new(n);
    } catch (...) {
        return nullptr;
    }
}
void* operator new[](size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p) noexcept {
#if DC_COUNT_MALLOC
    __libc_free(p);
#else
    std::free(p);
#endif
}
void operator delete[](void* p) noexcept { operator delete(p); }
void operator delete(void* p, size_t) noexcept { operator delete(p); }
void operator delete[](void* p, size_t) noexcept { operator delete(p); }

namespace alloc_counter {
void start() {
    g_count = 0;
    g_counting = true;
}
size_t stop() {
    g_counting = false;
    return g_count.load();
}
bool counts_malloc() { return DC_COUNT_MALLOC != 0; }
}  // namespace alloc_counter
