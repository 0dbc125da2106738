// Counts heap allocations during step(): there must be none.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "core_fixture.hpp"

#include "alloc_counter.hpp"

TEST(Allocation, CounterWorks) {
  const long before = snarc::test::allocation_count().load();
  int* volatile p = new int(3);  // volatile: the new/delete pair may not be elided
  delete p;
  EXPECT_EQ(snarc::test::allocation_count().load() - before, 1);
}

TEST(Allocation, StepAllocatesNothing) {
  snarc::core::Controller<double, 2, 16> c;
  ASSERT_EQ(c.configure(snarc::test::certified_params()), snarc::core::Status::Ok);
  c.reset({0.1, 0.2});
  snarc::core::Vec<double, 2> u{};
  const long before = snarc::test::allocation_count().load();
  for (int k = 0; k < 10000; ++k) {
    const double t = k * 1e-3;
    // Also exercise the rejection path (NaN every 100 samples).
    const double q0 = k % 100 == 7 ? std::nan("") : 0.1 + 0.5 * std::sin(t);
    (void)c.step(t, 1e-3, {q0, 0.2}, {0.5 * std::sin(t), 0}, {0.5 * std::cos(t), 0}, {-0.5 * std::sin(t), 0}, u);
  }
  EXPECT_EQ(snarc::test::allocation_count().load() - before, 0);
}
