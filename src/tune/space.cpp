// The tuner's parameter space: variables, their default bounds and validity, bounds and fixes
// from the options, and the mapping of a point to a controller spec.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "../sim/dispatch.hpp"  // the one table of compiled sizes
#include "snarc/sim/reference.hpp"
#include "snarc/sim/snarc_builder.hpp"
#include "snarc/tune/variables.hpp"
#include "space.hpp"

namespace snarc::tune {
namespace {

using vars::Family;
using vars::kFamilies;
using vars::kInf;
using vars::fmt;

Scale scale_of(const Family& f) { return f.scale == vars::FamilyScale::Log ? Scale::Log : Scale::Linear; }

// "K1[1]" -> ("K1", 1); "K1" -> ("K1", -1). Throws for a malformed name or joint.
std::pair<const Family*, long> parse_name(const std::string& text, std::size_t joints, const std::string& where) {
  const Family* f = nullptr;
  long joint = -1;
  if (std::string why = vars::parse_name(text, joints, f, joint); !why.empty())
    throw std::invalid_argument(where + ": " + why);
  return {f, joint};
}

bool matches(const Variable& v, const Family* f, long joint) {
  if (v.family != f->name) return false;
  return joint < 0 || v.name == std::string(f->name) + "[" + std::to_string(joint) + "]";
}

}  // namespace

namespace detail {

std::vector<double> output_limits(const sim::Scenario& s) {
  std::vector<double> lim;
  for (const auto& j : s.plant.joints) lim.push_back(s.plant.motors_enabled ? j.motor.u_max : j.torque_limit);
  return lim;
}

double from_unit(const Variable& v, double u) {
  u = std::clamp(u, 0.0, 1.0);
  if (!v.choices.empty()) {
    const std::size_t n = v.choices.size();
    return v.choices[std::min(n - 1, static_cast<std::size_t>(std::floor(u * static_cast<double>(n))))];
  }
  if (v.scale == Scale::Log) return std::exp(std::log(v.lo) + u * (std::log(v.hi) - std::log(v.lo)));
  return v.lo + u * (v.hi - v.lo);
}

double to_unit(const Variable& v, double x) {
  if (!v.choices.empty()) {
    // The middle of the nearest choice's cell.
    std::size_t best = 0;
    for (std::size_t i = 1; i < v.choices.size(); ++i)
      if (std::fabs(v.choices[i] - x) < std::fabs(v.choices[best] - x)) best = i;
    return (static_cast<double>(best) + 0.5) / static_cast<double>(v.choices.size());
  }
  if (!(v.hi > v.lo)) return 0.5;
  x = std::clamp(x, v.lo, v.hi);
  if (v.scale == Scale::Log) return (std::log(x) - std::log(v.lo)) / (std::log(v.hi) - std::log(v.lo));
  return (x - v.lo) / (v.hi - v.lo);
}

}  // namespace detail

std::size_t find_controller(const sim::Scenario& s, const std::string& name) {
  for (std::size_t i = 0; i < s.controllers.size(); ++i) {
    const auto& c = s.controllers[i];
    if (name.empty() ? c.type == sim::ControllerType::Snarc : c.name == name) {
      if (c.type != sim::ControllerType::Snarc)
        throw std::invalid_argument("--controller " + name + ": not a snarc controller (only those are tuned)");
      return i;
    }
  }
  std::string names;
  for (const auto& c : s.controllers) names += std::string(names.empty() ? "" : ", ") + c.name;
  throw std::invalid_argument(name.empty() ? "the scenario has no snarc controller to tune"
                                           : "--controller " + name + ": no such controller (there are: " + names + ")");
}

std::vector<Variable> make_space(const sim::Scenario& s, std::size_t index, const TuneOptions& opt) {
  const sim::SnarcSpec& sp = s.controllers.at(index).snarc;
  const std::size_t n = s.joints();
  const double ts = s.sample_period;
  const double rule_hi = opt.stability_margin / ts;
  for (std::size_t i = 0; i < n; ++i)
    if (!(i < sp.control_sat.size()) || sp.control_sat[i].kind == core::SaturationKind::Identity)
      throw std::invalid_argument("controller " + s.controllers[index].name +
                                  ": control_sat must be bounded (tanh or linear_tanh) to tune under the actuator limit");
  const std::vector<double> lim = detail::output_limits(s);
  const double umin = *std::min_element(lim.begin(), lim.end());

  // Start values of each family, per joint.
  auto start = [&](const Family& f, std::size_t i) -> double {
    const std::string nm = f.name;
    if (nm == "K1") return sp.K1[i * n + i];
    if (nm == "Lambda") return sp.Lambda[i];
    if (nm == "kd") return sp.kd[i];
    if (nm == "Gamma_W") return sp.Gamma_W[i];
    if (nm == "gamma_alpha") return sp.gamma_alpha;
    if (nm == "gamma_d") return sp.gamma_d.gamma0;
    if (nm == "err_M") return sp.error_sat[i].M;
    if (nm == "err_knee") return sp.error_sat[i].L / sp.error_sat[i].M;
    if (nm == "ctl_knee") return sp.control_sat[i].L / sp.control_sat[i].M;
    if (nm == "budget") return 0.99;
    if (nm == "share_alpha") return sp.alpha_bar / (0.99 * umin);
    if (nm == "share_fb") return sp.control_sat[i].M / (0.99 * lim[i] - sp.alpha_bar);
    if (nm == "width") return sp.network.width;
    return static_cast<double>(sp.network.count);
  };

  std::vector<Variable> space;
  for (const Family& f : kFamilies) {
    const std::string nm = f.name;
    // Knees only exist for linear_tanh; error-saturation bounds not for the identity.
    for (std::size_t i = 0; i < (f.per_joint ? n : 1); ++i) {
      if (nm == "err_M" && sp.error_sat[i].kind == core::SaturationKind::Identity) continue;
      if (nm == "err_knee" && sp.error_sat[i].kind != core::SaturationKind::LinearTanh) continue;
      if (nm == "ctl_knee" && sp.control_sat[i].kind != core::SaturationKind::LinearTanh) continue;
      Variable v;
      v.family = nm;
      v.name = f.per_joint ? nm + "[" + std::to_string(i) + "]" : nm;
      v.scale = scale_of(f);
      v.lo = f.lo;
      v.hi = (nm == "Lambda" || nm == "kd") ? rule_hi : f.hi;
      v.vlo = f.vlo;
      v.vhi = f.vhi;
      v.value = start(f, i);
      v.fixed = f.fixed;
      // A start outside the default range (an arm in N m, not the paper's volts) widens it to
      // a decade either side of the start; Lambda and kd keep the sampled-time upper limit.
      if (v.scale == Scale::Log && v.value > 0 && std::isfinite(v.value) && (v.value < v.lo || v.value > v.hi)) {
        v.lo = std::min(v.lo, v.value / 10);
        if (nm != "Lambda" && nm != "kd") v.hi = std::max(v.hi, v.value * 10);
      }
      if (nm == "count") v.fixed = opt.count_choices.empty();
      if (nm == "count" && !opt.count_choices.empty()) {
        v.choices = opt.count_choices;
        v.lo = *std::min_element(v.choices.begin(), v.choices.end());
        v.hi = *std::max_element(v.choices.begin(), v.choices.end());
      }
      space.push_back(v);
    }
  }
  for (double c : opt.count_choices)
    if (std::string why = vars::check_choice(c); !why.empty()) throw std::invalid_argument("--choices count: " + why);

  // Bounds: finite, lo <= hi, inside the validity, lo > 0 on a log scale; they free the variable.
  for (const Bound& b : opt.bounds) {
    const std::string what = !b.where.empty() ? b.where : "--bound " + b.name + "=" + fmt(b.lo) + ":" + fmt(b.hi);
    const auto [f, joint] = parse_name(b.name, n, what);
    if (std::string why = vars::check_bound(*f, b.lo, b.hi, ts, opt.stability_margin); !why.empty())
      throw std::invalid_argument(what + ": " + why);
    bool any = false;
    for (Variable& v : space)
      if (matches(v, f, joint)) {
        v.lo = b.lo;
        v.hi = b.hi;
        v.fixed = false;
        any = true;
      }
    if (!any) throw std::invalid_argument(what + ": this controller has no such parameter (its saturation kind has no knee?)");
  }

  // Fixes: the value must be valid, and meet (26) and the sampled-time rule where they apply.
  for (const Fix& fx : opt.fixes) {
    const std::string what = !fx.where.empty() ? fx.where : "--fix " + fx.name + "=" + fmt(fx.value);
    const auto [f, joint] = parse_name(fx.name, n, what);
    if (std::string why = vars::check_fix(*f, fx.value, ts, opt.stability_margin); !why.empty())
      throw std::invalid_argument(what + ": " + why);
    bool any = false;
    for (Variable& v : space)
      if (matches(v, f, joint)) {
        v.value = fx.value;
        v.fixed = true;
        v.choices.clear();
        any = true;
      }
    if (!any) throw std::invalid_argument(what + ": this controller has no such parameter (its saturation kind has no knee?)");
  }

  // The shares' start values follow from the start's M, alpha_bar and the budget in effect.
  double b = 0.99;
  for (const Variable& v : space)
    if (v.family == "budget") b = v.value;
  for (Variable& v : space) {
    if (v.fixed) continue;
    if (v.family == "share_alpha") v.value = sp.alpha_bar / (b * umin);
    if (v.family == "share_fb") {
      const std::size_t i = std::stoul(v.name.substr(v.name.find('[') + 1));
      v.value = sp.control_sat[i].M / (b * lim[i] - sp.alpha_bar);
    }
  }

  // A log-scale variable whose start value is not positive starts at its lower bound.
  for (Variable& v : space) {
    if (v.scale == Scale::Log && !(v.value > 0) && !v.fixed) v.value = v.lo;
    if (v.fixed && v.scale == Scale::Log && !(v.value >= 0))
      throw std::invalid_argument(v.name + ": start value " + fmt(v.value) + " is not valid");
  }
  detail::tie_families(space, opt, n);
  return space;
}

void detail::tie_families(std::vector<Variable>& space, const TuneOptions& opt, std::size_t joints) {
  std::vector<std::string> alone;  // joints with their own --bound or --fix
  for (const Bound& b : opt.bounds)
    if (b.name.find('[') != std::string::npos) alone.push_back(b.name);
  for (const Fix& f : opt.fixes)
    if (f.name.find('[') != std::string::npos) alone.push_back(f.name);
  for (const std::string& fam : opt.tie.value_or(default_tie(joints))) {
    // The common factor's range: every tied joint stays inside its own bounds.
    std::vector<Variable*> group;
    double flo = 0, fhi = kInf;
    bool positive = true;
    for (Variable& v : space) {
      if (v.family != fam || v.fixed || std::find(alone.begin(), alone.end(), v.name) != alone.end()) continue;
      positive = positive && v.value > 0 && std::isfinite(v.value);
      if (!positive && opt.tie)
        throw std::invalid_argument("--tie " + fam + ": " + v.name + " starts at " + fmt(v.value) +
                                    "; a common factor needs positive start values");
      group.push_back(&v);
      // A default log range covers at least a decade either side of each start (not Lambda's
      // or kd's: (26) and the sampled-time rule bound them), so the common factor moves a decade
      // both ways.
      const bool user_range = std::any_of(opt.bounds.begin(), opt.bounds.end(), [&](const Bound& b) { return b.name == fam; });
      if (v.scale == Scale::Log && positive && !user_range && fam != "Lambda" && fam != "kd") {
        v.lo = std::min(v.lo, v.value / 10);
        v.hi = std::max(v.hi, v.value * 10);
      }
      flo = std::max(flo, v.lo / v.value);
      fhi = std::min(fhi, v.hi / v.value);
    }
    if (group.size() < 2 || !positive) continue;  // the default tie skips a family it cannot tie
    flo = std::min(flo, 1.0);
    fhi = std::max(fhi, 1.0);
    // kd with one start and range on every joint (a scalar k_d) keeps that range: the common
    // factor is then the paper's scalar, searched exactly as before kd was per joint.
    const bool scalar = fam == "kd" && std::all_of(group.begin(), group.end(), [&](const Variable* v) {
      return v->value == group[0]->value && v->lo == group[0]->lo && v->hi == group[0]->hi;
    });
    for (Variable* v : group) {
      if (!scalar) {
        v->lo = v->value * flo;
        v->hi = v->value * fhi;
      }
      v->tied = true;
    }
  }
}

std::vector<std::vector<std::size_t>> coordinates(const std::vector<Variable>& space) {
  std::vector<std::vector<std::size_t>> c;
  std::map<std::string, std::size_t> family_coord;
  for (std::size_t k = 0; k < space.size(); ++k) {
    const Variable& v = space[k];
    if (v.fixed) continue;
    if (!v.tied) {
      c.push_back({k});
      continue;
    }
    const auto [it, fresh] = family_coord.emplace(v.family, c.size());
    if (fresh) c.emplace_back();
    c[it->second].push_back(k);
  }
  return c;
}

namespace detail {
namespace {

// sup ||sigma(x_d)|| (2-norm, or 1-norm for the Box set) of the network the spec designs.
template <std::size_t N, std::size_t L>
std::string network_sup(const sim::Scenario& s, const sim::SnarcSpec& spec, const std::vector<double>& lim, double& sup) {
  std::string err;
  sim::ReferenceFn<N> ref(s.trajectory, s.plant.arm, err);
  if (!err.empty()) return err;
  auto p = std::make_unique<core::ControllerParams<double, N, L>>();
  err = sim::build_snarc_params<N, L>(spec, ref, lim, *p);
  if (!err.empty()) return err;
  sup = spec.weight_set == core::WeightSetKind::Box ? p->effective_sigma_sup1() : p->effective_sigma_sup();
  return "";
}

template <std::size_t N>
std::string network_sup_n(const sim::Scenario& s, const sim::SnarcSpec& spec, const std::vector<double>& lim, double& sup) {
  std::string err = "network.count: " + std::to_string(spec.network.count) + " is outside 1.." +
                    std::to_string(sim::max_network_size());
  sim::dispatch_network(spec.network.count, [&](auto l) { err = network_sup<N, decltype(l)::value>(s, spec, lim, sup); });
  return err;
}

std::string sup_of(const sim::Scenario& single, const sim::SnarcSpec& spec, const std::vector<double>& lim, double& sup) {
  const std::size_t n = single.joints();
  std::string err = "plant.joints: " + std::to_string(n) + " joints; compiled are " + sim::compiled_joint_counts_text();
  sim::dispatch_joints(n, [&](auto nn) { err = network_sup_n<decltype(nn)::value>(single, spec, lim, sup); });
  if (!err.empty()) return "network: " + err;
  if (!(sup > 0)) return "network: sup ||sigma|| is zero";
  return "";
}

// The sampled-time rule (forward Euler of (15)-(16): poles 1 - Ts k_d,i and 1 - Ts Lambda_i).
std::string sampled_time_rule(const sim::SnarcSpec& sp, double ts, double margin) {
  std::ostringstream why;
  for (std::size_t i = 0; i < sp.kd.size(); ++i)
    if (sp.kd[i] * ts > margin) {
      why << "sampled-time rule: Ts * kd[" << i << "] = " << sp.kd[i] * ts << " > " << margin;
      return why.str();
    }
  for (std::size_t i = 0; i < sp.Lambda.size(); ++i)
    if (sp.Lambda[i] * ts > margin) {
      why << "sampled-time rule: Ts * Lambda[" << i << "] = " << sp.Lambda[i] * ts << " > " << margin;
      return why.str();
    }
  return "";
}

// The start controller as given: its own M, w_bar, alpha_bar; the derived fields for the history.
std::string start_derived(const sim::Scenario& single, double margin, const sim::SnarcSpec& sp, Evaluation& ev) {
  if (std::string why = sampled_time_rule(sp, single.sample_period, margin); !why.empty()) return why;
  const std::vector<double> lim = output_limits(single);
  double sup = 0;
  if (std::string err = sup_of(single, sp, lim, sup); !err.empty()) return err;
  const std::size_t n = single.joints();
  ev.M.assign(n, 0);
  ev.w_bar.assign(n, 0);
  ev.bound.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    ev.M[i] = sp.control_sat[i].M;
    ev.w_bar[i] = sp.w_bar[std::min(i, sp.w_bar.size() - 1)];
    ev.bound[i] = ev.M[i] + ev.w_bar[i] * sup + sp.alpha_bar;
  }
  ev.alpha_bar = sp.alpha_bar;
  ev.sigma_sup = sup;
  return "";
}

}  // namespace

std::string apply(const sim::Scenario& single, const std::vector<Variable>& space, const std::vector<double>& values,
                  double margin, sim::SnarcSpec& out, Evaluation& ev, bool split, SupCache* cache) {
  const std::size_t n = single.joints();
  out = single.controllers.at(0).snarc;
  if (!split) return start_derived(single, margin, out, ev);
  std::vector<double> share_fb(n, 0.5), ctl_knee(n, -1);
  double share_alpha = 0.05, budget = 0.99;
  const double gamma_ratio = out.gamma_d.gamma0 > 0 ? out.gamma_d.gamma_inf / out.gamma_d.gamma0 : 1.0;
  for (std::size_t k = 0; k < space.size(); ++k) {
    const Variable& v = space[k];
    const double x = values[k];
    const std::size_t i = v.name.find('[') == std::string::npos ? 0 : std::stoul(v.name.substr(v.name.find('[') + 1));
    const std::string& f = v.family;
    if (f == "K1") {
      for (std::size_t j = 0; j < n; ++j) out.K1[i * n + j] = out.K1[j * n + i] = (i == j ? x : 0.0);
    } else if (f == "Lambda") {
      out.Lambda[i] = x;
    } else if (f == "kd") {
      out.kd[i] = x;
    } else if (f == "Gamma_W") {
      out.Gamma_W[i] = x;
    } else if (f == "gamma_alpha") {
      out.gamma_alpha = x;
    } else if (f == "gamma_d") {
      out.gamma_d.gamma0 = x;
      out.gamma_d.gamma_inf = x * gamma_ratio;
    } else if (f == "err_M") {
      const double knee = out.error_sat[i].L / out.error_sat[i].M;
      out.error_sat[i].M = x;
      out.error_sat[i].L = knee * x;
    } else if (f == "ctl_knee") {
      ctl_knee[i] = x;
    } else if (f == "share_fb") {
      share_fb[i] = x;
    } else if (f == "share_alpha") {
      share_alpha = x;
    } else if (f == "budget") {
      budget = x;
    } else if (f == "width") {
      out.network.width = x;
    } else if (f == "count") {
      out.network.count = static_cast<std::size_t>(std::llround(x));
    }
  }
  // err_knee must follow err_M: apply the knees again now that every M is set.
  for (std::size_t k = 0; k < space.size(); ++k)
    if (space[k].family == "err_knee") {
      const std::size_t i = std::stoul(space[k].name.substr(space[k].name.find('[') + 1));
      out.error_sat[i].L = values[k] * out.error_sat[i].M;
    }

  if (std::string why = sampled_time_rule(out, single.sample_period, margin); !why.empty()) return why;

  // The network's sup ||sigma|| (placeholder bounds: the design does not depend on them).
  const std::vector<double> lim = output_limits(single);
  out.w_bar.assign(out.weight_set == core::WeightSetKind::Frobenius ? 1 : n, 1.0);
  double sup = 0;
  const std::pair<std::size_t, double> key{out.network.count, out.network.width};
  if (auto it = cache ? cache->find(key) : SupCache::iterator{}; cache && it != cache->end()) {
    sup = it->second;
  } else {
    if (std::string err = sup_of(single, out, lim, sup); !err.empty()) return err;
    if (cache) (*cache)[key] = sup;
  }

  // Budget split: alpha_bar + M_i + w_bar_i sup = budget * U_i <= U_i, by construction.
  const double umin = *std::min_element(lim.begin(), lim.end());
  const double alpha_bar = share_alpha * budget * umin;
  ev.M.assign(n, 0);
  ev.w_bar.assign(n, 0);
  ev.bound.assign(n, 0);
  double w_frob = kInf;
  for (std::size_t i = 0; i < n; ++i) {
    const double rest = budget * lim[i] - alpha_bar;
    ev.M[i] = share_fb[i] * rest;
    ev.w_bar[i] = (rest - ev.M[i]) / sup;
    w_frob = std::min(w_frob, ev.w_bar[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    auto& cs = out.control_sat[i];
    const double knee = ctl_knee[i] >= 0 ? ctl_knee[i] : cs.L / cs.M;
    cs.M = ev.M[i];
    cs.L = knee * cs.M;
    if (out.weight_set == core::WeightSetKind::Frobenius) ev.w_bar[i] = w_frob;
    ev.bound[i] = ev.M[i] + ev.w_bar[i] * sup + alpha_bar;
  }
  if (out.weight_set == core::WeightSetKind::Frobenius)
    out.w_bar.assign(1, w_frob);
  else
    out.w_bar = ev.w_bar;
  out.alpha_bar = alpha_bar;
  out.alpha0 = std::min(out.alpha0, alpha_bar);
  ev.alpha_bar = alpha_bar;
  ev.sigma_sup = sup;
  return "";
}

}  // namespace detail
}  // namespace snarc::tune
