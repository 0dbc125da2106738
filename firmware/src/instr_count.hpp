// Instruction counting on QEMU: with `-icount shift=10` every guest instruction advances the
// virtual clock by 2^10 ns, and SysTick on the 25 MHz core clock of mps2-an385 then advances
// exactly 25.6 ticks per instruction. A call is timed by reading SYST_CVR around it; the
// fixed cost of the reads and the call is calibrated away (see calibrate()).
#pragma once

#include <cstdint>

#include "cortex_m.hpp"

namespace snarc::fw::icount {

/// SysTick ticks per instruction, times 10 (25 MHz x 1024 ns = 25.6).
constexpr std::uint32_t kTicksPerInstructionX10 = 256;

/// Ticks from reading `before` to `after` of a down-counter that reloads with `reload`.
constexpr std::uint32_t elapsed_ticks(std::uint32_t before, std::uint32_t after, std::uint32_t reload) {
  return before >= after ? before - after : before + (reload + 1u) - after;
}

/// Ticks to instructions, rounded to the nearest.
constexpr std::uint32_t ticks_to_instructions(std::uint32_t ticks) {
  return (ticks * 10u + kTicksPerInstructionX10 / 2u) / kTicksPerInstructionX10;
}

/// Runs SysTick free (full 24-bit reload, no interrupt): timings up to ~655,000 instructions.
void start_free_running();

/// Ticks spent in fn(ctx), including the fixed overhead of the measurement itself.
std::uint32_t raw_ticks(void (*fn)(void*), void* ctx);

/// Measures the overhead (an empty call) and stores it; returns it in ticks.
std::uint32_t calibrate();

/// Calibrated overhead in ticks (0 before calibrate()).
std::uint32_t overhead_ticks();

/// Instructions executed by fn(ctx), overhead removed.
std::uint32_t instructions(void (*fn)(void*), void* ctx);

/// Instructions executed by `f()` (any callable), overhead removed.
template <class F>
std::uint32_t measure_instructions(F& f) {
  return instructions([](void* p) { (*static_cast<F*>(p))(); }, &f);
}

}  // namespace snarc::fw::icount
