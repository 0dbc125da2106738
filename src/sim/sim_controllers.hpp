// The controllers as the simulator drives them: one small virtual interface over the paper's
// controller (any network capacity) and the baselines. Internal to snarc::sim.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "snarc/core/controller.hpp"
#include "snarc/core/vector_step.hpp"
#include "snarc/plant/plant.hpp"
#include "snarc/sim/baselines.hpp"
#include "snarc/sim/reference.hpp"
#include "snarc/sim/snarc_builder.hpp"

namespace snarc::sim::detail {

/// What a controller may log besides its output (NaN when it has no such signal).
template <std::size_t N>
struct Internals {
  Arr<N> q_hat{}, q_hat_dot{}, w_norm{};
  double alpha = std::numeric_limits<double>::quiet_NaN();
  bool has_terms = false;                    ///< the three terms of (10) below are set
  Arr<N> u_feedback{}, u_network{}, u_robust{}, r_hat{};
};

template <std::size_t N>
class SimController {
 public:
  virtual ~SimController() = default;
  /// Start at the measured position q0 with the desired velocity qd_d0 of the first sample.
  virtual void reset(const Arr<N>& q0, const Arr<N>& qd_d0) = 0;
  /// One sample: measured q, reference; `truth` is the plant (only the ideal baseline reads
  /// it). Writes the command u.
  virtual void step(double t, double ts, const Arr<N>& q_meas, const Reference<N>& ref, const plant::Plant<N>& truth,
                    Arr<N>& u) = 0;
  virtual void internals(Internals<N>& in) const = 0;
  virtual bool certified() const { return false; }
  virtual std::vector<double> certified_bound() const { return {}; }
  virtual std::uint64_t clamp_count() const { return 0; }
  virtual std::uint64_t rejected() const { return 0; }
};

/// The paper's controller with a network of capacity L; Ctl is core::Controller (reference
/// step) or core::VectorController (vectorised step).
template <std::size_t N, std::size_t L, class Ctl = core::Controller<double, N, L>>
class SnarcSim final : public SimController<N> {
 public:
  explicit SnarcSim(const core::ControllerParams<double, N, L>& p) { status_ = ctl_.configure(p, &joint_); }
  core::Status status() const { return status_; }
  std::size_t joint() const { return joint_; }
  const Ctl& core() const { return ctl_; }

  void reset(const Arr<N>& q0, const Arr<N>& qd_d0) override { ctl_.reset(q0, qd_d0); }
  void step(double t, double ts, const Arr<N>& q, const Reference<N>& r, const plant::Plant<N>&, Arr<N>& u) override {
    (void)ctl_.step(t, ts, q, r.q, r.qd, r.qdd, u);  // a rejected sample holds; counted in state
  }
  void internals(Internals<N>& in) const override {
    const auto& tm = ctl_.terms();
    in.q_hat = tm.q_hat;
    in.q_hat_dot = tm.q_hat_dot;
    in.w_norm = tm.w_row_norm;
    in.alpha = tm.alpha_hat;
    in.has_terms = true;
    in.u_feedback = tm.u_feedback;
    in.u_network = tm.u_network;
    in.u_robust = tm.u_robust;
    in.r_hat = tm.r_hat;
  }
  bool certified() const override {
    const auto c = ctl_.certificate();
    return c.bounded && c.within(ctl_.params().output_limit);
  }
  std::vector<double> certified_bound() const override {
    const auto c = ctl_.certificate();
    return {c.bound.begin(), c.bound.end()};
  }
  std::uint64_t clamp_count() const override { return ctl_.state().clamp_count; }
  std::uint64_t rejected() const override { return ctl_.state().rejected; }

 private:
  Ctl ctl_;
  core::Status status_ = core::Status::Ok;
  std::size_t joint_ = 0;
};

template <std::size_t N>
class PdSim final : public SimController<N> {
 public:
  PdSim(const Arr<N>& kp, const Arr<N>& kd, double wc, const Arr<N>& lim) : pd_(kp, kd, wc, lim) {}
  void reset(const Arr<N>&, const Arr<N>&) override { started_ = false; }
  void step(double, double ts, const Arr<N>& q, const Reference<N>& r, const plant::Plant<N>&, Arr<N>& u) override {
    Arr<N> e{};
    for (std::size_t i = 0; i < N; ++i) e[i] = q[i] - r.q[i];
    if (!started_) {
      pd_.reset(e);
      started_ = true;
    }
    pd_.step(e, ts, u);
  }
  void internals(Internals<N>& in) const override {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < N; ++i) in.q_hat[i] = in.q_hat_dot[i] = in.w_norm[i] = nan;
  }

 private:
  PdController<N> pd_;
  bool started_ = false;
};

template <std::size_t N>
class ComputedTorqueSim final : public SimController<N> {
 public:
  ComputedTorqueSim(const Arr<N>& kp, const Arr<N>& kd, const Arr<N>& lim) : ct_(kp, kd, lim) {}
  void reset(const Arr<N>&, const Arr<N>&) override {}
  void step(double, double, const Arr<N>&, const Reference<N>& r, const plant::Plant<N>& truth, Arr<N>& u) override {
    // Ideal: true state and exact inverse model.
    const Arr<N> a = ct_.acceleration(truth.q(), truth.qd(), r.q, r.qd, r.qdd);
    if (!truth.inverse_dynamics_voltage(truth.q(), truth.qd(), a, u)) u = Arr<N>{};
    ct_.clamp(u);
  }
  void internals(Internals<N>& in) const override {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < N; ++i) in.q_hat[i] = in.q_hat_dot[i] = in.w_norm[i] = nan;
  }

 private:
  ComputedTorqueController<N> ct_;
};

}  // namespace snarc::sim::detail
