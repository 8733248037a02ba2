#pragma once

// Counts heap allocations through a replaced global operator new that counts only while asked
// (the rest of a test program is unaffected). Include this header in exactly one source file of
// a test program: it defines the replacement operators.

#include <cstdlib>
#include <new>

namespace oabench::testing {
inline bool g_counting_allocations = false;
inline long g_allocations = 0;

// The allocations `f()` makes.
template <typename F>
long AllocationsOf(F&& f) {
  g_allocations = 0;
  g_counting_allocations = true;
  f();
  g_counting_allocations = false;
  return g_allocations;
}
}  // namespace oabench::testing

// None of the operators below is inlined: inlined, g++ 12 sees std::malloc beside operator delete,
// or operator new beside std::free (where a `new T` is undone), and warns of a mismatch
// (-Wmismatched-new-delete) that is not one, since this operator new is malloc.
[[gnu::noinline]] void* operator new(std::size_t size) {
  if (oabench::testing::g_counting_allocations) ++oabench::testing::g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// The nothrow form too (std::stable_sort's temporary buffer takes it): replacing only some forms
// would pair another library's new with this delete, which AddressSanitizer reports.
[[gnu::noinline]] void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (oabench::testing::g_counting_allocations) ++oabench::testing::g_allocations;
  return std::malloc(size == 0 ? 1 : size);
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
