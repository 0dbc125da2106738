// The simulator's inner loop allocates nothing: a 2 s and a 4 s run (series not recorded)
// make exactly the same number of heap allocations, all of them at construction.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "paper_like.hpp"
#include "snarc/sim/simulator.hpp"

#include "alloc_counter.hpp"

namespace {
long allocations_for(double duration) {
  auto s = snarc::test::paper_like(duration);
  s.final_window = 1.0;
  snarc::sim::RunOptions o;
  o.record_series = false;
  const long before = snarc::test::allocation_count().load();
  const auto r = snarc::sim::simulate(s, 0, o);
  const long n = snarc::test::allocation_count().load() - before;
  EXPECT_TRUE(r.completed);
  return n;
}
}  // namespace

TEST(SimAllocation, NoAllocationPerSample) {
  // The first run stores its network design in the construction cache (a few allocations
  // once per process, sim/network_cache.hpp); both measured runs then reuse it.
  (void)allocations_for(1.0);
  const long a = allocations_for(2.0), b = allocations_for(4.0);
  EXPECT_GT(a, 0);  // the counter sees the construction
  EXPECT_EQ(a, b) << "allocations grow with the number of samples";
}
