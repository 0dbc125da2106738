// Timing of a call with SysTick, and the calibration of its fixed overhead.
#include "instr_count.hpp"

namespace snarc::fw::icount {
namespace {

std::uint32_t g_overhead = 0;

// The empty workload used to measure the overhead.
__attribute__((noinline)) void empty(void*) { asm volatile("" ::: "memory"); }

}  // namespace

void start_free_running() { cm3::systick_start(cm3::kSystMask, false); }

// Not inlined, so every measurement has the same instruction path around fn.
__attribute__((noinline)) std::uint32_t raw_ticks(void (*fn)(void*), void* ctx) {
  const std::uint32_t reload = cm3::syst_rvr();
  const std::uint32_t before = cm3::syst_cvr();
  fn(ctx);
  const std::uint32_t after = cm3::syst_cvr();
  return elapsed_ticks(before, after, reload);
}

std::uint32_t calibrate() {
  g_overhead = raw_ticks(empty, nullptr);
  return g_overhead;
}

std::uint32_t overhead_ticks() { return g_overhead; }

std::uint32_t instructions(void (*fn)(void*), void* ctx) {
  const std::uint32_t ticks = raw_ticks(fn, ctx);
  return ticks_to_instructions(ticks > g_overhead ? ticks - g_overhead : 0u);
}

}  // namespace snarc::fw::icount
