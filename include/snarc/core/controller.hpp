// The saturated neural adaptive robust output-feedback controller (10)-(13) with the velocity
// observer (15)-(16), in sampled time. Parameters (ControllerParams) are kept apart from the
// state (ControllerState); `controller_step` is a function of both. `Controller` bundles them
// for a real-time loop: reset(q0), then step(...) once per sample. No heap, no exceptions,
// bounded work per call: O(N^2 + N L + 3N L).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "snarc/core/controller_params.hpp"
#include "snarc/core/math.hpp"
#include "snarc/core/observer.hpp"
#include "snarc/core/status.hpp"
#include "snarc/core/types.hpp"

namespace snarc::core {

/// Signals of the last step, for logging. Units: rad, rad/s, output units.
template <class Scalar, std::size_t N>
struct StepTerms {
  Vec<Scalar, N> e{};            ///< q - q_d
  Vec<Scalar, N> z{};            ///< q - qhat
  Vec<Scalar, N> q_hat{};        ///< observer position used in this step
  Vec<Scalar, N> q_hat_dot{};    ///< (15) velocity estimate
  Vec<Scalar, N> r_hat{};        ///< (13) r1_hat + r2_hat
  Vec<Scalar, N> u_feedback{};   ///< -s(K1 qd_o - K1 qd_r), first term of (10)
  Vec<Scalar, N> u_network{};    ///< -W_hat sigma(x_d), second term of (10)
  Vec<Scalar, N> u_robust{};     ///< -alpha_hat s_h(nu alpha_hat r_hat / gamma_d), third term
  Vec<Scalar, N> u_unclamped{};  ///< sum of the three terms before the safety clamp
  Vec<Scalar, N> w_row_norm{};   ///< ||W_hat_i|| after the update
  Scalar alpha_hat = Scalar(0);  ///< after the update
  Scalar sigma_norm = Scalar(0); ///< ||sigma(x_d)|| used (after the run-time cap)
  Scalar gamma_d = Scalar(0);
};

/// Controller state: observer, adaptive estimates, bookkeeping and last-step diagnostics.
template <class Scalar, std::size_t N, std::size_t L>
struct ControllerState {
  bool initialised = false;
  ObserverState<Scalar, N> observer{};
  Mat<Scalar, N, L> W{};            ///< W_hat (N x L); columns >= count stay 0
  Scalar alpha = Scalar(0);         ///< alpha_hat
  Scalar t_last = Scalar(0);        ///< time of the last accepted sample (s)
  bool has_t_last = false;
  Vec<Scalar, N> u_last{};          ///< last command output
  Vec<Scalar, L> sigma{};           ///< workspace: sigma(x_d)
  Vec<Scalar, L> inv_w2{};          ///< 1 / lambda_k^2, from the parameters at reset
  std::uint32_t bad_in_row = 0;     ///< consecutive rejected samples
  std::uint64_t steps = 0;          ///< accepted samples
  std::uint64_t rejected = 0;       ///< rejected samples
  std::uint64_t clamp_count = 0;    ///< output entries clamped to output_limit (0 if certified)
  std::uint64_t sigma_cap_count = 0;///< samples where ||sigma|| was above sigma_sup
  StepTerms<Scalar, N> terms{};
};

/// Initial conditions: qhat = q0, the observer integral by p.observer_start with the desired
/// velocity qd_d0 (rad/s) of the first sample, W_hat = 0, alpha_hat = alpha0, output 0.
template <class Scalar, std::size_t N, std::size_t L>
void controller_reset(const ControllerParams<Scalar, N, L>& p, ControllerState<Scalar, N, L>& st,
                      const Vec<Scalar, N>& q0, const Vec<Scalar, N>& qd_d0) {
  st = ControllerState<Scalar, N, L>{};
  observer_reset(st.observer, q0, qd_d0, p.Lambda, p.kd, p.observer_start);
  p.network.inverse_widths_squared(st.inv_w2);
  st.alpha = p.alpha0;
  st.initialised = true;
}

/// As above with qd_d0 = 0 (both observer starts coincide then).
template <class Scalar, std::size_t N, std::size_t L>
void controller_reset(const ControllerParams<Scalar, N, L>& p, ControllerState<Scalar, N, L>& st,
                      const Vec<Scalar, N>& q0) {
  controller_reset(p, st, q0, filled<Scalar, N>(Scalar(0)));
}

namespace detail {
// Checks a sample; Ok when it may be used.
template <class Scalar, std::size_t N, std::size_t L>
Status check_sample(const ControllerParams<Scalar, N, L>& p, const ControllerState<Scalar, N, L>& st,
                    Scalar t, Scalar ts, const Vec<Scalar, N>& q, const Vec<Scalar, N>& q_d,
                    const Vec<Scalar, N>& qd_d, const Vec<Scalar, N>& qdd_d) {
  if (!st.initialised) return Status::NotReset;
  if (!math::isfinite(ts) || !(ts > Scalar(0)) || ts > p.safety.max_sample_period)
    return Status::InvalidSamplePeriod;
  if (!math::isfinite(t)) return Status::NonFiniteInput;
  const Scalar lim = p.safety.input_limit;
  for (std::size_t i = 0; i < N; ++i) {
    const Scalar v[4] = {q[i], q_d[i], qd_d[i], qdd_d[i]};
    for (Scalar x : v) {
      if (!math::isfinite(x)) return Status::NonFiniteInput;
      if (math::abs(x) > lim) return Status::InputOutOfRange;
    }
  }
  if (st.has_t_last && t < st.t_last) return Status::TimeWentBackwards;
  for (std::size_t i = 0; i < N; ++i)
    if (math::abs(q[i] - st.observer.q_hat[i]) > p.safety.jump_limit) return Status::MeasurementJump;
  return Status::Ok;
}

// The network and adaptation work of a step, as the reference (scalar, libm) path does it:
// sigma(x_d) (3), its squared 2-norm and 1-norm, W_i sigma, and the update (11) + projection +
// row norms. vector_step.hpp has the vectorised kernel with the same interface.
struct ScalarKernel {
  template <class Scalar, std::size_t N, std::size_t L>
  static void sigma(const ControllerParams<Scalar, N, L>& p, const ControllerState<Scalar, N, L>& st,
                    const Vec<Scalar, 3 * N>& x, Vec<Scalar, L>& sigma) {
    p.network.evaluate(x, st.inv_w2, sigma);
  }
  template <class Scalar, std::size_t L>
  static void sums(const Vec<Scalar, L>& sigma, std::size_t cols, Scalar& norm2, Scalar& norm1) {
    norm2 = dot(sigma, sigma);
    norm1 = Scalar(0);
    for (std::size_t k = 0; k < cols; ++k) norm1 += sigma[k];
  }
  template <class Scalar, std::size_t L>
  static Scalar row_dot(const Vec<Scalar, L>& w, const Vec<Scalar, L>& sigma, std::size_t cols) {
    Scalar y{0};
    for (std::size_t k = 0; k < cols; ++k) y += w[k] * sigma[k];
    return y;
  }
  template <class Scalar, std::size_t N, std::size_t L>
  static void adapt(const WeightSet<Scalar, N, L>& set, Mat<Scalar, N, L>& W, const Vec<Scalar, N>& g,
                    const Vec<Scalar, L>& sigma, std::size_t cols, Vec<Scalar, N>& row_norm) {
    for (std::size_t i = 0; i < N; ++i)
      for (std::size_t k = 0; k < cols; ++k) W[i][k] += g[i] * sigma[k];  // (11)
    set.project(W, cols);
    for (std::size_t i = 0; i < N; ++i) row_norm[i] = WeightSet<Scalar, N, L>::row_norm(W, i, cols);
  }
};
}  // namespace detail

/// One controller sample; arguments and result as for controller_step() below.
/// `kernel` does the network and adaptation work (detail::ScalarKernel: the reference path).
template <class Scalar, std::size_t N, std::size_t L, class Kernel>
[[nodiscard]] Status controller_step_with(const ControllerParams<Scalar, N, L>& p, ControllerState<Scalar, N, L>& st,
                                          const Kernel& kernel, Scalar t, Scalar ts, const Vec<Scalar, N>& q,
                                          const Vec<Scalar, N>& q_d, const Vec<Scalar, N>& qd_d,
                                          const Vec<Scalar, N>& qdd_d, Vec<Scalar, N>& u) {
  // Reject untrustworthy samples: hold, then stop.
  if (Status s = detail::check_sample(p, st, t, ts, q, q_d, qd_d, qdd_d); !ok(s)) {
    if (s == Status::NotReset) {
      u = filled<Scalar, N>(Scalar(0));
      return s;
    }
    ++st.rejected;
    if (st.bad_in_row < p.safety.hold_limit) {
      ++st.bad_in_row;
      u = st.u_last;
      return s;
    }
    st.u_last = filled<Scalar, N>(Scalar(0));
    u = st.u_last;
    return Status::HoldLimitReached;
  }
  st.bad_in_row = 0;
  StepTerms<Scalar, N>& tm = st.terms;
  const std::size_t cols = p.network.count;

  // Observer (15)-(16) and tracking error.
  const ObserverOutput<Scalar, N> ob = observer_output(st.observer, q, qd_d, p.Lambda, p.kd, p.error_sat);
  Vec<Scalar, N> v{};  // qd_o - qd_r = qhat_dot - Lambda s(z) - qd_d + Lambda s(e), by (5), (7)
  for (std::size_t i = 0; i < N; ++i) {
    tm.e[i] = q[i] - q_d[i];
    const Scalar s_e = p.error_sat[i].value(tm.e[i]);
    tm.r_hat[i] = ob.q_hat_dot[i] - qd_d[i] + p.Lambda[i] * s_e + p.Lambda[i] * ob.s_z[i];  // (13)
    v[i] = ob.q_hat_dot[i] - p.Lambda[i] * ob.s_z[i] - qd_d[i] + p.Lambda[i] * s_e;
    tm.z[i] = ob.z[i];
    tm.q_hat[i] = st.observer.q_hat[i];
    tm.q_hat_dot[i] = ob.q_hat_dot[i];
  }

  // Feedback term -s(K1 (qd_o - qd_r)) of (10).
  const Vec<Scalar, N> k1v = mul(p.K1, v);
  for (std::size_t i = 0; i < N; ++i) tm.u_feedback[i] = -p.control_sat[i].value(k1v[i]);

  // Network term -W_hat sigma(x_d) of (10), (3); sigma scaled down if ever above the
  // certified sups of its 2-norm and 1-norm, so the certificate holds for any input.
  kernel.sigma(p, st, RbfNetwork<Scalar, N, L>::input(q_d, qd_d, qdd_d), st.sigma);
  Scalar sn{0}, s1{0};
  kernel.sums(st.sigma, cols, sn, s1);
  sn = math::sqrt(sn);
  const Scalar cap2 = p.effective_sigma_sup(), cap1 = p.effective_sigma_sup1();
  if (sn > cap2 || s1 > cap1) {
    const Scalar c = math::min(sn > cap2 ? cap2 / sn : Scalar(1), s1 > cap1 ? cap1 / s1 : Scalar(1)) *
                     (Scalar(1) - Scalar(4) * std::numeric_limits<Scalar>::epsilon());
    for (std::size_t k = 0; k < cols; ++k) st.sigma[k] *= c;
    sn *= c;
    ++st.sigma_cap_count;
  }
  tm.sigma_norm = sn;
  for (std::size_t i = 0; i < N; ++i) tm.u_network[i] = -kernel.row_dot(st.W[i], st.sigma, cols);

  // Robust term -alpha_hat s_h(nu alpha_hat r_hat / gamma_d(t)) of (10), s_h = tanh.
  tm.gamma_d = p.gamma_d.value(t);
  for (std::size_t i = 0; i < N; ++i)
    tm.u_robust[i] = -st.alpha * math::tanh(p.nu * st.alpha * tm.r_hat[i] / tm.gamma_d);

  // Sum (10), then the last safety net: clamp to the actuator limit and count.
  for (std::size_t i = 0; i < N; ++i) {
    tm.u_unclamped[i] = tm.u_feedback[i] + tm.u_network[i] + tm.u_robust[i];
    const Scalar lim = p.output_limit[i];
    Scalar ui = tm.u_unclamped[i];
    if (!(ui <= lim && ui >= -lim)) {
      ui = math::isfinite(ui) ? math::clamp(ui, -lim, lim) : Scalar(0);
      ++st.clamp_count;
    }
    u[i] = ui;
  }
  st.u_last = u;

  // Adaptation (11)-(12), sampled form: Euler update then projection onto the set.
  Scalar r_norm2{0};
  Vec<Scalar, N> g{};
  for (std::size_t i = 0; i < N; ++i) {
    g[i] = ts * p.Gamma_W[i] * tm.r_hat[i];
    r_norm2 += tm.r_hat[i] * tm.r_hat[i];
  }
  kernel.adapt(p.weight_set, st.W, g, st.sigma, cols, tm.w_row_norm);  // (11), projection, ||W_i||
  const Interval<Scalar> alpha_set{Scalar(0), p.alpha_bar};
  st.alpha = alpha_set.project(st.alpha + ts * p.gamma_alpha * math::sqrt(r_norm2));  // (12)
  tm.alpha_hat = st.alpha;

  // Observer states to the next sample.
  observer_advance(st.observer, ob, ts);
  st.t_last = t;
  st.has_t_last = true;
  ++st.steps;
  return Status::Ok;
}

/// One controller sample on the reference path (scalar loops, libm exp).
///
/// \param t      time of the sample (s), non-decreasing between calls
/// \param ts     sample period (s) over which the states are advanced, 0 < ts <= max_sample_period
/// \param q      measured joint positions (rad), dim N
/// \param q_d, qd_d, qdd_d  desired position (rad), velocity (rad/s), acceleration (rad/s^2)
/// \param u      [out] command (output units), dim N; always finite and |u_i| <= output_limit_i
/// \return Ok, or why the sample was rejected. On a rejected sample no state changes and u is
///         the last command (hold); after `safety.hold_limit` rejected samples in a row u = 0
///         and the status is HoldLimitReached. The next good sample resumes normal control.
template <class Scalar, std::size_t N, std::size_t L>
[[nodiscard]] Status controller_step(const ControllerParams<Scalar, N, L>& p, ControllerState<Scalar, N, L>& st,
                                     Scalar t, Scalar ts, const Vec<Scalar, N>& q, const Vec<Scalar, N>& q_d,
                                     const Vec<Scalar, N>& qd_d, const Vec<Scalar, N>& qdd_d, Vec<Scalar, N>& u) {
  return controller_step_with(p, st, detail::ScalarKernel{}, t, ts, q, q_d, qd_d, qdd_d, u);
}

/// Parameters and state together, with the interface a real-time loop calls.
template <class Scalar, std::size_t N, std::size_t L>
class Controller {
 public:
  using Params = ControllerParams<Scalar, N, L>;
  using State = ControllerState<Scalar, N, L>;

  /// Validate and take the parameters; on failure the controller keeps its previous ones.
  [[nodiscard]] Status configure(const Params& p, std::size_t* joint = nullptr) {
    const Status s = p.validate(joint);
    if (ok(s)) {
      params_ = p;
      configured_ = true;
    }
    return s;
  }
  /// Start at the measured position q0 (rad); the observer start assumes qd_d(0) = 0.
  void reset(const Vec<Scalar, N>& q0) {
    controller_reset(params_, state_, q0);
    state_.initialised = configured_;
  }
  /// Start at q0 (rad) with the desired velocity qd_d0 (rad/s) of the first sample, which the
  /// observer start EstimateAtRest needs.
  void reset(const Vec<Scalar, N>& q0, const Vec<Scalar, N>& qd_d0) {
    controller_reset(params_, state_, q0, qd_d0);
    state_.initialised = configured_;
  }
  /// See controller_step().
  [[nodiscard]] Status step(Scalar t, Scalar ts, const Vec<Scalar, N>& q, const Vec<Scalar, N>& q_d,
                            const Vec<Scalar, N>& qd_d, const Vec<Scalar, N>& qdd_d, Vec<Scalar, N>& u) {
    return controller_step(params_, state_, t, ts, q, q_d, qd_d, qdd_d, u);
  }
  const Params& params() const { return params_; }
  const State& state() const { return state_; }
  const StepTerms<Scalar, N>& terms() const { return state_.terms; }
  Certificate<Scalar, N> certificate() const { return params_.certificate(); }

 protected:
  Params params_{};
  State state_{};
  bool configured_ = false;
};

}  // namespace snarc::core
