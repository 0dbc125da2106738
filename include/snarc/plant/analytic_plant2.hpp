// Closed-form 2-joint plant: arm (Scara2 or Vertical2) + viscous damping + dry friction +
// one geared DC motor per joint + disturbance, integrated with fixed-step RK4 or with the
// error-controlled Dormand-Prince 5(4) pair.
//
//   (M(q) + diag(n^2 Jm)) qdd + C(q,qd) qd + (D + diag(n^2 bm)) qd + G(q) + f + tau_d = tau_m
//   tau_m = eta n Kt i,  Lm di/dt = u - R i - Kb n qd  (or i = (u - Kb n qd)/R when Lm = 0)
//
// State: q, qd, and the currents of the joints with Lm > 0. No heap use after construction.
#pragma once

#include <array>

#include "snarc/plant/arm2.hpp"
#include "snarc/plant/dc_motor.hpp"
#include "snarc/plant/disturbance.hpp"
#include "snarc/plant/friction.hpp"
#include "snarc/plant/integrator.hpp"
#include "snarc/plant/plant.hpp"
#include "snarc/plant/validation.hpp"

namespace snarc::plant {

/// Outcome of the last reset()/advance(); the plant never throws.
enum class PlantStatus {
  Ok = 0,
  InvalidParams,     ///< constructed with params that fail validate(): calls are no-ops
  InvalidStep,       ///< h <= 0 or not finite: state unchanged
  StepNotMultiple,   ///< h is not an integer multiple of h_int (rel. tol 1e-9): unchanged
  NonFiniteInput,    ///< NaN/Inf in t, u, q0 or qd0: state unchanged
  SolveFailed,       ///< singular inertia or non-finite state during integration
  StepLimit,         ///< Dopri5: more than max_steps trial steps in one advance(): unchanged
};

/// Fixed description of a PlantStatus (static storage).
const char* to_string(PlantStatus s);

/// Everything the analytic plant is made of. Defaults: the IBM 7547-like SCARA of
/// docs/plant-model.md with smooth Coulomb friction, quasi-static motors, no disturbance.
struct AnalyticPlant2Params {
  ArmKind arm = ArmKind::Scara2;
  Arm2Params arm_params{};
  Vec<2> D{1.0, 0.5};                      ///< link viscous damping, N m s/rad
  std::array<FrictionParams, 2> friction{};
  std::array<DcMotorParams, 2> motor{};
  bool motors_enabled = true;              ///< false: no motor at all (no torque, no n^2 Jm)
  std::array<DisturbanceParams, 2> disturbance{};
  double h_int = 1e-4;                     ///< RK4 step, s; must divide every advance() h
                                           ///< (Dopri5: the largest step, same rule)
  Integrator integrator = Integrator::Rk4;
  /// Dopri5 local error tolerance per state component y (q rad, qd rad/s, i A): a step is
  /// accepted when the RMS of err_k / (tolerance (1 + |y_k|)) is <= 1 (mixed absolute and
  /// relative test with one number, SI units).
  double tolerance = 1e-8;
  long max_steps = 1000;                   ///< Dopri5 trial steps allowed per advance()

  /// All parts valid, D >= 0 finite, h_int > 0 finite, 1e-14 <= tolerance <= 1e-2,
  /// max_steps >= 1. A bad part sets Validation::part
  /// ("arm", "friction", "motor", "disturbance") and index (joint) besides field.
  Validation validate() const;
};

/// The analytic plant. Copyable; two copies advanced with the same inputs stay bit-identical.
class AnalyticPlant2 final : public Plant<2> {
 public:
  /// Build from params; if they are invalid, status() is InvalidParams and every call is a
  /// no-op (inverse_dynamics_voltage returns false).
  explicit AnalyticPlant2(const AnalyticPlant2Params& p = {});

  /// q0 (rad), qd0 (rad/s); currents to their quasi-static value at u = 0 (zero for Lm > 0).
  void reset(const Vec<2>& q0, const Vec<2>& qd0) override;
  /// Advance from t (s) by h (s) holding u (V, clamped to +/-u_max): round(h/h_int) RK4
  /// steps, or Dopri5 steps of at most h_int that end exactly at t + h. On a bad h or input,
  /// last_status() says why and the state is unchanged.
  void advance(double t, double h, const Vec<2>& u) override;

  const Vec<2>& q() const override { return q_; }
  const Vec<2>& qd() const override { return qd_; }
  /// Mean link-side motor torque (N m) over the last advance (the integrator's quadrature of tau_m).
  const Vec<2>& applied_torque() const override { return tau_avg_; }

  /// u (V) such that the quasi-static motor (Lm di/dt ignored) gives link acceleration qdd
  /// (rad/s^2) at (q rad, qd rad/s) with no disturbance; friction enters through
  /// friction_smooth() for every model (exact for Smooth/None, an approximation of Stiction).
  /// Not clamped to u_max. False when params are invalid, motors disabled or Kt = 0.
  bool inverse_dynamics_voltage(const Vec<2>& q, const Vec<2>& qd, const Vec<2>& qdd,
                                Vec<2>& u) const override;

  /// Mechanical energy, J: 0.5 qd'(M + diag(n^2 Jm)) qd + V(q) (magnetic energy excluded).
  double energy() const { return energy(q_, qd_); }
  double energy(const Vec<2>& q, const Vec<2>& qd) const;
  /// M(q) + diag(n^2 Jm), kg m^2.
  Mat<2> total_inertia(const Vec<2>& q) const;
  /// Motor currents, A, at the end of the last advance (quasi-static ones evaluated there).
  const Vec<2>& current() const { return i_; }

  PlantStatus status() const { return config_; }
  const Validation& validation() const { return validation_; }
  PlantStatus last_status() const { return last_; }
  const char* last_failure() const override { return last_ == PlantStatus::Ok ? nullptr : to_string(last_); }
  const AnalyticPlant2Params& params() const { return p_; }
  const Arm2& arm() const { return arm_; }
  /// Dopri5: trial steps (accepted + rejected) of the last advance; RK4: its substeps.
  long last_steps() const { return last_steps_; }
  const std::array<Disturbance, 2>& disturbance() const { return dist_; }

 private:
  struct State {
    Vec<2> q, qd, i;
  };
  // Time derivative of the state at time t with voltage u; tau gets the motor torque.
  bool deriv(double t, const State& x, const Vec<2>& u, State& dx, Vec<2>& tau) const;
  // One advance with each integrator from state x (committed by advance() on success).
  // tau_avg gets the mean motor torque over the advance (N m).
  PlantStatus advance_rk4(double t, double h, const Vec<2>& u, State& x, Vec<2>& tau_avg);
  PlantStatus advance_dopri5(double t, double h, const Vec<2>& u, State& x, Vec<2>& tau_avg);
  // Current of joint k: the state for Lm > 0, quasi-static otherwise.
  double joint_current(std::size_t k, const State& x, const Vec<2>& u) const;

  AnalyticPlant2Params p_;
  Validation validation_;
  PlantStatus config_ = PlantStatus::Ok;
  PlantStatus last_ = PlantStatus::Ok;
  Arm2 arm_;
  std::array<Disturbance, 2> dist_{};
  Vec<2> jr_{0.0, 0.0};    ///< reflected rotor inertia per joint, kg m^2
  Vec<2> dtot_{0.0, 0.0};  ///< D + n^2 bm per joint, N m s/rad
  Vec<2> q_{0.0, 0.0}, qd_{0.0, 0.0}, i_{0.0, 0.0}, tau_avg_{0.0, 0.0};
  double h_next_ = 0.0;   ///< Dopri5: step proposed by the last accepted step, s (0: h_int)
  long last_steps_ = 0;
};

}  // namespace snarc::plant
