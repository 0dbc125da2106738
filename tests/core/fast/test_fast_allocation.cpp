// The fast controller's step() allocates nothing (operator new counted, as test_allocation).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "fast/fast_fixture.hpp"
#include "snarc/core/fast/controller.hpp"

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

TEST(FastAllocation, StepAllocatesNothing) {
  static snarc::core::fast::Controller<2, 32> c;
  ASSERT_EQ(c.configure(snarc::test::fast::trajectory_params<32>()), snarc::core::Status::Ok);
  c.reset({0.0f, 0.7f});
  snarc::core::Vec<float, 2> u{};
  const long before = g_allocations.load();
  for (int k = 0; k < 10000; ++k) {
    const double t = k * 1e-3;
    const auto r = snarc::test::fast::ref(t);
    // Also the rejection path (NaN every 100 samples) and terms().
    const float q0 = k % 100 == 7 ? std::nanf("") : static_cast<float>(r.q[0] + 0.01);
    (void)c.step(static_cast<float>(t), 1e-3f, {q0, static_cast<float>(r.q[1])},
                 {static_cast<float>(r.q[0]), static_cast<float>(r.q[1])},
                 {static_cast<float>(r.qd[0]), static_cast<float>(r.qd[1])},
                 {static_cast<float>(r.qdd[0]), static_cast<float>(r.qdd[1])}, u);
    (void)c.terms();
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}
