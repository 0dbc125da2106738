// Closed-form rigid-body terms of the 2-link arm (Spong, Hutchinson, Vidyasagar, sec. 7.4).
#include "snarc/plant/arm2.hpp"

#include <cmath>

namespace snarc::plant {

namespace {
bool finite_nonneg(double v) { return std::isfinite(v) && v >= 0.0; }
bool finite_pos(double v) { return std::isfinite(v) && v > 0.0; }
}  // namespace

// Check every field, first failure wins.
Validation Arm2Params::validate() const {
  if (!finite_pos(l1)) return invalid("l1");
  if (!finite_pos(l2)) return invalid("l2");
  if (!finite_pos(m1)) return invalid("m1");
  if (!finite_pos(m2)) return invalid("m2");
  if (!finite_nonneg(lc1) || lc1 > l1) return invalid("lc1");
  if (!finite_nonneg(lc2) || lc2 > l2) return invalid("lc2");
  if (!finite_nonneg(I1)) return invalid("I1");
  if (!finite_nonneg(I2)) return invalid("I2");
  if (!finite_nonneg(g)) return invalid("g");
  return {};
}

// M(q): standard 2R inertia matrix.
Mat<2> Arm2::M(const Vec<2>& q) const {
  const double c2 = std::cos(q[1]);
  const double a = p_.m1 * p_.lc1 * p_.lc1 + p_.I1 +
                   p_.m2 * (p_.l1 * p_.l1 + p_.lc2 * p_.lc2) + p_.I2;
  const double b = p_.m2 * p_.l1 * p_.lc2;
  const double d = p_.m2 * p_.lc2 * p_.lc2 + p_.I2;
  const double m12 = d + b * c2;
  return {{{a + 2.0 * b * c2, m12}, {m12, d}}};
}

// C(q, qd) with h = -m2 l1 lc2 sin q2 (Christoffel symbols of the first kind).
Mat<2> Arm2::C(const Vec<2>& q, const Vec<2>& qd) const {
  const double h = -p_.m2 * p_.l1 * p_.lc2 * std::sin(q[1]);
  return {{{h * qd[1], h * (qd[0] + qd[1])}, {-h * qd[0], 0.0}}};
}

// Heights of the two COMs times their weights give V; G is its gradient.
Vec<2> Arm2::G(const Vec<2>& q) const {
  if (kind_ == ArmKind::Scara2) return {0.0, 0.0};
  const double c1 = std::cos(q[0]);
  const double c12 = std::cos(q[0] + q[1]);
  const double g2 = p_.m2 * p_.lc2 * p_.g * c12;
  return {(p_.m1 * p_.lc1 + p_.m2 * p_.l1) * p_.g * c1 + g2, g2};
}

// M, C qd and G sharing the trigonometry of q2.
void Arm2::dynamics(const Vec<2>& q, const Vec<2>& qd, Mat<2>& m, Vec<2>& cqd, Vec<2>& g) const {
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  const double a = p_.m1 * p_.lc1 * p_.lc1 + p_.I1 + p_.m2 * (p_.l1 * p_.l1 + p_.lc2 * p_.lc2) + p_.I2;
  const double b = p_.m2 * p_.l1 * p_.lc2;
  const double d = p_.m2 * p_.lc2 * p_.lc2 + p_.I2;
  const double m12 = d + b * c2;
  m = {{{a + 2.0 * b * c2, m12}, {m12, d}}};
  const double h = -b * s2;
  cqd = {h * qd[1] * qd[0] + h * (qd[0] + qd[1]) * qd[1], -h * qd[0] * qd[0]};
  g = G(q);
}

// V(q) = g (m1 y_c1 + m2 y_c2).
double Arm2::potential(const Vec<2>& q) const {
  if (kind_ == ArmKind::Scara2) return 0.0;
  const double s1 = std::sin(q[0]);
  const double s12 = std::sin(q[0] + q[1]);
  return p_.g * (p_.m1 * p_.lc1 * s1 + p_.m2 * (p_.l1 * s1 + p_.lc2 * s12));
}

// T = 0.5 qd' M qd.
double Arm2::kinetic(const Vec<2>& q, const Vec<2>& qd) const {
  const Vec<2> mqd = mul2(M(q), qd);
  return 0.5 * (qd[0] * mqd[0] + qd[1] * mqd[1]);
}

}  // namespace snarc::plant
