// Counting replacements of the global allocation functions, for the decoders' "no allocation
// per frame": checked by counting calls, not by reading the code. Include it in exactly one
// source file of a test executable (it defines the replacements).
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace nf::test {
inline std::atomic<std::size_t> gAllocations{0};
inline void* countedAlloc(std::size_t n) {
    gAllocations.fetch_add(1, std::memory_order_relaxed);
    return std::malloc(n == 0 ? 1 : n);
}
}  // namespace nf::test

void* operator new(std::size_t n) {
    if (void* p = nf::test::countedAlloc(n)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
    if (void* p = nf::test::countedAlloc(n)) return p;
    throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return nf::test::countedAlloc(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return nf::test::countedAlloc(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
