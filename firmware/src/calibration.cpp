// Calibration of the instruction counter against hand-written blocks of known length.
#include "calibration.hpp"

#include "instr_count.hpp"
#include "line.hpp"

namespace snarc::fw::calibration {

// 1000 nops then the return: 1001 instructions after the call.
__attribute__((noinline, naked)) void nops_1000(void*) {
  asm volatile(".rept 1000\n\tnop\n\t.endr\n\tbx lr\n");
}

// ldr (count), then n x (subs, bne), then bx lr: 2n + 2 instructions after the call.
__attribute__((noinline, naked)) void loop_2n(void*) {
  asm volatile(
      "ldr r1, [r0]\n"
      "1:\n\tsubs r1, r1, #1\n\tbne 1b\n"
      "bx lr\n");
}

namespace {

// One calibration line: measured instructions against the expected count.
bool report(const char* name, std::uint32_t measured, std::uint32_t expected) {
  const std::int64_t diff = static_cast<std::int64_t>(measured) - static_cast<std::int64_t>(expected);
  Line{}.str("calib.").str(name).str(": ").num(measured).str(" expected ").num(expected)
      .str(" diff ").num(diff).emit();
  return diff >= -1 && diff <= 1;
}

}  // namespace

bool run_and_report() {
  // The overhead of an empty measured call, in ticks and instructions.
  const std::uint32_t overhead = icount::calibrate();
  Line{}.str("calib.overhead_ticks: ").num(overhead).str(" = ")
      .fixed(static_cast<double>(overhead) / 25.6, 2).str(" instructions").emit();

  // Slope: ticks for 1000 nops (the empty function's bx lr cancels the nop block's).
  const std::uint32_t t_nop = icount::raw_ticks(nops_1000, nullptr);
  Line{}.str("calib.ticks_per_instruction: ")
      .fixed(static_cast<double>(t_nop - overhead) / 1000.0, 4).str(" expected 25.6000").emit();

  // Known counts: 1000 nops, and loops of 500 and 50,000 iterations (+2 each for ldr).
  bool ok = report("nop1000", icount::instructions(nops_1000, nullptr), 1000);
  std::uint32_t n = 500;
  ok = report("loop500", icount::instructions(loop_2n, &n), 2 * 500 + 1) && ok;
  n = 50000;
  ok = report("loop50000", icount::instructions(loop_2n, &n), 2 * 50000 + 1) && ok;
  return ok;
}

}  // namespace snarc::fw::calibration
