// Friction laws and the 2-joint stick/slip solve.
#include "snarc/plant/friction.hpp"

#include <cmath>

#include "snarc/plant/kinematics2.hpp"

namespace snarc::plant {

namespace {
bool finite_nonneg(double v) { return std::isfinite(v) && v >= 0.0; }
bool finite_pos(double v) { return std::isfinite(v) && v > 0.0; }
double sgn(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }
}  // namespace

// Check every field, first failure wins.
Validation FrictionParams::validate() const {
  if (!finite_nonneg(Fc)) return invalid("Fc");
  if (!finite_nonneg(Fs)) return invalid("Fs");
  const bool uses_fs = model == FrictionModel::Stiction || v_stribeck > 0.0;
  if (uses_fs && Fs < Fc) return invalid("Fs");
  if (!finite_nonneg(v_stribeck)) return invalid("v_stribeck");
  if (!finite_pos(v_eps)) return invalid("v_eps");
  if (!finite_pos(v_band)) return invalid("v_band");
  if (!finite_nonneg(stick_relax_time)) return invalid("stick_relax_time");
  return {};
}

// Coulomb level with the optional Stribeck bump.
double friction_level(const FrictionParams& p, double v) {
  if (p.v_stribeck > 0.0) {
    const double r = v / p.v_stribeck;
    return p.Fc + (p.Fs - p.Fc) * std::exp(-r * r);
  }
  return p.Fc;
}

// tanh-smoothed sign times the level.
double friction_smooth(const FrictionParams& p, double v) {
  if (p.model == FrictionModel::None) return 0.0;
  return friction_level(p, v) * std::tanh(v / p.v_eps);
}

// Mixed solve: stuck joints have known qdd and unknown f, the others the reverse. A joint
// whose required stick force exceeds Fs is released (never re-stuck within one call), so
// the loop ends after at most three passes.
bool solve_with_friction(const Mat<2>& M, const Vec<2>& b, const Vec<2>& qd,
                         const std::array<FrictionParams, 2>& fr, Vec<2>& qdd, Vec<2>& f) {
  bool stuck[2]{};
  Vec<2> a_stick{0.0, 0.0};
  Vec<2> f_slip{0.0, 0.0};
  // Classify joints and set the slip friction of the free ones.
  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const FrictionParams& p = fr[k];
    switch (p.model) {
      case FrictionModel::None: f_slip[k] = 0.0; break;
      case FrictionModel::Smooth: f_slip[k] = friction_smooth(p, qd[k]); break;
      case FrictionModel::Stiction:
        if (std::fabs(qd[k]) < p.v_band) {
          stuck[k] = true;
          a_stick[k] = p.stick_relax_time > 0.0 ? -qd[k] / p.stick_relax_time : 0.0;
        } else {
          f_slip[k] = friction_level(p, qd[k]) * sgn(qd[k]);
        }
        break;
    }
  }
  for (int pass = 0; pass < 3; ++pass) {
    // Solve the mixed system for the current stick set.
    if (!stuck[0] && !stuck[1]) {
      f = f_slip;
      return solve2(M, {b[0] - f[0], b[1] - f[1]}, qdd);
    }
    if (stuck[0] && stuck[1]) {
      qdd = a_stick;
      const Vec<2> ma = mul2(M, qdd);
      f = {b[0] - ma[0], b[1] - ma[1]};
    } else {
      const std::size_t s = stuck[0] ? 0U : 1U;
      const std::size_t o = 1U - s;
      if (!(M[o][o] > 0.0)) return false;
      qdd[s] = a_stick[s];
      f[o] = f_slip[o];
      qdd[o] = (b[o] - f[o] - M[o][s] * qdd[s]) / M[o][o];
      f[s] = b[s] - M[s][s] * qdd[s] - M[s][o] * qdd[o];
    }
    // Release the joints whose stick force exceeds the static level.
    bool released = false;
    for (std::size_t k = 0; k < 2; ++k) {
      if (stuck[k] && std::fabs(f[k]) > fr[k].Fs) {
        stuck[k] = false;
        f_slip[k] = friction_level(fr[k], qd[k]) * sgn(f[k]);
        released = true;
      }
    }
    if (!released) return true;
  }
  return true;
}

}  // namespace snarc::plant
