// Allocation check of the simulator's inner loop: global operator new is replaced by a
// counting one; simulate() runs the benchmark scenario (record_series = false) for 2 s and
// for 4 s. Construction allocates the same in both, so the difference is what the extra
// 2000 samples allocated: it must be 0. Exit status 0 on success (registered with CTest).
#include <cstdio>
#include <cstdlib>
#include <new>

#include "snarc/sim/simulator.hpp"
#include "support.hpp"

namespace {
// Allocations counted while `g_counting` is set (single-threaded use).
std::size_t g_count = 0;
bool g_counting = false;

void* counted_alloc(std::size_t n, std::size_t align) {
  if (g_counting) ++g_count;
  if (n == 0) n = 1;
  void* p = align > alignof(std::max_align_t) ? std::aligned_alloc(align, (n + align - 1) / align * align)
                                               : std::malloc(n);
  return p;
}
}  // namespace

// Replaced global allocation functions: every form counts, every delete frees.
void* operator new(std::size_t n) {
  if (void* p = counted_alloc(n, 0)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = counted_alloc(n, 0)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, std::align_val_t a) {
  if (void* p = counted_alloc(n, static_cast<std::size_t>(a))) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) {
  if (void* p = counted_alloc(n, static_cast<std::size_t>(a))) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return counted_alloc(n, 0); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return counted_alloc(n, 0); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return counted_alloc(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return counted_alloc(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

namespace {
// Allocations made by one simulate() of `duration` seconds; `samples` gets the sample count.
std::size_t allocations(snarc::sim::Scenario s, double duration, std::size_t& samples, bool& completed) {
  s.duration = duration;
  s.final_window = 1.0;
  snarc::sim::RunOptions opt;
  opt.record_series = false;
  samples = static_cast<std::size_t>(duration / s.sample_period + 0.5);
  g_count = 0;
  g_counting = true;
  const snarc::sim::RunResult r = snarc::sim::simulate(s, 0, opt);
  g_counting = false;
  completed = r.completed;
  return g_count;
}

// Runs the 2 s / 4 s pair for one plant; true when the loop allocated nothing.
bool check(bool mujoco) {
  const snarc::sim::Scenario s = snarc::bench::paper_scenario(mujoco);
  std::size_t n2 = 0, n4 = 0;
  bool ok2 = false, ok4 = false;
  const std::size_t a2 = allocations(s, 2.0, n2, ok2);
  const std::size_t a4 = allocations(s, 4.0, n4, ok4);
  const std::size_t extra = a4 >= a2 ? a4 - a2 : 0;
  const bool pass = ok2 && ok4 && a4 == a2;
  std::printf("%-8s 2 s (%zu samples): %zu allocations; 4 s (%zu samples): %zu allocations; "
              "per sample in the loop: %.4f -> %s\n",
              mujoco ? "mujoco" : "analytic", n2, a2, n4, a4,
              static_cast<double>(extra) / static_cast<double>(n4 - n2), pass ? "ok" : "FAIL");
  if (!ok2 || !ok4) std::printf("  (a run did not complete)\n");
  return pass;
}
}  // namespace

int main() {
  bool pass = check(false);
  if (snarc::bench::have_mujoco()) pass = check(true) && pass;
  return pass ? EXIT_SUCCESS : EXIT_FAILURE;
}
