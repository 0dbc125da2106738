// Instruction counts of the real controller step for one network size L: the step over
// 256 samples of the reference (with a small tracking error), and its RBF layer alone; for
// the fast variant also the step over a whole period of the path with large errors, with and
// without the sigma cap acting.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "control_setup.hpp"
#include "instr_count.hpp"
#include "line.hpp"

namespace snarc::fw::controller_bench {

/// Prints "<prefix>step.l<L>: mean .. max .." (and for the exact controller "rbf.l<L>: ...")
/// lines; false if a step failed. C is ExactController<L> or FastController<L>.
template <std::size_t L, class C>
bool run_and_report(C& ctrl, core::ControllerParams<Scalar, kN, L>& params, const char* prefix = "") {
  constexpr bool kExact = std::is_same_v<C, ExactController<L>>;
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
  std::uint64_t active_sum = 0;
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
    // The RBF layer alone (exact: one expf per centre; fast: the fixed-point layer).
    std::uint32_t m = 0;
    if constexpr (kExact) {
      // As Controller::step evaluates it: 1 / lambda_k^2 precomputed (at reset), not timed.
      core::Vec<Scalar, L> sigma{}, inv_w2{};
      params.network.inverse_widths_squared(inv_w2);
      auto rbf = [&] { params.network.evaluate(core::RbfNetwork<Scalar, kN, L>::input(r.q, r.qd, r.qdd), inv_w2, sigma); };
      m = icount::measure_instructions(rbf);
    } else {
      std::uint16_t idx[L];
      std::uint32_t sigma[L];
      std::uint64_t s1 = 0, s2 = 0;
      auto rbf = [&] { (void)ctrl.rbf().evaluate(r.q, r.qd, r.qdd, idx, sigma, s1, s2); };
      m = icount::measure_instructions(rbf);
      active_sum += ctrl.active_count();
    }
    rbf_sum += m;
    rbf_worst = m > rbf_worst ? m : rbf_worst;
  }
  Line{}.str(prefix).str("step.l").num(L).str(": mean ").fixed(static_cast<double>(sum) / kSteps, 1).str(" max ")
      .num(worst).str(" budget ").num(84000).emit();
  Line{}.str(prefix).str("rbf.l").num(L).str(": mean ").fixed(static_cast<double>(rbf_sum) / kSteps, 1).str(" max ")
      .num(rbf_worst).emit();
  Line{}.str(prefix).str("ram.controller.l").num(L).str(": ").num(static_cast<std::int64_t>(sizeof(C))).str(" bytes").emit();
  if constexpr (!kExact)
    Line{}.str(prefix).str("active.l").num(L).str(": mean ").fixed(static_cast<double>(active_sum) / kSteps, 1).emit();
  return ok;
}

/// What a whole-path sweep varies: nothing (the scenario's parameters), the sigma cap acting in
/// every step, or the row-ball weight set instead of the scenario's box.
enum class Sweep { Path, Cap, RowBall };

/// The fast step at every `stride`-th sample (1 ms) of one whole period of the path, the
/// measurement alternating in blocks of 64 samples between 2 mrad and 0.12 rad off the
/// reference: the error, observer and feedback saturations then run both their linear and
/// their tanh branch, and W_hat reaches its bound. Sweep::Cap lowers sup ||sigma||_2 and _1
/// to a quarter of the design values, so the sigma cap acts in every step; Sweep::RowBall
/// projects W_hat onto row balls of the same radius (norms kept, a rescale when outside).
/// Prints "fast.<path|cap|rowball>.l<L>: mean .. max .. active max .. of L caps .. steps ..";
/// false if a step failed.
template <std::size_t L>
bool sweep_and_report(FastController<L>& ctrl, core::ControllerParams<Scalar, kN, L>& params, Sweep sweep, int stride) {
  const bool cap = sweep == Sweep::Cap;
  constexpr double kTs = 1e-3;
  const Figure8 ref{};
  if (!core::ok(make_params<L>(ref, params))) return false;
  if (cap) {
    params.sigma_sup = params.effective_sigma_sup() * Scalar(0.25);
    params.sigma_sup1 = params.effective_sigma_sup1() * Scalar(0.25);
  }
  if (sweep == Sweep::RowBall) params.weight_set.kind = core::WeightSetKind::RowBall;
  if (!core::ok(ctrl.configure(params))) return false;
  ScalarReference r;
  (void)reference_at(ref, 0.0, r);
  ctrl.reset(r.q);
  const auto samples = static_cast<int>(ref.period() / kTs) + 1;
  std::uint64_t sum = 0, count = 0;
  std::uint32_t worst = 0;
  std::size_t active_max = 0;
  bool ok = true;
  for (int k = 0; k < samples; k += stride) {
    const double t = k * kTs;
    if (!reference_at(ref, t, r)) return false;
    const Scalar off = (k / 64) % 2 == 0 ? Scalar(0.002) : Scalar(0.12);
    core::Vec<Scalar, kN> q = r.q, u{};
    q[0] += off;
    q[1] -= off;
    core::Status st = core::Status::Ok;
    auto step = [&] { st = ctrl.step(static_cast<Scalar>(t), static_cast<Scalar>(kTs), q, r.q, r.qd, r.qdd, u); };
    const std::uint32_t n = icount::measure_instructions(step);
    ok = ok && core::ok(st);
    sum += n;
    ++count;
    worst = n > worst ? n : worst;
    active_max = ctrl.active_count() > active_max ? ctrl.active_count() : active_max;
  }
  Line{}.str(cap ? "fast.cap.l" : (sweep == Sweep::RowBall ? "fast.rowball.l" : "fast.path.l")).num(L).str(": mean ").fixed(static_cast<double>(sum) / static_cast<double>(count), 1)
      .str(" max ").num(worst).str(" active max ").num(static_cast<std::int64_t>(active_max)).str(" of ").num(L)
      .str(" caps ").num(static_cast<std::int64_t>(ctrl.sigma_cap_count())).str(" steps ").num(static_cast<std::int64_t>(count)).emit();
  return ok;
}

}  // namespace snarc::fw::controller_bench
