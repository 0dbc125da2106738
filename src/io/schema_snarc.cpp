// The paper's controller entry (type snarc): saturations, gains, network, projection sets.
#include <cmath>
#include <string>
#include <vector>

#include "schema.hpp"
#include "snarc/sim/trajectory_limits.hpp"

namespace snarc::io::detail {

namespace {

// kind name <-> enum.
core::SaturationKind sat_kind(const Value& v) {
  const std::size_t k = v.choice({"identity", "tanh", "linear_tanh"});
  return k == 0 ? core::SaturationKind::Identity
                : (k == 1 ? core::SaturationKind::Tanh : core::SaturationKind::LinearTanh);
}

// Saturations: {kind, M, L} for every joint (M, L a number or one per joint), or a sequence
// of one {kind, M, L} per joint. Then 0 < L < M for linear_tanh.
void read_sats(const Value& v, std::size_t n, std::vector<sim::SaturationSpec>& sats) {
  const std::vector<std::string> keys{"kind", "M", "L"};
  // The node to blame for joint i's key: the most specific one present.
  auto blame = [&](std::size_t i, const std::string& key) -> Value {
    const Value item = v.is_seq() ? v.at(i) : v;
    const Map m(item, keys);
    if (!m.has(key)) return item;
    const Value x = m.get(key);
    return x.is_seq() ? x.at(i) : x;
  };
  if (v.is_seq()) {
    if (v.size() != n) v.fail_allowed("a mapping {kind, M, L} or a sequence of " + std::to_string(n) + " of them (one per joint)");
    for (std::size_t i = 0; i < n; ++i) {
      const Map m(v.at(i), keys);
      if (m.has("kind")) sats[i].kind = sat_kind(m.get("kind"));
      m.number("M", sats[i].M, positive());
      m.number("L", sats[i].L, positive());
    }
  } else {
    const Map m(v, keys);
    if (m.has("kind")) {
      const core::SaturationKind k = sat_kind(m.get("kind"));
      for (auto& s : sats) s.kind = k;
    }
    std::vector<double> x;
    if (m.has("M")) {
      per_joint(m.get("M"), n, x, positive());
      for (std::size_t i = 0; i < n; ++i) sats[i].M = x[i];
    }
    if (m.has("L")) {
      per_joint(m.get("L"), n, x, positive());
      for (std::size_t i = 0; i < n; ++i) sats[i].L = x[i];
    }
  }
  // Knee inside the bound.
  for (std::size_t i = 0; i < n; ++i)
    if (sats[i].kind == core::SaturationKind::LinearTanh && !(sats[i].L < sats[i].M))
      blame(i, "L").fail("L = " + number_text(sats[i].L) + " with M = " + number_text(sats[i].M) +
                             " (joint " + std::to_string(i) + ")",
                         "0 < L < M for kind linear_tanh");
}

// Cholesky: true when the symmetric n x n matrix a is positive definite.
bool positive_definite(const std::vector<double>& a, std::size_t n) {
  std::vector<double> l(n * n, 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    double d = a[j * n + j];
    for (std::size_t k = 0; k < j; ++k) d -= l[j * n + k] * l[j * n + k];
    if (!(d > 0.0)) return false;
    l[j * n + j] = std::sqrt(d);
    for (std::size_t i = j + 1; i < n; ++i) {
      double s = a[i * n + j];
      for (std::size_t k = 0; k < j; ++k) s -= l[i * n + k] * l[j * n + k];
      l[i * n + j] = s / l[j * n + j];
    }
  }
  return true;
}

// K1: a number (times I), n positive diagonal entries, or an n x n symmetric PD matrix.
void read_k1(const Value& v, std::size_t n, std::vector<double>& k1) {
  const std::string nn = std::to_string(n);
  const std::string allowed = "a positive number, a sequence of " + nn + " positive diagonal entries or an " + nn +
                              "x" + nn + " symmetric positive definite matrix (" + nn + " rows of " + nn + ")";
  k1.assign(n * n, 0.0);
  if (v.is_scalar()) {
    const double x = v.number(positive());
    for (std::size_t i = 0; i < n; ++i) k1[i * n + i] = x;
    return;
  }
  if (!v.is_seq() || v.size() != n) v.fail_allowed(allowed);
  // Diagonal form.
  if (v.at(0).is_scalar()) {
    for (std::size_t i = 0; i < n; ++i) k1[i * n + i] = v.at(i).number(positive());
    return;
  }
  // Full matrix.
  for (std::size_t i = 0; i < n; ++i) {
    const Value row = v.at(i);
    if (!row.is_seq() || row.size() != n) row.fail_allowed("a row of " + nn + " numbers");
    for (std::size_t j = 0; j < n; ++j) k1[i * n + j] = row.at(j).number(any_number());
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (k1[i * n + j] != k1[j * n + i])
        v.at(i).at(j).fail("a matrix that is not symmetric (K1[" + std::to_string(i) + "][" + std::to_string(j) +
                               "] = " + number_text(k1[i * n + j]) + ", K1[" + std::to_string(j) + "][" +
                               std::to_string(i) + "] = " + number_text(k1[j * n + i]) + ")",
                           allowed);
  if (!positive_definite(k1, n)) v.fail("a symmetric matrix that is not positive definite", allowed);
}

// gamma_d: a constant, or {gamma0, gamma_inf, tau}.
void read_gamma_d(const Value& v, core::GammaD<double>& g) {
  if (v.is_scalar()) {
    g.gamma0 = g.gamma_inf = v.number(positive());
    g.tau = 0.0;
    return;
  }
  const Map m(v, {"gamma0", "gamma_inf", "tau"});
  m.number("gamma0", g.gamma0, positive());
  m.number("gamma_inf", g.gamma_inf, positive());
  m.number("tau", g.tau, non_negative());
}

// network: count, placement, width, input scaling, grid.
void read_network(const Value& v, std::size_t n, sim::NetworkSpec& net) {
  const Map m(v, {"count", "placement", "width", "scaling", "grid", "grid_margin"});
  if (m.has("count")) net.count = static_cast<std::size_t>(m.get("count").integer(1, 256));
  if (m.has("placement")) {
    const std::size_t k = m.get("placement").choice({"arc_length", "trajectory", "grid"});
    net.placement = k == 0 ? sim::Placement::ArcLength : (k == 1 ? sim::Placement::Trajectory : sim::Placement::Grid);
  }
  m.number("width", net.width, positive());
  m.number("grid_margin", net.grid_margin, non_negative());
  const std::size_t inputs = 3 * n;
  // scaling: auto, or {gain, offset} with 3N entries each.
  if (m.has("scaling")) {
    const Value sc = m.get("scaling");
    if (sc.is_scalar()) {
      if (sc.node().Scalar() != "auto") sc.fail_allowed("auto or a mapping {gain, offset}");
      net.auto_scaling = true;
      net.gain.clear();
      net.offset.clear();
    } else {
      const Map sm(sc, {"gain", "offset"});
      if (net.auto_scaling) {
        net.gain.assign(inputs, 1.0);
        net.offset.assign(inputs, 0.0);
      }
      net.auto_scaling = false;
      const std::string what = "numbers (one per network input, 3N)";
      if (sm.has("gain")) per_joint(sm.get("gain"), inputs, net.gain, positive(), what);
      if (sm.has("offset")) per_joint(sm.get("offset"), inputs, net.offset, any_number(), what);
    }
  }
  // grid: points per input dimension; the count is their product.
  if (m.has("grid")) {
    const Value g = m.get("grid");
    if (net.placement != sim::Placement::Grid) g.fail_allowed("no grid unless placement is grid");
    if (!g.is_seq() || g.size() != inputs)
      g.fail_allowed("a sequence of " + std::to_string(inputs) + " integers (points per network input)");
    net.grid.assign(inputs, 1);
    for (std::size_t i = 0; i < inputs; ++i) net.grid[i] = static_cast<std::size_t>(g.at(i).integer(1, 256));
  }
  if (net.placement != sim::Placement::Grid) {
    net.grid.clear();
    return;
  }
  if (net.grid.empty()) m.require("grid");
  std::size_t product = 1;
  for (std::size_t x : net.grid) product = product * x > 4096 ? 4096 : product * x;
  if (product > 256) m.get("grid").fail("a grid of " + std::to_string(product) + " centres", "at most 256 centres");
  if (m.has("count") && net.count != product)
    m.get("count").fail(std::to_string(net.count) + " (grid has " + std::to_string(product) + " centres)",
                        "the product of grid, or no count");
  net.count = product;
}

// projection: the convex sets of W_hat and alpha_hat, and sup ||sigma||.
void read_projection(const Value& v, std::size_t n, sim::SnarcSpec& c) {
  const Map m(v, {"kind", "w_bar", "alpha_bar", "alpha0", "sigma_sup"});
  if (m.has("kind")) {
    const std::size_t k = m.get("kind").choice({"row_ball", "box", "frobenius"});
    c.weight_set = k == 0 ? core::WeightSetKind::RowBall
                          : (k == 1 ? core::WeightSetKind::Box : core::WeightSetKind::Frobenius);
  }
  if (m.has("w_bar")) {
    const Value w = m.get("w_bar");
    if (c.weight_set == core::WeightSetKind::Frobenius && !w.is_scalar())
      w.fail_allowed("a single number > 0 (the Frobenius-norm bound)");
    per_joint(w, n, c.w_bar, positive());
  }
  m.number("alpha_bar", c.alpha_bar, positive());
  m.number("alpha0", c.alpha0, non_negative());
  if (c.alpha0 > c.alpha_bar)
    (m.has("alpha0") ? m.get("alpha0") : m.get("alpha_bar"))
        .fail("alpha0 = " + number_text(c.alpha0) + " with alpha_bar = " + number_text(c.alpha_bar),
              "0 <= alpha0 <= alpha_bar");
  // sigma_sup: trajectory | global | a number.
  if (m.has("sigma_sup")) {
    const Value s = m.get("sigma_sup");
    const std::string allowed = "trajectory, global or a finite number > 0";
    if (s.is_scalar() && s.node().Scalar() == "trajectory") {
      c.sigma_sup = sim::SigmaSupMode::Trajectory;
    } else if (s.is_scalar() && s.node().Scalar() == "global") {
      c.sigma_sup = sim::SigmaSupMode::Global;
    } else {
      double x = 0.0;
      try {
        x = s.number(positive());
      } catch (const ScenarioError&) {
        s.fail_allowed(allowed);
      }
      c.sigma_sup = sim::SigmaSupMode::Value;
      c.sigma_sup_value = x;
    }
  }
}

// safety: input rejection and hold limits of the core.
void read_safety(const Value& v, core::SafetyLimits<double>& s) {
  const Map m(v, {"input_limit", "jump_limit", "max_sample_period", "hold_limit"});
  m.number("input_limit", s.input_limit, positive());
  m.number("jump_limit", s.jump_limit, positive());
  m.number("max_sample_period", s.max_sample_period, positive());
  if (m.has("hold_limit")) s.hold_limit = static_cast<std::uint32_t>(m.get("hold_limit").integer(0, 1000000));
}

// The a priori output bound where it is known without the trajectory (identity saturation,
// sigma_sup global or a value): it must fit the actuator unless allow_uncertified.
void check_certificate(const Map& m, const Value& v, const sim::Scenario& s, const sim::SnarcSpec& c) {
  if (c.allow_uncertified || c.sigma_sup == sim::SigmaSupMode::Trajectory) {
    for (std::size_t i = 0; i < s.joints(); ++i)
      if (!c.allow_uncertified && c.control_sat[i].kind == core::SaturationKind::Identity)
        (m.has("control_sat") ? m.get("control_sat") : v)
            .fail("control_sat kind identity on " + sim::joint_label(s, i) + " (no torque bound)",
                  "a bounded saturation (tanh or linear_tanh), or allow_uncertified: true");
    return;
  }
  const double cnt = static_cast<double>(c.network.count);
  const double sig = c.sigma_sup == sim::SigmaSupMode::Global ? std::sqrt(cnt) : std::fmin(c.sigma_sup_value, std::sqrt(cnt));
  for (std::size_t i = 0; i < s.joints(); ++i) {
    const sim::JointSpec& j = s.plant.joints[i];
    const double limit = s.plant.motors_enabled ? j.motor.u_max : j.torque_limit;
    const char* unit = s.plant.motors_enabled ? " V" : " N m";
    const bool bounded = c.control_sat[i].kind != core::SaturationKind::Identity;
    double net = c.w_bar[i] * sig;
    if (c.weight_set == core::WeightSetKind::Box) net = c.w_bar[i] * std::sqrt(cnt) * sig;
    if (c.weight_set == core::WeightSetKind::Frobenius) net = c.w_bar[0] * sig;
    const double bound = bounded ? c.control_sat[i].M + net + c.alpha_bar : HUGE_VAL;
    if (bound <= limit) continue;
    const std::string lim = std::string(s.plant.motors_enabled ? "plant.joints[" + std::to_string(i) + "].motor.u_max"
                                                               : "plant.joints[" + std::to_string(i) + "].torque_limit");
    v.fail("certified bound " + (bounded ? number_text(bound) : std::string("unbounded")) + unit + " on " +
               sim::joint_label(s, i) + " (control_sat M " + number_text(c.control_sat[i].M) + " + network " +
               number_text(net) + " + alpha_bar " + number_text(c.alpha_bar) + ")",
           "a bound <= the actuator limit " + number_text(limit) + unit + " (" + lim + "), or allow_uncertified: true");
  }
}

}  // namespace

sim::SnarcSpec default_snarc(std::size_t n) {
  sim::SnarcSpec c{};
  c.error_sat.assign(n, sim::SaturationSpec{core::SaturationKind::LinearTanh, 0.5, 0.25});
  c.control_sat.assign(n, sim::SaturationSpec{core::SaturationKind::LinearTanh, 12.0, 8.0});
  c.K1.assign(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) c.K1[i * n + i] = 1.0;
  c.Lambda.assign(n, 40.0);
  c.kd.assign(n, 18.0);
  c.Gamma_W.assign(n, 2.0);
  c.w_bar.assign(n, 1.0);
  return c;
}

void read_snarc(const Map& m, const Value& v, const sim::Scenario& s, sim::SnarcSpec& c) {
  const std::size_t n = s.joints();
  if (m.has("error_sat")) read_sats(m.get("error_sat"), n, c.error_sat);
  if (m.has("control_sat")) read_sats(m.get("control_sat"), n, c.control_sat);
  if (m.has("K1")) read_k1(m.get("K1"), n, c.K1);
  // Lambda: condition (26) asks lambda_min(Lambda) > 0.5.
  if (m.has("Lambda")) per_joint(m.get("Lambda"), n, c.Lambda, greater_than(0.5), "gains in 1/s (condition (26))");
  if (m.has("kd")) per_joint(m.get("kd"), n, c.kd, positive(), "gains in 1/s (one per joint)");
  if (m.has("Gamma_W")) per_joint(m.get("Gamma_W"), n, c.Gamma_W, non_negative());
  m.number("gamma_alpha", c.gamma_alpha, non_negative());
  if (m.has("gamma_d")) read_gamma_d(m.get("gamma_d"), c.gamma_d);
  m.number("nu", c.nu, positive());
  if (m.has("network")) read_network(m.get("network"), n, c.network);
  if (m.has("projection")) read_projection(m.get("projection"), n, c);
  m.boolean("allow_uncertified", c.allow_uncertified);
  // Start of the observer integral (16): as written (0) or the paper's qhat_dot(0) = 0.
  if (m.has("observer_start"))
    c.observer_start = m.get("observer_start").choice({"integral_zero", "at_rest"}) == 0
                           ? core::ObserverStart::IntegralZero
                           : core::ObserverStart::EstimateAtRest;
  if (m.has("safety")) read_safety(m.get("safety"), c.safety);
  // The controller's sample period must be accepted by its own safety net.
  if (s.sample_period > c.safety.max_sample_period)
    (m.has("safety") ? m.get("safety") : v)
        .fail("max_sample_period " + number_text(c.safety.max_sample_period) + " below timing.sample_period " +
                  number_text(s.sample_period),
              "max_sample_period >= timing.sample_period");
  check_certificate(m, v, s, c);
}

}  // namespace snarc::io::detail
