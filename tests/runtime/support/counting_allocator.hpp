//===- counting_allocator.hpp - Counting every heap allocation -*- C++ -*-===//
//
// Linking support/counting_allocator.cpp into a test executable replaces its
// global operator new / delete and malloc / calloc / realloc / free with versions
// that count every allocation (forwarding to glibc's), so a test can assert that
// a stretch of code allocates nothing. Under AddressSanitizer it counts through
// ASan's allocation hook instead (counting_allocator.cpp).
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_TESTS_RUNTIME_COUNTING_ALLOCATOR_H_
#define RTGEN_TESTS_RUNTIME_COUNTING_ALLOCATOR_H_

#include <cstdint>

namespace rtgen_rt_test {

/// Allocations made by this process so far.
std::uint64_t heap_allocations();

}  // namespace rtgen_rt_test

#endif  // RTGEN_TESTS_RUNTIME_COUNTING_ALLOCATOR_H_
