// Instruction counts of the soft-float library calls the controller depends on.
#pragma once

namespace snarc::fw::libm_bench {

/// Measures expf, tanhf, exp, tanh and a float multiply-add over a sweep of arguments and
/// prints mean and max instructions per call.
void run_and_report();

}  // namespace snarc::fw::libm_bench
