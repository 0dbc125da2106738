// Counts heap allocations made through operator new, for the tests that check that a function
// allocates nothing. Include it in exactly one source file of a test executable: it replaces
// the global operator new and delete of that executable.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace snarc::test {
/// Allocations made through operator new since the program started.
inline std::atomic<long>& allocation_count() {
  static std::atomic<long> n{0};
  return n;
}
}  // namespace snarc::test

// GCC 12 reports free() in the replaced operator delete as mismatched; it is not: the
// replaced operator new allocates with malloc.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

// Global replacements that count every allocation.
void* operator new(std::size_t n) {
  snarc::test::allocation_count().fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
