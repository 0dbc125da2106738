// Benchmark image for QEMU (run with -icount shift=10): calibrates the instruction counter,
// times the soft-float library, the controller step (exact and fast) for ell = 16, 32, 64 and
// the reference (double IK and table), and prints one
// "key: value" per line. Exit status 0 when the calibration holds and every step succeeded.
#include "calibration.hpp"
#include "controller_bench.hpp"
#include "instr_count.hpp"
#include "libm_bench.hpp"
#include "line.hpp"
#include "platform.hpp"
#include "reference_bench.hpp"

namespace {

using namespace snarc::fw;

// Controllers and their parameters are large: static storage, not the stack.
ExactController<16> g_c16;
ExactController<32> g_c32;
ExactController<64> g_c64;
FastController<16> g_f16;
FastController<32> g_f32;
FastController<64> g_f64;
snarc::core::ControllerParams<Scalar, kN, 16> g_p16;
snarc::core::ControllerParams<Scalar, kN, 32> g_p32;
snarc::core::ControllerParams<Scalar, kN, 64> g_p64;
ReferenceTable<kReferenceKnots> g_ref_table;

}  // namespace

extern "C" int app_main() {
  Line{}.str("snarc-fw bench: start").emit();
  icount::start_free_running();
  // The counter must match the known counts, or no other number here means anything.
  const bool calibrated = calibration::run_and_report();
  libm_bench::run_and_report();
  // The controller step per network size.
  bool steps_ok = controller_bench::run_and_report<16>(g_c16, g_p16);
  steps_ok = controller_bench::run_and_report<32>(g_c32, g_p32) && steps_ok;
  steps_ok = controller_bench::run_and_report<64>(g_c64, g_p64) && steps_ok;
  // The same for the fast variant (fixed-point RBF layer, see include/snarc/core/fast).
  steps_ok = controller_bench::run_and_report<16>(g_f16, g_p16, "fast.") && steps_ok;
  steps_ok = controller_bench::run_and_report<32>(g_f32, g_p32, "fast.") && steps_ok;
  steps_ok = controller_bench::run_and_report<64>(g_f64, g_p64, "fast.") && steps_ok;
  // The fast step over the whole path with large errors, then with the sigma cap acting.
  // (and with the row-ball weight set, for comparison).
  using controller_bench::Sweep;
  steps_ok = controller_bench::sweep_and_report<16>(g_f16, g_p16, Sweep::Path, 1) && steps_ok;
  steps_ok = controller_bench::sweep_and_report<32>(g_f32, g_p32, Sweep::Path, 1) && steps_ok;
  steps_ok = controller_bench::sweep_and_report<64>(g_f64, g_p64, Sweep::Path, 1) && steps_ok;
  steps_ok = controller_bench::sweep_and_report<32>(g_f32, g_p32, Sweep::Cap, 4) && steps_ok;
  steps_ok = controller_bench::sweep_and_report<64>(g_f64, g_p64, Sweep::Cap, 4) && steps_ok;
  steps_ok = controller_bench::sweep_and_report<32>(g_f32, g_p32, Sweep::RowBall, 4) && steps_ok;
  steps_ok = controller_bench::sweep_and_report<64>(g_f64, g_p64, Sweep::RowBall, 4) && steps_ok;
  // The reference per sample: double IK against the table.
  steps_ok = reference_bench::run_and_report(g_ref_table) && steps_ok;
  const bool ok = calibrated && steps_ok;
  Line{}.str("snarc-fw bench: ").str(ok ? "ok" : (calibrated ? "STEP FAILED" : "CALIBRATION FAILED")).emit();
  return ok ? 0 : 1;
}
