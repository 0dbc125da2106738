// Closed-form kinematics of a planar 2-link arm (joint 1 at the origin, angles measured
// from the x axis, q2 relative to link 1): forward kinematics, Jacobian, its time derivative
// and the analytic inverse. Header-only so that the trajectories can use it without linking.
#pragma once

#include <cmath>

#include "snarc/plant/plant.hpp"

namespace snarc::plant {

/// Which inverse-kinematics branch: Up has q2 in (-pi, 0], Down has q2 in [0, pi). Seen from
/// above with the arm reaching along +x, "Up" puts the elbow on the +y (left) side.
enum class Elbow { Up, Down };

/// End-effector position p = (x, y) in m for joint angles q (rad), link lengths l1, l2 (m).
inline Vec<2> fk2(double l1, double l2, const Vec<2>& q) {
  const double q12 = q[0] + q[1];
  return {l1 * std::cos(q[0]) + l2 * std::cos(q12), l1 * std::sin(q[0]) + l2 * std::sin(q12)};
}

/// Jacobian J = dp/dq (m/rad), 2x2 row-major, at q (rad).
inline Mat<2> jacobian2(double l1, double l2, const Vec<2>& q) {
  const double q12 = q[0] + q[1];
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double s12 = std::sin(q12), c12 = std::cos(q12);
  return {{{-l1 * s1 - l2 * s12, -l2 * s12}, {l1 * c1 + l2 * c12, l2 * c12}}};
}

/// Time derivative of the Jacobian, dJ/dt (m/(rad s)), at q (rad) moving with qd (rad/s).
inline Mat<2> jacobian2_dot(double l1, double l2, const Vec<2>& q, const Vec<2>& qd) {
  const double q12 = q[0] + q[1];
  const double w12 = qd[0] + qd[1];
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double s12 = std::sin(q12), c12 = std::cos(q12);
  return {{{-l1 * c1 * qd[0] - l2 * c12 * w12, -l2 * c12 * w12},
           {-l1 * s1 * qd[0] - l2 * s12 * w12, -l2 * s12 * w12}}};
}

/// Analytic inverse kinematics: joint angles q (rad) putting the end effector at p (m) on
/// the `elbow` branch. Returns false (q untouched) when p is outside the reachable annulus.
inline bool ik2(double l1, double l2, const Vec<2>& p, Elbow elbow, Vec<2>& q) {
  const double r2 = p[0] * p[0] + p[1] * p[1];
  const double c2 = (r2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  if (!(c2 >= -1.0 && c2 <= 1.0)) return false;
  const double s2_abs = std::sqrt(1.0 - c2 * c2);
  const double s2 = elbow == Elbow::Up ? -s2_abs : s2_abs;
  const double q2 = std::atan2(s2, c2);
  const double q1 = std::atan2(p[1], p[0]) - std::atan2(l2 * s2, l1 + l2 * c2);
  q = {q1, q2};
  return true;
}

/// Solve the 2x2 system A x = b by Cramer's rule. Returns false when |det A| <= tiny.
inline bool solve2(const Mat<2>& a, const Vec<2>& b, Vec<2>& x, double tiny = 1e-300) {
  const double det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
  if (!(std::fabs(det) > tiny)) return false;
  x = {(b[0] * a[1][1] - a[0][1] * b[1]) / det, (a[0][0] * b[1] - b[0] * a[1][0]) / det};
  return true;
}

/// Matrix-vector product A v for 2x2 A.
constexpr Vec<2> mul2(const Mat<2>& a, const Vec<2>& v) {
  return {a[0][0] * v[0] + a[0][1] * v[1], a[1][0] * v[0] + a[1][1] * v[1]};
}

}  // namespace snarc::plant
