// The simulator's inner loop allocates nothing: a 2 s and a 4 s run (series not recorded)
// make exactly the same number of heap allocations, all of them at construction.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "paper_like.hpp"
#include "snarc/sim/simulator.hpp"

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

namespace {
long allocations_for(double duration) {
  auto s = snarc::test::paper_like(duration);
  s.final_window = 1.0;
  snarc::sim::RunOptions o;
  o.record_series = false;
  const long before = g_allocations.load();
  const auto r = snarc::sim::simulate(s, 0, o);
  const long n = g_allocations.load() - before;
  EXPECT_TRUE(r.completed);
  return n;
}
}  // namespace

TEST(SimAllocation, NoAllocationPerSample) {
  const long a = allocations_for(2.0), b = allocations_for(4.0);
  EXPECT_GT(a, 0);  // the counter sees the construction
  EXPECT_EQ(a, b) << "allocations grow with the number of samples";
}
