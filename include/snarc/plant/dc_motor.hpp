// Geared permanent-magnet DC motor driven by a voltage, seen from the link it drives.
// Electrical: Lm di/dt = u - R i - Kb n qd (qd: link velocity, n qd: rotor velocity).
// Mechanical (link side): tau = eta n Kt i; the rotor adds n^2 Jm inertia and n^2 bm damping.
// With Lm = 0 the current is quasi-static: i = (u - Kb n qd) / R. Shared by every plant
// backend (the MuJoCo backend uses it with Lm = 0).
#pragma once

#include "snarc/plant/validation.hpp"

namespace snarc::plant {

/// One motor + gearbox + amplifier limit. Defaults: a 24 V-class servo motor (assumptions,
/// see docs/plant-model.md).
struct DcMotorParams {
  double Kt = 0.10;      ///< torque constant, N m/A
  double Kb = 0.10;      ///< back-EMF constant, V s/rad (rotor side)
  double R = 2.0;        ///< winding resistance, Ohm
  double Lm = 0.0;       ///< winding inductance, H (0: quasi-static current)
  double n = 100.0;      ///< gear ratio (rotor turns per link turn), >= 1
  double eta = 0.85;     ///< gearbox efficiency in (0, 1], applied in both power directions
  double Jm = 1.2e-5;    ///< rotor + gear inertia at the rotor, kg m^2
  double bm = 1.0e-5;    ///< rotor viscous friction, N m s/rad at the rotor
  double u_max = 24.0;   ///< amplifier voltage limit, V (|u| is clamped to this)

  /// Kt, Kb, Jm, bm >= 0; R, u_max > 0; Lm >= 0; n >= 1; 0 < eta <= 1; all finite.
  Validation validate() const;
};

/// Rotor inertia reflected to the link, kg m^2: n^2 Jm.
constexpr double reflected_inertia(const DcMotorParams& p) { return p.n * p.n * p.Jm; }

/// Rotor viscous friction reflected to the link, N m s/rad: n^2 bm.
constexpr double reflected_damping(const DcMotorParams& p) { return p.n * p.n * p.bm; }

/// Back-EMF, V, at link velocity qd (rad/s): Kb n qd.
constexpr double back_emf(const DcMotorParams& p, double qd) { return p.Kb * p.n * qd; }

/// Voltage clamped to [-u_max, u_max], V. NaN maps to 0 V.
constexpr double clamp_voltage(const DcMotorParams& p, double u) {
  if (!(u == u)) return 0.0;
  return u > p.u_max ? p.u_max : (u < -p.u_max ? -p.u_max : u);
}

/// Quasi-static current, A, for voltage u (V) at link velocity qd (rad/s).
constexpr double current_quasi_static(const DcMotorParams& p, double u, double qd) {
  return (u - back_emf(p, qd)) / p.R;
}

/// di/dt, A/s, for voltage u (V), current i (A), link velocity qd (rad/s); needs Lm > 0.
constexpr double current_rate(const DcMotorParams& p, double u, double i, double qd) {
  return (u - p.R * i - back_emf(p, qd)) / p.Lm;
}

/// Link-side motor torque, N m, for current i (A): eta n Kt i.
constexpr double link_torque(const DcMotorParams& p, double i) { return p.eta * p.n * p.Kt * i; }

/// Inverse of the quasi-static motor: voltage (V) giving link torque tau (N m) at link
/// velocity qd (rad/s); not clamped. Needs Kt > 0.
constexpr double voltage_for_torque(const DcMotorParams& p, double tau, double qd) {
  return p.R * tau / (p.eta * p.n * p.Kt) + back_emf(p, qd);
}

}  // namespace snarc::plant
