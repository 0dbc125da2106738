// The resolved scenario as YAML: every field written out, numbers in their shortest exact
// form, in the layout the loader reads (docs/scenarios.md).
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "snarc/io/scenario_io.hpp"
#include "yaml_reader.hpp"

namespace snarc::io {

namespace {

using detail::number_text;

std::string num(double x) { return number_text(x); }

// Double-quoted YAML string with escapes.
std::string quote(const std::string& s) {
  std::string o = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      o += '\\';
      o += static_cast<char>(c);
    } else if (c == '\n') {
      o += "\\n";
    } else if (c == '\t') {
      o += "\\t";
    } else if (c < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", c);
      o += b;
    } else {
      o += static_cast<char>(c);
    }
  }
  return o + "\"";
}

// A name as a plain scalar when that reads back as the same string, else quoted.
std::string name_text(const std::string& s) {
  bool plain = !s.empty() && (std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_');
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    plain = plain && (std::isalnum(c) || c == '_' || c == '-' || c == '.');
  }
  for (const char* word : {"true", "false", "yes", "no", "on", "off", "null", "True", "False", "Yes", "No", "On", "Off", "Null", "TRUE", "FALSE", "NULL", "YES", "NO", "ON", "OFF", "y", "n", "Y", "N"})
    plain = plain && s != word;
  return plain ? s : quote(s);
}

// [a, b, c]
std::string list(const std::vector<double>& v) {
  std::string o = "[";
  for (std::size_t i = 0; i < v.size(); ++i) o += (i ? ", " : "") + num(v[i]);
  return o + "]";
}
// One number when every entry is equal (the scalar form a scenario accepts), else a list.
std::string scalar_or_list(const std::vector<double>& v) {
  for (double x : v)
    if (number_text(x) != number_text(v.front())) return list(v);
  return v.empty() ? list(v) : num(v.front());
}
std::string list(const std::vector<std::size_t>& v) {
  std::string o = "[";
  for (std::size_t i = 0; i < v.size(); ++i) o += (i ? ", " : "") + std::to_string(v[i]);
  return o + "]";
}

const char* b(bool x) { return x ? "true" : "false"; }

const char* sat_kind(core::SaturationKind k) {
  switch (k) {
    case core::SaturationKind::Identity: return "identity";
    case core::SaturationKind::Tanh: return "tanh";
    case core::SaturationKind::LinearTanh: return "linear_tanh";
  }
  return "linear_tanh";
}

const char* friction_model(plant::FrictionModel m) {
  switch (m) {
    case plant::FrictionModel::None: return "none";
    case plant::FrictionModel::Smooth: return "smooth";
    case plant::FrictionModel::Stiction: return "stiction";
  }
  return "smooth";
}

// Saturations as one {kind, M, L} per joint.
std::string sats(const std::vector<sim::SaturationSpec>& s) {
  std::string o = "[";
  for (std::size_t i = 0; i < s.size(); ++i)
    o += std::string(i ? ", " : "") + "{kind: " + sat_kind(s[i].kind) + ", M: " + num(s[i].M) + ", L: " + num(s[i].L) + "}";
  return o + "]";
}

// K1 as its diagonal when diagonal, else as rows.
std::string k1(const std::vector<double>& k, std::size_t n) {
  bool diag = true;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j && k[i * n + j] != 0.0) diag = false;
  std::string o = "[";
  for (std::size_t i = 0; i < n; ++i) {
    if (diag) {
      o += (i ? ", " : "") + num(k[i * n + i]);
      continue;
    }
    o += i ? ", [" : "[";
    for (std::size_t j = 0; j < n; ++j) o += (j ? ", " : "") + num(k[i * n + j]);
    o += "]";
  }
  return o + "]";
}

void joint(std::ostringstream& o, const sim::JointSpec& j, bool mujoco, bool motors) {
  o << "    - ";
  if (mujoco) o << "mujoco_joint: " << quote(j.mujoco_joint) << "\n      ";
  o << "torque_limit: " << num(j.torque_limit) << "\n";
  if (!std::isnan(j.damping)) o << "      damping: " << num(j.damping) << "\n";  // not given: omitted
  if (!std::isnan(j.position_min)) o << "      position_min: " << num(j.position_min) << "\n";  // NaN: none
  if (!std::isnan(j.position_max)) o << "      position_max: " << num(j.position_max) << "\n";
  if (!std::isnan(j.velocity_max)) o << "      velocity_max: " << num(j.velocity_max) << "\n";
  const auto& f = j.friction;
  o << "      friction: {model: " << friction_model(f.model) << ", Fc: " << num(f.Fc) << ", Fs: " << num(f.Fs)
    << ", v_stribeck: " << num(f.v_stribeck) << ", v_eps: " << num(f.v_eps) << ", v_band: " << num(f.v_band)
    << ", stick_relax_time: " << num(f.stick_relax_time) << "}\n";
  // A torque-driven MuJoCo plant has no motor model: its (unused) motor block is not shown.
  const auto& m = j.motor;
  if (!mujoco || motors)
  o << "      motor: {Kt: " << num(m.Kt) << ", Kb: " << num(m.Kb) << ", R: " << num(m.R) << ", Lm: " << num(m.Lm)
    << ", n: " << num(m.n) << ", eta: " << num(m.eta) << ", Jm: " << num(m.Jm) << ", bm: " << num(m.bm)
    << ", u_max: " << num(m.u_max) << "}\n";
  const auto& e = j.encoder;
  o << "      encoder: {counts_per_rev: " << static_cast<long long>(e.counts_per_rev) << ", noise_std: " << num(e.noise_std)
    << ", seed: " << e.seed << "}\n";
  const auto& d = j.disturbance;
  o << "      disturbance: {sin_amp: " << num(d.sin_amp) << ", sin_omega: " << num(d.sin_omega)
    << ", sin_phase: " << num(d.sin_phase) << ", step_value: " << num(d.step_value) << ", step_time: "
    << num(d.step_time) << ", rand_std: " << num(d.rand_std) << ", rand_cutoff: " << num(d.rand_cutoff)
    << ", rand_terms: " << d.rand_terms << ", seed: " << d.seed << "}\n";
}

void snarc_fields(std::ostringstream& o, const sim::SnarcSpec& c, std::size_t n) {
  o << "    error_sat: " << sats(c.error_sat) << "\n";
  o << "    control_sat: " << sats(c.control_sat) << "\n";
  o << "    K1: " << k1(c.K1, n) << "\n";
  o << "    Lambda: " << list(c.Lambda) << "\n";
  o << "    kd: " << scalar_or_list(c.kd) << "\n";
  o << "    Gamma_W: " << list(c.Gamma_W) << "\n";
  o << "    gamma_alpha: " << num(c.gamma_alpha) << "\n";
  o << "    gamma_d: {gamma0: " << num(c.gamma_d.gamma0) << ", gamma_inf: " << num(c.gamma_d.gamma_inf)
    << ", tau: " << num(c.gamma_d.tau) << "}\n";
  o << "    nu: " << num(c.nu) << "\n";
  o << "    observer_start: " << (c.observer_start == core::ObserverStart::EstimateAtRest ? "at_rest" : "integral_zero")
    << "\n";
  const auto& net = c.network;
  o << "    network:\n      count: " << net.count << "\n      placement: "
    << (net.placement == sim::Placement::Grid        ? "grid"
        : net.placement == sim::Placement::Trajectory ? "trajectory"
                                                      : "arc_length") << "\n      width: " << num(net.width) << "\n";
  if (net.auto_scaling) o << "      scaling: auto\n";
  else o << "      scaling: {gain: " << list(net.gain) << ", offset: " << list(net.offset) << "}\n";
  if (net.placement == sim::Placement::Grid) o << "      grid: " << list(net.grid) << "\n";
  o << "      grid_margin: " << num(net.grid_margin) << "\n";
  const char* ws = c.weight_set == core::WeightSetKind::RowBall ? "row_ball"
                   : c.weight_set == core::WeightSetKind::Box   ? "box"
                                                                : "frobenius";
  o << "    projection:\n      kind: " << ws << "\n      w_bar: "
    << (c.weight_set == core::WeightSetKind::Frobenius ? num(c.w_bar.empty() ? 1.0 : c.w_bar[0]) : list(c.w_bar))
    << "\n      alpha_bar: " << num(c.alpha_bar) << "\n      alpha0: " << num(c.alpha0) << "\n      sigma_sup: ";
  if (c.sigma_sup == sim::SigmaSupMode::Trajectory) o << "trajectory\n";
  else if (c.sigma_sup == sim::SigmaSupMode::Global) o << "global\n";
  else o << num(c.sigma_sup_value) << "\n";
  o << "    allow_uncertified: " << b(c.allow_uncertified) << "\n";
  o << "    safety: {input_limit: " << num(c.safety.input_limit) << ", jump_limit: " << num(c.safety.jump_limit)
    << ", max_sample_period: " << num(c.safety.max_sample_period) << ", hold_limit: " << c.safety.hold_limit << "}\n";
}

}  // namespace

std::string dump_scenario(const sim::Scenario& s) {
  std::ostringstream o;
  const std::size_t n = s.joints();
  o << "# snarc scenario, resolved (every default written out)\n";
  o << "name: " << name_text(s.name) << "\nseed: " << s.seed << "\n";
  // timing
  o << "timing:\n  sample_period: " << num(s.sample_period) << "\n  plant_step: " << num(s.plant.h_int)
    << "\n  duration: " << num(s.duration) << "\n  final_window: " << num(s.final_window)
    << "\n  divergence_velocity: " << num(s.divergence_velocity) << "\n  max_work: " << num(s.max_work) << "\n";
  // Only a settle_time inside the run can be given (the default may lie beyond a short run).
  if (s.settle_time < s.duration) o << "  settle_time: " << num(s.settle_time) << "\n";
  // The integrator of an analytic arm (a mujoco plant has MuJoCo's own at plant_step).
  if (s.plant.kind != sim::PlantKind::Mujoco) {
    const bool dp = s.plant.integrator == plant::Integrator::Dopri5;
    o << "  integrator: " << (dp ? "dopri5" : "rk4") << "\n";
    if (dp) o << "  tolerance: " << num(s.plant.tolerance) << "\n";
  }
  // plant
  const bool mujoco = s.plant.kind == sim::PlantKind::Mujoco;
  const auto& a = s.plant.arm;
  o << "plant:\n  kind: "
    << (s.plant.kind == sim::PlantKind::Scara2 ? "scara2" : s.plant.kind == sim::PlantKind::Vertical2 ? "vertical2" : "mujoco")
    << "\n";
  // The analytic arm's data: not used by a MuJoCo plant, except its link lengths by the planar
  // infinity path.
  if (!mujoco || s.trajectory.kind == sim::TrajectoryKind::Infinity)
    o << "  arm: {l1: " << num(a.l1) << ", l2: " << num(a.l2) << ", m1: " << num(a.m1) << ", m2: " << num(a.m2)
      << ", lc1: " << num(a.lc1) << ", lc2: " << num(a.lc2) << ", I1: " << num(a.I1) << ", I2: " << num(a.I2)
      << ", g: " << num(a.g) << "}\n";
  if (mujoco) o << "  model: " << quote(s.plant.model) << "\n";
  o << "  motors_enabled: " << b(s.plant.motors_enabled) << "\n  pwm_bits: " << s.pwm_bits << "\n  joints:\n";
  for (const auto& j : s.plant.joints) joint(o, j, mujoco, s.plant.motors_enabled);
  // trajectory
  const auto& t = s.trajectory;
  if (t.kind == sim::TrajectoryKind::Infinity) {
    const auto& p = t.infinity;
    o << "trajectory:\n  kind: infinity\n  cx: " << num(p.cx) << "\n  cy: " << num(p.cy) << "\n  a: " << num(p.a)
      << "\n  omega: " << num(p.omega) << "\n  t_ramp: " << num(p.t_ramp)
      << "\n  elbow: " << (p.elbow == plant::Elbow::Up ? "up" : "down") << "\n  reach_margin: " << num(p.reach_margin)
      << "\n  min_abs_sin_q2: " << num(p.min_abs_sin_q2) << "\n";
  } else if (t.kind == sim::TrajectoryKind::Waypoints) {
    const auto& w = t.waypoints;
    o << "trajectory:\n  kind: waypoints\n  points:\n";
    for (const auto& p : w.points) o << "    - " << list(p) << "\n";
    if (!w.durations.empty()) o << "  durations: " << list(w.durations) << "\n";
    if (!w.max_velocity.empty()) o << "  max_velocity: " << list(w.max_velocity) << "\n";
    if (!w.max_acceleration.empty()) o << "  max_acceleration: " << list(w.max_acceleration) << "\n";
    if (w.durations.empty()) {
      // What the limits give (minimum-jerk peaks 15/8 D/T and 10/sqrt(3) D/T^2).
      std::vector<double> d;
      if (sim::waypoint_durations(w, d).empty()) o << "  # durations from the limits: " << list(d) << "\n";
    }
    o << "  repeat: " << b(w.repeat) << "\n";
  } else if (t.kind == sim::TrajectoryKind::Csv) {
    o << "trajectory:\n  kind: csv\n  file: " << quote(t.file) << "\n  repeat: " << b(t.table.repeat) << "\n  # "
      << t.table.t.size() << " rows over " << num(t.table.t.empty() ? 0.0 : t.table.t.back()) << " s, "
      << (t.table.qd.empty() ? "q only (cubic spline)" : "q, qd, qdd given (quintic Hermite)") << "\n";
  } else {
    o << "trajectory:\n  kind: joint_sinusoid\n  offset: " << list(t.offset) << "\n  amp: " << list(t.amp)
      << "\n  omega: " << list(t.omega) << "\n  phase: " << list(t.phase) << "\n";
  }
  // initial
  o << "initial:\n  q: " << list(s.q0) << "\n  relative: " << b(s.q0_relative) << "\n  qd: " << list(s.qd0) << "\n";
  // uncertainty (Monte Carlo runs)
  const auto& u = s.uncertainty;
  o << "uncertainty: {mass: " << num(u.mass) << ", friction: " << num(u.friction) << ", damping: " << num(u.damping)
    << ", motor: " << num(u.motor) << ", initial_q: " << num(u.initial_q) << ", disturbance: " << num(u.disturbance)
    << ", reseed_disturbance: " << b(u.reseed_disturbance) << "}\n";
  // controllers
  o << "controllers:\n";
  for (const auto& c : s.controllers) {
    o << "  - name: " << name_text(c.name) << "\n";
    switch (c.type) {
      case sim::ControllerType::Snarc:
        o << "    type: snarc\n";
        snarc_fields(o, c.snarc, n);
        break;
      case sim::ControllerType::Pd:
        o << "    type: pd\n    Kp: " << list(c.pd.Kp) << "\n    Kd: " << list(c.pd.Kd)
          << "\n    derivative_cutoff: " << num(c.pd.derivative_cutoff) << "\n";
        break;
      case sim::ControllerType::ComputedTorque:
        o << "    type: computed_torque\n    Kp: " << list(c.ct.Kp) << "\n    Kd: " << list(c.ct.Kd) << "\n";
        break;
    }
  }
  // tune (snarc tune only), when the scenario has the section
  if (s.tune.present) {
    const sim::TuneSpec& tn = s.tune;
    o << "tune:\n";
    if (!tn.controller.empty()) o << "  controller: " << name_text(tn.controller) << "\n";
    o << "  objective: " << tn.objective << "\n  robust: " << tn.robust << "\n  weight_rms: " << num(tn.weight_rms)
      << "\n  weight_tv: " << num(tn.weight_tv) << "\n  settle: " << num(tn.settle) << "\n  draws: " << tn.draws
      << "\n  holdout: " << tn.holdout << "\n  evals: " << tn.evals << "\n  time: " << num(tn.time)
      << "\n  seed: " << tn.seed << "\n  margin: " << num(tn.margin) << "\n  global: " << tn.global
      << "\n  local: " << tn.local << "\n  global_fraction: " << num(tn.global_fraction) << "\n";
    if (!tn.fixes.empty()) {
      o << "  fix:\n";
      for (const auto& fx : tn.fixes) o << "    " << quote(fx.name) << ": " << num(fx.value) << "\n";
    }
    if (!tn.bounds.empty()) {
      o << "  bounds:\n";
      for (const auto& bd : tn.bounds) o << "    " << quote(bd.name) << ": [" << num(bd.lo) << ", " << num(bd.hi) << "]\n";
    }
    if (!tn.count_choices.empty()) o << "  choices: {count: " << list(tn.count_choices) << "}\n";
  }
  return o.str();
}

}  // namespace snarc::io
