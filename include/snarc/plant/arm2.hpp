// Rigid 2-link planar arm in closed form: inertia M(q), Coriolis/centrifugal C(q, qd) in
// Christoffel form (so dM/dt - 2C is skew-symmetric), gravity G(q), potential energy and the
// end-effector kinematics. Scara2 moves in the horizontal plane (G = 0); Vertical2 moves in
// a vertical plane with gravity g along -y.
#pragma once

#include "snarc/plant/kinematics2.hpp"
#include "snarc/plant/plant.hpp"
#include "snarc/plant/validation.hpp"

namespace snarc::plant {

/// Link geometry and mass properties. Defaults: an IBM 7547-like SCARA (assumptions, see
/// docs/plant-model.md). Link i is a body of mass m_i with its COM on the link axis at lc_i
/// from joint i and inertia I_i about its COM (axis normal to the arm plane).
struct Arm2Params {
  double l1 = 0.50;    ///< link 1 length, m
  double l2 = 0.45;    ///< link 2 length (joint 2 to end effector), m
  double m1 = 6.0;     ///< link 1 mass, kg
  double m2 = 4.0;     ///< link 2 mass (incl. wrist, tool), kg
  double lc1 = 0.25;   ///< joint 1 to COM of link 1, m
  double lc2 = 0.20;   ///< joint 2 to COM of link 2, m
  double I1 = 0.125;   ///< link 1 inertia about its COM, kg m^2 (m1 l1^2 / 12)
  double I2 = 0.0675;  ///< link 2 inertia about its COM, kg m^2 (m2 l2^2 / 12)
  double g = 9.81;     ///< gravity, m/s^2 (used by Vertical2 only)

  /// Lengths and masses > 0, lc_i in [0, l_i], I_i >= 0, g >= 0, all finite.
  Validation validate() const;
};

/// Whether gravity acts in the arm plane.
enum class ArmKind { Scara2, Vertical2 };

/// The closed-form model. Construct through Scara2 / Vertical2 or with an explicit kind.
class Arm2 {
 public:
  Arm2() = default;
  Arm2(const Arm2Params& p, ArmKind kind) : p_(p), kind_(kind) {}

  const Arm2Params& params() const { return p_; }
  ArmKind kind() const { return kind_; }

  /// Inertia matrix M(q), kg m^2, symmetric positive definite; q in rad.
  Mat<2> M(const Vec<2>& q) const;
  /// Coriolis/centrifugal matrix C(q, qd), kg m^2/s (C qd in N m); Christoffel symbols.
  Mat<2> C(const Vec<2>& q, const Vec<2>& qd) const;
  /// Gravity torque G(q) = dV/dq, N m (zero for Scara2).
  Vec<2> G(const Vec<2>& q) const;
  /// M(q), C(q, qd) qd and G(q) at once, with one cos/sin of q2 (the integrator's inner loop);
  /// equal to M(q), mul2(C(q, qd), qd) and G(q).
  void dynamics(const Vec<2>& q, const Vec<2>& qd, Mat<2>& m, Vec<2>& cqd, Vec<2>& g) const;
  /// Potential energy V(q), J (zero for Scara2, V = 0 at y = 0 for Vertical2).
  double potential(const Vec<2>& q) const;
  /// Kinetic energy of the links, J: 0.5 qd' M(q) qd.
  double kinetic(const Vec<2>& q, const Vec<2>& qd) const;

  /// End-effector position (x, y), m.
  Vec<2> p(const Vec<2>& q) const { return fk2(p_.l1, p_.l2, q); }
  /// End-effector Jacobian dp/dq, m/rad.
  Mat<2> J(const Vec<2>& q) const { return jacobian2(p_.l1, p_.l2, q); }
  /// Time derivative of J along qd (rad/s), m/(rad s).
  Mat<2> Jdot(const Vec<2>& q, const Vec<2>& qd) const {
    return jacobian2_dot(p_.l1, p_.l2, q, qd);
  }

 private:
  Arm2Params p_{};
  ArmKind kind_ = ArmKind::Scara2;
};

/// Horizontal 2-link arm (joints 1-2 of a SCARA): G = 0.
class Scara2 : public Arm2 {
 public:
  Scara2() : Arm2(Arm2Params{}, ArmKind::Scara2) {}
  explicit Scara2(const Arm2Params& p) : Arm2(p, ArmKind::Scara2) {}
};

/// Vertical-plane 2-link arm: gravity g along -y.
class Vertical2 : public Arm2 {
 public:
  Vertical2() : Arm2(Arm2Params{}, ArmKind::Vertical2) {}
  explicit Vertical2(const Arm2Params& p) : Arm2(p, ArmKind::Vertical2) {}
};

}  // namespace snarc::plant
