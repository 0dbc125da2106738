// Work and stiffness bounds of a scenario (see limits.hpp).
#include "snarc/sim/limits.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "snarc/plant/arm2.hpp"

namespace snarc::sim {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// The trajectory's period as the construction code samples it (s), plus its ramp.
double construction_span(const Scenario& s) {
  const TrajectorySpec& tr = s.trajectory;
  if (tr.kind == TrajectoryKind::Infinity) return tr.infinity.t_ramp + kTwoPi / tr.infinity.omega;
  double wmin = 0;
  for (const double w : tr.omega)
    if (w > 0 && (wmin == 0 || w < wmin)) wmin = w;
  return wmin > 0 ? kTwoPi / wmin : 1.0;
}

// Smallest eigenvalue of the analytic arm's link inertia M(q) over q2 (kg m^2), sampled
// every 1/64 turn and at q2 = 0 and pi, where the coupling term b cos q2 is extreme.
double min_link_inertia(const plant::Arm2Params& a) {
  const plant::Arm2 arm(a, plant::ArmKind::Scara2);  // M does not depend on gravity
  double lo = INFINITY;
  for (int k = 0; k <= 64; ++k) {
    const plant::Mat<2> m = arm.M({0.0, kTwoPi * k / 64.0});
    const double tr = m[0][0] + m[1][1], det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    lo = std::fmin(lo, 0.5 * tr - std::sqrt(std::fmax(0.0, 0.25 * tr * tr - det)));
  }
  return lo;
}

// The fastest mechanical mode of an analytic arm's joints (1/s), as an upper bound: the
// largest velocity slope of the torques at the link (viscous damping, the smooth friction's
// g(0) / v_eps, and with motors the back-EMF Kt Kb n^2 / R and rotor friction bm n^2) over
// the smallest inertia (link M(q) plus the smallest reflected rotor inertia n^2 Jm, Weyl);
// a stuck Stiction joint relaxes at 1 / stick_relax_time. `part` names the largest term.
double fastest_mechanical_mode(const Scenario& s, std::size_t& joint, std::string& part, double& slope, double& inertia) {
  const PlantSpec& ps = s.plant;
  double rotor = INFINITY;
  for (const auto& j : ps.joints) rotor = std::fmin(rotor, ps.motors_enabled ? j.motor.n * j.motor.n * j.motor.Jm : 0.0);
  inertia = min_link_inertia(ps.arm) + (std::isfinite(rotor) ? rotor : 0.0);
  double worst = 0;
  for (std::size_t i = 0; i < ps.joints.size(); ++i) {
    const JointSpec& j = ps.joints[i];
    const plant::FrictionParams& f = j.friction;
    const double damping = std::isnan(j.damping) ? 0.0 : j.damping;
    const double fric = f.model == plant::FrictionModel::Smooth && f.v_eps > 0
                            ? (f.v_stribeck > 0 ? std::fmax(f.Fc, f.Fs) : f.Fc) / f.v_eps
                            : 0.0;
    const auto& m = j.motor;
    const double motor = ps.motors_enabled && m.Lm == 0 && m.R > 0 ? m.Kt * m.Kb * m.n * m.n / m.R + m.bm * m.n * m.n : 0.0;
    const double total = damping + fric + motor;
    double rate = total / inertia;
    std::string name = fric >= damping && fric >= motor ? "friction.v_eps" : (motor >= damping ? "motor" : "damping");
    if (f.model == plant::FrictionModel::Stiction && f.stick_relax_time > 0 && 1.0 / f.stick_relax_time > rate) {
      rate = 1.0 / f.stick_relax_time;
      name = "friction.stick_relax_time";
    }
    if (rate > worst) {
      worst = rate;
      joint = i;
      part = name;
      slope = total;
    }
  }
  return worst;
}

}  // namespace

WorkEstimate estimate_work(const Scenario& s) {
  WorkEstimate w;
  const double n = static_cast<double>(s.joints());
  const double c = static_cast<double>(s.controllers.size());
  w.samples = s.duration / s.sample_period;
  w.substeps = std::round(s.sample_period / s.plant.h_int);
  w.joint_steps = w.samples * w.substeps * std::max(1.0, n) * std::max(1.0, c);
  w.construction_samples = construction_span(s) / 1e-3;
  // Series CSV: t, 9 columns per joint, alpha, x, y, x_d, y_d; about 12 bytes per field.
  const double fields = 2.0 + 9.0 * n + (n == 2 ? 4.0 : 0.0);
  w.series_bytes = w.samples * c * fields * 12.0;
  return w;
}

std::string check_limits(const Scenario& s) {
  const WorkEstimate w = estimate_work(s);
  std::ostringstream o;
  // Construction: one period sampled every 1 ms.
  if (!(w.construction_samples <= kMaxConstructionSamples)) {
    const bool inf = s.trajectory.kind == TrajectoryKind::Infinity;
    o << (inf ? "trajectory.omega" : "trajectory.omega (smallest)") << ": the trajectory's period"
      << (inf && s.trajectory.infinity.t_ramp > 0 ? " plus t_ramp" : "") << " is " << w.construction_samples * 1e-3
      << " s; construction samples it every 1 ms and allows at most " << kMaxConstructionSamples
      << " samples (a period of at most " << kMaxConstructionSamples * 1e-3
      << " s): raise omega (or shorten t_ramp)";
    return o.str();
  }
  // Plant work: every controller integrates the whole run.
  if (!(w.joint_steps <= s.max_work)) {
    o << "timing: the run needs " << w.joint_steps << " joint integration steps (" << w.samples << " samples x "
      << w.substeps << " plant steps x " << s.joints() << " joints x " << s.controllers.size()
      << " controllers), above timing.max_work = " << s.max_work
      << " (about 4 minutes of computing per 1e9 here); raise timing.max_work to accept it, or use a larger plant_step, "
         "a shorter duration or fewer controllers";
    return o.str();
  }
  // Stiffness: the motor's electrical pole R / Lm against the RK4 step (for dopri5 against its
  // largest step, so that its step control is driven by accuracy, not by stability).
  const char* const needs = s.plant.integrator == plant::Integrator::Dopri5 ? "dopri5 needs a largest step plant_step <= "
                                                                             : "RK4 needs plant_step <= ";
  if (s.plant.motors_enabled) {
    for (std::size_t i = 0; i < s.plant.joints.size(); ++i) {
      const auto& m = s.plant.joints[i].motor;
      if (!(m.Lm > 0)) continue;
      const double lambda = m.R / m.Lm;
      if (lambda * s.plant.h_int > kRk4StableLambdaH) {
        o << "plant.joints[" << i << "].motor.Lm: the motor's electrical pole R / Lm = " << lambda
          << " 1/s is too fast for timing.plant_step " << s.plant.h_int << " s ("  << needs
          << kRk4StableLambdaH << " Lm / R = " << kRk4StableLambdaH / lambda
          << " s); use a plant_step that small (it must divide sample_period), or Lm: 0 for the quasi-static current";
        return o.str();
      }
    }
  }
  // Stiffness: the analytic arm's fastest mechanical mode (friction, damping, back-EMF).
  if (s.plant.kind != PlantKind::Mujoco && s.plant.joints.size() == 2) {
    std::size_t j = 0;
    std::string part;
    double slope = 0, inertia = 0;
    const double lambda = fastest_mechanical_mode(s, j, part, slope, inertia);
    if (lambda * s.plant.h_int > kRk4StableLambdaH) {
      o << "plant.joints[" << j << "]." << part << ": the joint's fastest mechanical mode is about " << lambda
        << " 1/s (";
      if (part == "friction.stick_relax_time") o << "1 / stick_relax_time";
      else o << "velocity slope " << slope << " N m s/rad of damping, smooth friction g(0) / v_eps and motor back-EMF over the smallest inertia " << inertia << " kg m^2";
      o << "), too fast for timing.plant_step " << s.plant.h_int << " s ("  << needs << kRk4StableLambdaH / lambda
        << " s); use a plant_step that small (it must divide sample_period), or a wider friction.v_eps";
      return o.str();
    }
  }
  return "";
}

std::string run_verdict(const Scenario& s, const RunResult& r, std::string& warning) {
  warning.clear();
  std::ostringstream o;
  if (r.samples > 0 && r.rejected_samples >= r.samples) {
    o << "the controller rejected every one of the " << r.samples << " samples (its output was held): no control happened";
    return o.str();
  }
  if (r.completed && r.final_samples == 0) {
    o << "the final window (timing.final_window = " << s.final_window << " s) holds no sample, so e_f means nothing";
    return o.str();
  }
  for (std::size_t j = 0; j < r.joints.size(); ++j) {
    const JointIndices& x = r.joints[j];
    for (const double v : {x.rms_e, x.rms_u, x.e_M, x.e_f, x.u_peak_cmd, x.u_peak_applied, x.tv_per_s})
      if (!std::isfinite(v)) {
        o << "an index of joint " << j << " is not finite (values overflowed)";
        return o.str();
      }
  }
  if (!r.estimates_finite) return "the controller's estimates (q_hat, qhat_dot, ||W_hat||, alpha_hat) became non-finite";
  double worst = 0;
  std::size_t wj = 0;
  for (std::size_t j = 0; j < r.joints.size(); ++j)
    if (r.joints[j].frac_at_limit > worst) {
      worst = r.joints[j].frac_at_limit;
      wj = j;
    }
  if (worst > kLimitShareWarn) {
    o << "joint " << wj << " was at the actuator limit for " << 100.0 * worst << " % of the samples (above "
      << 100.0 * kLimitShareWarn << " %): the result is dominated by saturation";
    warning = o.str();
  }
  return "";
}

}  // namespace snarc::sim
