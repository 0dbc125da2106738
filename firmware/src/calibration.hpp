// Workloads with a known instruction count, used to check the SysTick instruction counter.
#pragma once

#include <cstdint>

namespace snarc::fw::calibration {

/// Exactly 1000 `nop`s, then the return (bx lr). The calibrated overhead already contains
/// one return (the empty function's), so the expected count is 1000.
void nops_1000(void*);

/// ldr of the count n = *static_cast<uint32_t*>(ctx), n iterations of `subs; bne`, bx lr:
/// 2n + 2 instructions, 2n + 1 after the overhead.
void loop_2n(void* ctx);

/// Prints the calibration lines and returns false when a known count is missed by > 1.
bool run_and_report();

}  // namespace snarc::fw::calibration
