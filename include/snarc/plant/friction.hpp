// Joint friction at the link: Coulomb (+ optional Stribeck) either smoothed by tanh or as a
// Karnopp stick-slip model. Viscous damping D is not here: the plant adds D qd itself.
//
// Sign convention: the friction torque f enters the dynamics as M qdd = b - f, i.e. f > 0
// opposes positive motion.
#pragma once

#include <array>

#include "snarc/plant/plant.hpp"
#include "snarc/plant/validation.hpp"

namespace snarc::plant {

/// Which dry-friction law a joint uses.
enum class FrictionModel {
  None,      ///< no dry friction
  Smooth,    ///< f = g(qd) tanh(qd / v_eps): continuous, friendly to RK4
  Stiction,  ///< Karnopp: stick inside |qd| < v_band while |required| <= Fs, else slip
};

/// Dry friction of one joint, link side. Kinetic level g(v) = Fc + (Fs - Fc) exp(-(v/vs)^2)
/// when v_stribeck > 0 (Stribeck), else g(v) = Fc.
struct FrictionParams {
  FrictionModel model = FrictionModel::Smooth;
  double Fc = 0.5;                ///< Coulomb level, N m
  double Fs = 0.7;                ///< static (break-away) level, N m, Fs >= Fc
  double v_stribeck = 0.0;        ///< Stribeck velocity, rad/s (0: no Stribeck term)
  double v_eps = 0.01;            ///< tanh width of the Smooth model, rad/s
  double v_band = 1e-3;           ///< stick band of the Stiction model, rad/s
  double stick_relax_time = 1e-3; ///< stuck joint: qdd = -qd / this, s (0: qdd = 0)

  /// Levels >= 0, Fs >= Fc (Stiction / Stribeck), widths > 0, relax time >= 0, finite.
  Validation validate() const;
};

/// Kinetic level g(|v|) in N m (>= 0) at joint velocity v (rad/s).
double friction_level(const FrictionParams& p, double v);

/// Smooth friction torque (N m) at joint velocity v (rad/s): g(v) tanh(v / v_eps); zero for
/// None. Used by the Smooth model and by inverse dynamics for all models.
double friction_smooth(const FrictionParams& p, double v);

/// Accelerations and friction of the 2-joint system M qdd = b - f with per-joint friction.
/// M: 2x2 SPD (kg m^2), b: all torques except friction (N m), qd: joint velocities (rad/s).
/// Stiction joints inside the band stick (qdd_i = -qd_i / relax, or 0) while the friction
/// this needs stays within Fs; otherwise they slip with f_i = g(qd_i) sign(required f_i).
/// Outputs qdd (rad/s^2) and f (N m). Returns false if M is singular.
bool solve_with_friction(const Mat<2>& M, const Vec<2>& b, const Vec<2>& qd,
                         const std::array<FrictionParams, 2>& fr, Vec<2>& qdd, Vec<2>& f);

}  // namespace snarc::plant
