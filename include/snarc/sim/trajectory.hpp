// Desired trajectories: the paper's infinity path in the task plane mapped to joint space by
// analytic 2-link inverse kinematics (no finite differences), and per-joint sinusoids.
// Header-only; uses snarc/plant/kinematics2.hpp.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "snarc/plant/kinematics2.hpp"
#include "snarc/plant/validation.hpp"

namespace snarc::sim {

/// Desired joint position (rad), velocity (rad/s) and acceleration (rad/s^2).
template <std::size_t N>
struct Reference {
  std::array<double, N> q{}, qd{}, qdd{};
};

/// Desired end-effector position (m), velocity (m/s), acceleration (m/s^2) in the plane.
struct TaskReference {
  std::array<double, 2> p{}, pd{}, pdd{};
};

/// x = cx + a sin(w phi(t)), y = cy + a sin(2 w phi(t)), where phi(t) = t, or with a smooth
/// start phi' ramps from 0 to 1 over t_ramp by the quintic smoothstep (phi, phi', phi''
/// continuous; the path starts at rest at its centre). Defaults: the paper's path read as
/// centre (0.63 m, 0), amplitude 0.25 m, 1 rad/s, on the default arm.
struct InfinityPathParams {
  double cx = 0.63;     ///< centre x, m
  double cy = 0.0;      ///< centre y, m
  double a = 0.25;      ///< amplitude, m
  double omega = 1.0;   ///< rad/s
  double t_ramp = 0.0;  ///< smooth-start duration, s (0: none)
  double l1 = 0.50;     ///< arm link 1, m
  double l2 = 0.45;     ///< arm link 2, m
  snarc::plant::Elbow elbow = snarc::plant::Elbow::Down;
  double reach_margin = 0.02;    ///< keep r within [|l1-l2|+m, l1+l2-m], m
  double min_abs_sin_q2 = 0.1;   ///< keep |sin q2| >= this (away from the singularity)

  bool operator==(const InfinityPathParams&) const = default;  ///< every field (construction cache key)

  /// Finite, a >= 0, omega > 0, t_ramp >= 0, l1, l2 > 0, margins >= 0.
  snarc::plant::Validation validate() const {
    using snarc::plant::invalid;
    if (!(std::isfinite(cx) && std::isfinite(cy))) return invalid("cx/cy");
    if (!(std::isfinite(a) && a >= 0.0)) return invalid("a");
    if (!(std::isfinite(omega) && omega > 0.0)) return invalid("omega");
    if (!(std::isfinite(t_ramp) && t_ramp >= 0.0)) return invalid("t_ramp");
    if (!(std::isfinite(l1) && l1 > 0.0)) return invalid("l1");
    if (!(std::isfinite(l2) && l2 > 0.0)) return invalid("l2");
    if (!(std::isfinite(reach_margin) && reach_margin >= 0.0)) return invalid("reach_margin");
    if (!(std::isfinite(min_abs_sin_q2) && min_abs_sin_q2 >= 0.0 && min_abs_sin_q2 < 1.0))
      return invalid("min_abs_sin_q2");
    return {};
  }
};

/// Result of InfinityPath::check(): ok, or the first sampled time that failed and why.
struct PathCheck {
  bool ok = true;
  double t_fail = 0.0;    ///< s
  const char* why = "";   ///< "params", "reach" or "singular"
};

/// The infinity path and its joint-space image.
class InfinityPath {
 public:
  InfinityPath() = default;
  explicit InfinityPath(const InfinityPathParams& p) : p_(p) {}
  const InfinityPathParams& params() const { return p_; }

  /// Time warp phi(t) (s), phi' (1) and phi'' (1/s).
  void warp(double t, double& phi, double& dphi, double& ddphi) const {
    const double T = p_.t_ramp;
    if (T <= 0.0 || t >= T) {
      phi = T > 0.0 ? t - 0.5 * T : t;
      dphi = 1.0;
      ddphi = 0.0;
      return;
    }
    const double s = t <= 0.0 ? 0.0 : t / T;
    const double s2 = s * s, s3 = s2 * s;
    phi = T * s2 * s2 * (2.5 - 3.0 * s + s2);
    dphi = s3 * (10.0 - 15.0 * s + 6.0 * s2);
    ddphi = 30.0 * s2 * (1.0 - s) * (1.0 - s) / T;
  }

  /// Desired end-effector position/velocity/acceleration at t (s).
  TaskReference task(double t) const {
    double phi = 0.0, dphi = 0.0, ddphi = 0.0;
    warp(t, phi, dphi, ddphi);
    const double w = p_.omega;
    const double th = w * phi, thd = w * dphi, thdd = w * ddphi;
    const double s1 = std::sin(th), c1 = std::cos(th);
    const double s2 = std::sin(2.0 * th), c2 = std::cos(2.0 * th);
    TaskReference r;
    r.p = {p_.cx + p_.a * s1, p_.cy + p_.a * s2};
    r.pd = {p_.a * c1 * thd, 2.0 * p_.a * c2 * thd};
    r.pdd = {p_.a * (c1 * thdd - s1 * thd * thd),
             2.0 * p_.a * (c2 * thdd - 2.0 * s2 * thd * thd)};
    return r;
  }

  /// Joint reference at t (s): q by analytic IK, qd = J^-1 pd, qdd = J^-1 (pdd - Jdot qd).
  /// Returns false (ref untouched) when the point is unreachable or J is singular.
  bool joint(double t, Reference<2>& ref) const {
    using namespace snarc::plant;
    const TaskReference tr = task(t);
    Reference<2> r;
    if (!ik2(p_.l1, p_.l2, tr.p, p_.elbow, r.q)) return false;
    const Mat<2> J = jacobian2(p_.l1, p_.l2, r.q);
    if (!solve2(J, tr.pd, r.qd, 1e-12)) return false;
    const Vec<2> jdqd = mul2(jacobian2_dot(p_.l1, p_.l2, r.q, r.qd), r.qd);
    if (!solve2(J, {tr.pdd[0] - jdqd[0], tr.pdd[1] - jdqd[1]}, r.qdd, 1e-12)) return false;
    ref = r;
    return true;
  }

  /// Sample the path over [0, t_ramp + one period] every dt (s) and check reach and
  /// singularity margins; reports the first failing time.
  PathCheck check(double dt = 1e-3) const {
    if (!p_.validate() || !(dt > 0.0)) return {false, 0.0, "params"};
    constexpr double two_pi = 6.283185307179586476925286766559;
    const double t_end = p_.t_ramp + two_pi / p_.omega;
    const double r_min = std::fabs(p_.l1 - p_.l2) + p_.reach_margin;
    const double r_max = p_.l1 + p_.l2 - p_.reach_margin;
    const auto n = static_cast<long>(std::ceil(t_end / dt));
    for (long k = 0; k <= n; ++k) {
      const double t = std::fmin(static_cast<double>(k) * dt, t_end);
      const TaskReference tr = task(t);
      const double r = std::hypot(tr.p[0], tr.p[1]);
      if (!(r >= r_min && r <= r_max)) return {false, t, "reach"};
      Reference<2> ref;
      if (!joint(t, ref) || std::fabs(std::sin(ref.q[1])) < p_.min_abs_sin_q2)
        return {false, t, "singular"};
    }
    return {};
  }

 private:
  InfinityPathParams p_{};
};

/// Per-joint sinusoid q_i = offset_i + A_i sin(omega_i t + phi_i).
template <std::size_t N>
struct JointSinusoidParams {
  std::array<double, N> offset{};  ///< rad
  std::array<double, N> amp{};     ///< rad
  std::array<double, N> omega{};   ///< rad/s
  std::array<double, N> phase{};   ///< rad

  /// All entries finite.
  snarc::plant::Validation validate() const {
    for (std::size_t i = 0; i < N; ++i) {
      if (!std::isfinite(offset[i])) return snarc::plant::invalid("offset");
      if (!std::isfinite(amp[i])) return snarc::plant::invalid("amp");
      if (!std::isfinite(omega[i])) return snarc::plant::invalid("omega");
      if (!std::isfinite(phase[i])) return snarc::plant::invalid("phase");
    }
    return {};
  }
};

/// Joint-space sinusoid reference with exact derivatives.
template <std::size_t N>
class JointSinusoid {
 public:
  JointSinusoid() = default;
  explicit JointSinusoid(const JointSinusoidParams<N>& p) : p_(p) {}
  const JointSinusoidParams<N>& params() const { return p_; }

  /// Reference at t (s).
  Reference<N> operator()(double t) const {
    Reference<N> r;
    for (std::size_t i = 0; i < N; ++i) {
      const double w = p_.omega[i];
      const double th = w * t + p_.phase[i];
      r.q[i] = p_.offset[i] + p_.amp[i] * std::sin(th);
      r.qd[i] = p_.amp[i] * w * std::cos(th);
      r.qdd[i] = -p_.amp[i] * w * w * std::sin(th);
    }
    return r;
  }

 private:
  JointSinusoidParams<N> p_{};
};

}  // namespace snarc::sim
