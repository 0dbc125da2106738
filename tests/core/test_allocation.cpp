// Counts heap allocations during step(): there must be none.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "core_fixture.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

// GCC 12 reports free() in the replaced operator delete as mismatched; it is not: the
// replaced operator new allocates with malloc.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
// Global replacements that count every allocation made through operator new.
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

TEST(Allocation, CounterWorks) {
  const long before = g_allocations.load();
  int* volatile p = new int(3);  // volatile: the new/delete pair may not be elided
  delete p;
  EXPECT_EQ(g_allocations.load() - before, 1);
}

TEST(Allocation, StepAllocatesNothing) {
  snarc::core::Controller<double, 2, 16> c;
  ASSERT_EQ(c.configure(snarc::test::certified_params()), snarc::core::Status::Ok);
  c.reset({0.1, 0.2});
  snarc::core::Vec<double, 2> u{};
  const long before = g_allocations.load();
  for (int k = 0; k < 10000; ++k) {
    const double t = k * 1e-3;
    // Also exercise the rejection path (NaN every 100 samples).
    const double q0 = k % 100 == 7 ? std::nan("") : 0.1 + 0.5 * std::sin(t);
    (void)c.step(t, 1e-3, {q0, 0.2}, {0.5 * std::sin(t), 0}, {0.5 * std::cos(t), 0}, {-0.5 * std::sin(t), 0}, u);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}
