// The fast controller's step() allocates nothing (operator new counted, as test_allocation).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "fast/fast_fixture.hpp"
#include "snarc/core/fast/controller.hpp"

#include "alloc_counter.hpp"

TEST(FastAllocation, StepAllocatesNothing) {
  static snarc::core::fast::Controller<2, 32> c;
  ASSERT_EQ(c.configure(snarc::test::fast::trajectory_params<32>()), snarc::core::Status::Ok);
  c.reset({0.0f, 0.7f});
  snarc::core::Vec<float, 2> u{};
  const long before = snarc::test::allocation_count().load();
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
  EXPECT_EQ(snarc::test::allocation_count().load() - before, 0);
}
