// AnalyticPlant2: composition of the closed-form parts and the RK4 integrator.
#include "snarc/plant/analytic_plant2.hpp"

#include <cmath>

namespace snarc::plant {

namespace {
bool finite2(const Vec<2>& v) { return std::isfinite(v[0]) && std::isfinite(v[1]); }
Validation in_part(Validation v, const char* part, int index) {
  v.part = part;
  v.index = index;
  return v;
}
}  // namespace

// Fixed messages for logs.
const char* to_string(PlantStatus s) {
  switch (s) {
    case PlantStatus::Ok: return "ok";
    case PlantStatus::InvalidParams: return "plant parameters invalid";
    case PlantStatus::InvalidStep: return "advance step h must be finite and > 0";
    case PlantStatus::StepNotMultiple: return "advance step h is not a multiple of h_int";
    case PlantStatus::NonFiniteInput: return "non-finite input to the plant";
    case PlantStatus::SolveFailed: return "singular inertia or non-finite plant state";
  }
  return "unknown plant status";
}

// Validate the parts in a fixed order, first failure wins.
Validation AnalyticPlant2Params::validate() const {
  if (auto v = arm_params.validate(); !v) return in_part(v, "arm", -1);
  for (int k = 0; k < 2; ++k) {
    const auto j = static_cast<std::size_t>(k);
    if (!(std::isfinite(D[j]) && D[j] >= 0.0)) return in_part(invalid("D"), "", k);
    if (auto v = friction[j].validate(); !v) return in_part(v, "friction", k);
    if (auto v = motor[j].validate(); !v) return in_part(v, "motor", k);
    if (auto v = disturbance[j].validate(); !v) return in_part(v, "disturbance", k);
  }
  if (!(std::isfinite(h_int) && h_int > 0.0)) return invalid("h_int");
  return {};
}

// Precompute the reflected motor terms and the disturbance tables.
AnalyticPlant2::AnalyticPlant2(const AnalyticPlant2Params& p)
    : p_(p), validation_(p.validate()), arm_(p.arm_params, p.arm) {
  config_ = validation_ ? PlantStatus::Ok : PlantStatus::InvalidParams;
  last_ = config_;
  for (std::size_t k = 0; k < 2; ++k) {
    dist_[k] = Disturbance(p.disturbance[k]);
    jr_[k] = p.motors_enabled ? reflected_inertia(p.motor[k]) : 0.0;
    dtot_[k] = p.D[k] + (p.motors_enabled ? reflected_damping(p.motor[k]) : 0.0);
  }
}

// Rest the currents at their u = 0 value and clear the torque average.
void AnalyticPlant2::reset(const Vec<2>& q0, const Vec<2>& qd0) {
  if (config_ != PlantStatus::Ok) return;
  if (!finite2(q0) || !finite2(qd0)) {
    last_ = PlantStatus::NonFiniteInput;
    return;
  }
  q_ = q0;
  qd_ = qd0;
  const State x{q_, qd_, {0.0, 0.0}};
  for (std::size_t k = 0; k < 2; ++k) i_[k] = joint_current(k, x, {0.0, 0.0});
  tau_avg_ = {0.0, 0.0};
  last_ = PlantStatus::Ok;
}

// Quasi-static or state current of joint k.
double AnalyticPlant2::joint_current(std::size_t k, const State& x, const Vec<2>& u) const {
  if (!p_.motors_enabled) return 0.0;
  const DcMotorParams& m = p_.motor[k];
  return m.Lm > 0.0 ? x.i[k] : current_quasi_static(m, u[k], x.qd[k]);
}

// Right-hand side: motor torque, bias torques, friction solve, current rates.
bool AnalyticPlant2::deriv(double t, const State& x, const Vec<2>& u, State& dx,
                           Vec<2>& tau) const {
  Mat<2> M{};
  Vec<2> cqd{}, g{};
  arm_.dynamics(x.q, x.qd, M, cqd, g);
  M[0][0] += jr_[0];
  M[1][1] += jr_[1];
  Vec<2> b{};
  for (std::size_t k = 0; k < 2; ++k) {
    const double ik = joint_current(k, x, u);
    tau[k] = p_.motors_enabled ? link_torque(p_.motor[k], ik) : 0.0;
    b[k] = tau[k] - cqd[k] - dtot_[k] * x.qd[k] - g[k] - (dist_[k].active() ? dist_[k](t) : 0.0);
    const DcMotorParams& m = p_.motor[k];
    dx.i[k] = (p_.motors_enabled && m.Lm > 0.0) ? current_rate(m, u[k], x.i[k], x.qd[k]) : 0.0;
  }
  Vec<2> f{};
  dx.q = x.qd;
  return solve_with_friction(M, b, x.qd, p_.friction, dx.qd, f);
}

// Classic RK4 over round(h / h_int) substeps; state is committed only if all went well.
void AnalyticPlant2::advance(double t, double h, const Vec<2>& u_in) {
  if (config_ != PlantStatus::Ok) return;
  if (!(std::isfinite(h) && h > 0.0)) {
    last_ = PlantStatus::InvalidStep;
    return;
  }
  const double ratio = h / p_.h_int;
  const double nsub_d = std::round(ratio);
  if (nsub_d < 1.0 || std::fabs(nsub_d * p_.h_int - h) > 1e-9 * h) {
    last_ = PlantStatus::StepNotMultiple;
    return;
  }
  if (!std::isfinite(t) || !finite2(u_in)) {
    last_ = PlantStatus::NonFiniteInput;
    return;
  }
  const Vec<2> u{clamp_voltage(p_.motor[0], u_in[0]), clamp_voltage(p_.motor[1], u_in[1])};
  const long nsub = static_cast<long>(nsub_d);
  const double dt = h / nsub_d;
  State x{q_, qd_, i_};
  Vec<2> tau_sum{0.0, 0.0};
  // Stage combination x + c * k, reused by the four stages.
  auto axpy = [](const State& a, double c, const State& k) {
    State r;
    for (std::size_t j = 0; j < 2; ++j) {
      r.q[j] = a.q[j] + c * k.q[j];
      r.qd[j] = a.qd[j] + c * k.qd[j];
      r.i[j] = a.i[j] + c * k.i[j];
    }
    return r;
  };
  for (long s = 0; s < nsub; ++s) {
    const double ts = t + static_cast<double>(s) * dt;
    State k1, k2, k3, k4;
    Vec<2> t1, t2, t3, t4;
    bool ok = deriv(ts, x, u, k1, t1);
    ok = ok && deriv(ts + 0.5 * dt, axpy(x, 0.5 * dt, k1), u, k2, t2);
    ok = ok && deriv(ts + 0.5 * dt, axpy(x, 0.5 * dt, k2), u, k3, t3);
    ok = ok && deriv(ts + dt, axpy(x, dt, k3), u, k4, t4);
    if (!ok) {
      last_ = PlantStatus::SolveFailed;
      return;
    }
    for (std::size_t j = 0; j < 2; ++j) {
      x.q[j] += dt / 6.0 * (k1.q[j] + 2.0 * k2.q[j] + 2.0 * k3.q[j] + k4.q[j]);
      x.qd[j] += dt / 6.0 * (k1.qd[j] + 2.0 * k2.qd[j] + 2.0 * k3.qd[j] + k4.qd[j]);
      x.i[j] += dt / 6.0 * (k1.i[j] + 2.0 * k2.i[j] + 2.0 * k3.i[j] + k4.i[j]);
      tau_sum[j] += (t1[j] + 2.0 * t2[j] + 2.0 * t3[j] + t4[j]) / 6.0;
    }
  }
  if (!finite2(x.q) || !finite2(x.qd) || !finite2(x.i)) {
    last_ = PlantStatus::SolveFailed;
    return;
  }
  q_ = x.q;
  qd_ = x.qd;
  for (std::size_t k = 0; k < 2; ++k) {
    i_[k] = joint_current(k, x, u);
    tau_avg_[k] = tau_sum[k] / nsub_d;
  }
  last_ = PlantStatus::Ok;
}

// M + diag(n^2 Jm).
Mat<2> AnalyticPlant2::total_inertia(const Vec<2>& q) const {
  Mat<2> M = arm_.M(q);
  M[0][0] += jr_[0];
  M[1][1] += jr_[1];
  return M;
}

// Kinetic energy with reflected rotor inertia plus potential.
double AnalyticPlant2::energy(const Vec<2>& q, const Vec<2>& qd) const {
  const Vec<2> mqd = mul2(total_inertia(q), qd);
  return 0.5 * (qd[0] * mqd[0] + qd[1] * mqd[1]) + arm_.potential(q);
}

// Link torque from the rigid-body model, then the quasi-static motor inverse.
bool AnalyticPlant2::inverse_dynamics_voltage(const Vec<2>& q, const Vec<2>& qd,
                                              const Vec<2>& qdd, Vec<2>& u) const {
  if (config_ != PlantStatus::Ok || !p_.motors_enabled) return false;
  if (!(p_.motor[0].Kt > 0.0 && p_.motor[1].Kt > 0.0)) return false;
  const Vec<2> mqdd = mul2(total_inertia(q), qdd);
  const Vec<2> cqd = mul2(arm_.C(q, qd), qd);
  const Vec<2> g = arm_.G(q);
  for (std::size_t k = 0; k < 2; ++k) {
    const double tau = mqdd[k] + cqd[k] + dtot_[k] * qd[k] + g[k] +
                       friction_smooth(p_.friction[k], qd[k]);
    u[k] = voltage_for_torque(p_.motor[k], tau, qd[k]);
  }
  return true;
}

}  // namespace snarc::plant
