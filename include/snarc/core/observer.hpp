// Velocity observer (15)-(16): estimates q and qd from position measurements only.
//   qhat_dot   = qhat_dot_o + Lambda s(z) + K_d z                    (15)
//   qhat_dot_o = qd_d + K_d Lambda * integral_0^t s(z(tau)) dtau      (16)
// with K_d = diag(k_d,i) (the paper's scalar k_d is K_d = k_d I; per joint the observer is the
// paper's scalar observer with k_d = k_d,i, the joints being decoupled in (15)-(16)), z = q - qhat, qhat(0) = q(0) (so z(0) = 0) and the integral starting at 0 (ObserverStart::
// IntegralZero, what (16) writes) or at -qd_d(0) / (k_d,i Lambda_i) (ObserverStart::EstimateAtRest,
// what the paper's initial values after (16) ask: qhat_dot_o(0) = -(Lambda s(z(0)) + k_d z(0)) = 0,
// so qhat_dot(0) = 0 for an arm at rest). See docs/reproduction.md for the two statements.
// Discretised with forward Euler at the controller's sample period; the observer error
// dynamics z_i'' + (Lambda_i + k_d,i) z_i' + k_d,i Lambda_i z_i = q_i'' - qd_d,i'' (linear s) have
// poles at -k_d,i and -Lambda_i, so Euler is accurate while Ts * max(k_d,i, Lambda_i) << 1.
#pragma once

#include <array>
#include <cstddef>

#include "snarc/core/saturation.hpp"
#include "snarc/core/types.hpp"

namespace snarc::core {

/// Observer states: qhat (rad) and the integral of s(z) (units of s times s).
template <class Scalar, std::size_t N>
struct ObserverState {
  Vec<Scalar, N> q_hat{};
  Vec<Scalar, N> integral{};
};

/// What the observer gives at one sample.
template <class Scalar, std::size_t N>
struct ObserverOutput {
  Vec<Scalar, N> z{};           ///< q - qhat (rad)
  Vec<Scalar, N> s_z{};         ///< s(z)
  Vec<Scalar, N> q_hat_dot_o{}; ///< (16), rad/s
  Vec<Scalar, N> q_hat_dot{};   ///< (15), rad/s: the velocity estimate
};

/// How the integral of (16) starts.
enum class ObserverStart : int {
  IntegralZero = 0,   ///< integral(0) = 0, as (16) is written: qhat_dot(0) = qd_d(0)
  EstimateAtRest = 1  ///< integral(0) = -qd_d(0) / (K_d Lambda): qhat_dot(0) = 0 (paper, after (16))
};

/// Initial conditions of (15)-(16): qhat(0) = q(0), integral = 0.
template <class Scalar, std::size_t N>
void observer_reset(ObserverState<Scalar, N>& st, const Vec<Scalar, N>& q0) {
  st.q_hat = q0;
  st.integral = filled<Scalar, N>(Scalar(0));
}

/// Initial conditions with the start rule: qhat(0) = q(0); for EstimateAtRest the integral is
/// -qd_d0_i / (kd_i lambda_i) so that (16) gives qhat_dot_o = 0 and (15) qhat_dot = 0 at the first
/// sample (z = 0 there). qd_d0: desired velocity at the first sample (rad/s); lambda, kd: diagonals
/// of Lambda and K_d (1/s).
template <class Scalar, std::size_t N>
void observer_reset(ObserverState<Scalar, N>& st, const Vec<Scalar, N>& q0, const Vec<Scalar, N>& qd_d0,
                    const Vec<Scalar, N>& lambda, const Vec<Scalar, N>& kd, ObserverStart start) {
  observer_reset(st, q0);
  if (start != ObserverStart::EstimateAtRest) return;
  for (std::size_t i = 0; i < N; ++i) st.integral[i] = -qd_d0[i] / (kd[i] * lambda[i]);
}

/// Evaluate (15)-(16) at the measurement q (rad) and desired velocity qd_d (rad/s).
/// lambda, kd: diagonals of Lambda and K_d (1/s); sat: s per joint.
template <class Scalar, std::size_t N>
ObserverOutput<Scalar, N> observer_output(const ObserverState<Scalar, N>& st, const Vec<Scalar, N>& q,
                                          const Vec<Scalar, N>& qd_d, const Vec<Scalar, N>& lambda,
                                          const Vec<Scalar, N>& kd,
                                          const std::array<Saturation<Scalar>, N>& sat) {
  ObserverOutput<Scalar, N> o{};
  for (std::size_t i = 0; i < N; ++i) {
    o.z[i] = q[i] - st.q_hat[i];
    o.s_z[i] = sat[i].value(o.z[i]);
    o.q_hat_dot_o[i] = qd_d[i] + kd[i] * lambda[i] * st.integral[i];    // (16)
    o.q_hat_dot[i] = o.q_hat_dot_o[i] + lambda[i] * o.s_z[i] + kd[i] * o.z[i];  // (15)
  }
  return o;
}

/// Advance the observer states over one sample period Ts (s) with forward Euler.
template <class Scalar, std::size_t N>
void observer_advance(ObserverState<Scalar, N>& st, const ObserverOutput<Scalar, N>& o, Scalar ts) {
  for (std::size_t i = 0; i < N; ++i) {
    st.q_hat[i] += ts * o.q_hat_dot[i];
    st.integral[i] += ts * o.s_z[i];
  }
}

}  // namespace snarc::core
