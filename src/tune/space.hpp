// Internal to snarc::tune: turning a point of the parameter space into a controller spec
// (with the actuator budget split into M, w_bar, alpha_bar so that the certificate holds by
// construction), and the sampled-time stability rule.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "snarc/sim/scenario.hpp"
#include "snarc/tune/tune.hpp"

namespace snarc::tune::detail {

/// Output limit per joint (motor voltage limit, or torque limit without motors).
std::vector<double> output_limits(const sim::Scenario& s);

/// Ties the families of opt.tie (unset: default_tie(joints)), after bounds and fixes: each tied variable's bounds become
/// start x [f_lo, f_hi], f_lo = the largest lo/start, f_hi = the smallest hi/start of the family,
/// so one coordinate moves every joint by the same factor and each stays inside its own bounds.
/// A log family without a --bound (not Lambda, not kd) first gets each joint's range widened to
/// cover start / 10 .. start x 10. kd with equal starts and ranges keeps its range (a scalar k_d).
void tie_families(std::vector<Variable>& space, const TuneOptions& opt, std::size_t joints);

/// Physical value of variable v at normalized coordinate u in [0, 1].
double from_unit(const Variable& v, double u);
/// Normalized coordinate of value x (clamped into the bounds).
double to_unit(const Variable& v, double x);

/// sup ||sigma|| by (l, width): the design depends on nothing else the tuner changes.
using SupCache = std::map<std::pair<std::size_t, double>, double>;

/// Fills `out` (a copy of the start spec with the values applied) and the derived fields of
/// `ev` (M, w_bar, alpha_bar, sigma_sup, bound). Returns "" or why the candidate is rejected
/// (the sampled-time rule, a network that cannot be designed). `single` is the scenario with the
/// tuned controller alone. split = false: the start controller as given (values ignored), only
/// the rule checked and the derived fields filled.
std::string apply(const sim::Scenario& single, const std::vector<Variable>& space, const std::vector<double>& values,
                  double margin, sim::SnarcSpec& out, Evaluation& ev, bool split = true,
                  SupCache* cache = nullptr);

}  // namespace snarc::tune::detail
