// Instruction counts of the real controller step for one network size L: the step over
// 256 samples of the reference (with a small tracking error), and its RBF layer alone.
#pragma once

#include <cstddef>
#include <cstdint>

#include "control_setup.hpp"
#include "instr_count.hpp"
#include "line.hpp"

namespace snarc::fw::controller_bench {

/// Prints "step.l<L>: mean .. max .." and "rbf.l<L>: ..." lines; false if a step failed.
template <std::size_t L>
bool run_and_report(FwController<L>& ctrl, core::ControllerParams<Scalar, kN, L>& params) {
  constexpr int kSteps = 256;
  constexpr double kTs = 1e-3;
  const Figure8 ref{};
  if (!core::ok(make_params<L>(ref, params)) || !core::ok(ctrl.configure(params))) return false;
  ScalarReference r;
  (void)reference_at(ref, 0.0, r);
  ctrl.reset(r.q);
  // Each step at a reference sample, the measurement 2 mrad off the reference.
  std::uint64_t sum = 0, rbf_sum = 0;
  std::uint32_t worst = 0, rbf_worst = 0;
  bool ok = true;
  for (int k = 0; k < kSteps; ++k) {
    const double t = k * kTs;
    (void)reference_at(ref, t, r);
    core::Vec<Scalar, kN> q = r.q, u{};
    q[0] += Scalar(0.002);
    q[1] -= Scalar(0.002);
    core::Status st = core::Status::Ok;
    auto step = [&] { st = ctrl.step(static_cast<Scalar>(t), static_cast<Scalar>(kTs), q, r.q, r.qd, r.qdd, u); };
    const std::uint32_t n = icount::measure_instructions(step);
    ok = ok && core::ok(st);
    sum += n;
    worst = n > worst ? n : worst;
    // The RBF layer alone (the dominant cost: one expf per centre).
    core::Vec<Scalar, L> sigma{};
    auto rbf = [&] { params.network.evaluate(core::RbfNetwork<Scalar, kN, L>::input(r.q, r.qd, r.qdd), sigma); };
    const std::uint32_t m = icount::measure_instructions(rbf);
    rbf_sum += m;
    rbf_worst = m > rbf_worst ? m : rbf_worst;
  }
  Line{}.str("step.l").num(L).str(": mean ").fixed(static_cast<double>(sum) / kSteps, 1).str(" max ")
      .num(worst).str(" budget ").num(84000).emit();
  Line{}.str("rbf.l").num(L).str(": mean ").fixed(static_cast<double>(rbf_sum) / kSteps, 1).str(" max ")
      .num(rbf_worst).emit();
  Line{}.str("ram.controller.l").num(L).str(": ").num(static_cast<std::int64_t>(sizeof(FwController<L>))).str(" bytes").emit();
  return ok;
}

}  // namespace snarc::fw::controller_bench
