//===- counting_allocator.cpp - Counting every heap allocation ------------===//
//
// Two ways of counting, one meaning (every malloc / calloc / realloc / operator
// new of the process is counted):
// - normal builds replace the global allocation functions with counting versions
//   that forward to glibc's;
// - AddressSanitizer builds (scripts/test.sh --sanitize) must keep ASan's own
//   allocator (replacing malloc would hand it memory it did not make and blind
//   it), so they install ASan's allocation hook instead, which it calls for every
//   allocation it serves, operator new included.
//
//===----------------------------------------------------------------------===//
#include "counting_allocator.hpp"

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define RTGEN_COUNT_WITH_ASAN_HOOK 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RTGEN_COUNT_WITH_ASAN_HOOK 1
#endif
#endif

namespace {

std::atomic<std::uint64_t> g_allocations{0};

}  // namespace

#ifdef RTGEN_COUNT_WITH_ASAN_HOOK

// The sanitizer runtime's interface (<sanitizer/allocator_interface.h>, which
// only clang installs; g++'s libasan has the same function).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));

namespace {

void count_allocation(const volatile void*, std::size_t) { g_allocations.fetch_add(1, std::memory_order_relaxed); }
void ignore_free(const volatile void*) {}

// Installed before main(), so that every allocation of the tests is seen.
const bool g_hook_installed = __sanitizer_install_malloc_and_free_hooks(count_allocation, ignore_free) != 0;

}  // namespace

std::uint64_t rtgen_rt_test::heap_allocations() {
  if (!g_hook_installed) std::abort();  // counting nothing would let every test pass
  return g_allocations.load();
}

#else

extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* __libc_calloc(std::size_t count, std::size_t size);
extern "C" void* __libc_realloc(void* pointer, std::size_t size);
extern "C" void __libc_free(void* pointer);

namespace {

void* counted(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  void* p = __libc_malloc(size == 0 ? 1 : size);
  if (p == nullptr) std::abort();
  return p;
}

}  // namespace

extern "C" void* malloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t count, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
extern "C" void* realloc(void* pointer, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(pointer, size);
}
extern "C" void free(void* pointer) { __libc_free(pointer); }

void* operator new(std::size_t size) { return counted(size); }
void* operator new[](std::size_t size) { return counted(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return counted(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return counted(size); }
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }

std::uint64_t rtgen_rt_test::heap_allocations() { return g_allocations.load(); }

#endif
