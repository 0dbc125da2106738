// Baselines of the field, run on the same plants as the paper's controller:
// - PD on the measured position error with a dirty-derivative velocity estimate, output
//   clamped to the actuator limit (the industrial default);
// - computed torque with the exact model and the true velocity: an ideal upper bound that no
//   real controller reaches (it reads the plant's state, which the others never see).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

namespace snarc::sim {

template <std::size_t N>
using Arr = std::array<double, N>;

/// u = -Kp e - Kd v_hat, v_hat = dirty derivative of e with cut-off wc (rad/s), discretised
/// by backward Euler: v_k = (v_{k-1} + wc (e_k - e_{k-1})) / (1 + wc Ts).
template <std::size_t N>
class PdController {
 public:
  PdController(const Arr<N>& kp, const Arr<N>& kd, double wc, const Arr<N>& limit)
      : kp_(kp), kd_(kd), wc_(wc), limit_(limit) {}

  void reset(const Arr<N>& e0) {
    e_prev_ = e0;
    v_ = Arr<N>{};
  }
  /// e: measured position error (rad); ts: sample period (s); u: output (clamped).
  void step(const Arr<N>& e, double ts, Arr<N>& u) {
    for (std::size_t i = 0; i < N; ++i) {
      v_[i] = (v_[i] + wc_ * (e[i] - e_prev_[i])) / (1.0 + wc_ * ts);
      e_prev_[i] = e[i];
      const double ui = -kp_[i] * e[i] - kd_[i] * v_[i];
      u[i] = std::fmax(-limit_[i], std::fmin(limit_[i], ui));
    }
  }
  const Arr<N>& velocity_estimate() const { return v_; }

 private:
  Arr<N> kp_, kd_;
  double wc_;
  Arr<N> limit_;
  Arr<N> e_prev_{}, v_{};
};

/// qdd_cmd = qdd_d - Kd (qd - qd_d) - Kp (q - q_d), then u from the exact inverse model.
template <std::size_t N>
class ComputedTorqueController {
 public:
  ComputedTorqueController(const Arr<N>& kp, const Arr<N>& kd, const Arr<N>& limit)
      : kp_(kp), kd_(kd), limit_(limit) {}

  /// Commanded joint acceleration (rad/s^2) from the true state and the reference.
  Arr<N> acceleration(const Arr<N>& q, const Arr<N>& qd, const Arr<N>& q_d, const Arr<N>& qd_d,
                      const Arr<N>& qdd_d) const {
    Arr<N> a{};
    for (std::size_t i = 0; i < N; ++i) a[i] = qdd_d[i] - kd_[i] * (qd[i] - qd_d[i]) - kp_[i] * (q[i] - q_d[i]);
    return a;
  }
  /// Clamp the model's output to the actuator limit.
  void clamp(Arr<N>& u) const {
    for (std::size_t i = 0; i < N; ++i) u[i] = std::isfinite(u[i]) ? std::fmax(-limit_[i], std::fmin(limit_[i], u[i])) : 0.0;
  }

 private:
  Arr<N> kp_, kd_, limit_;
};

}  // namespace snarc::sim
