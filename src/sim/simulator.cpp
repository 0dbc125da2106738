// The closed-loop simulator: measure -> control -> actuate -> integrate, per sample.
#include "snarc/sim/simulator.hpp"

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "dispatch.hpp"
#include "make_plant.hpp"
#include "run_n.hpp"
#include "snarc/sim/limits.hpp"
#include "snarc/sim/snarc_builder.hpp"

namespace snarc::sim {
namespace {

// Scenario-level checks that do not depend on N.
std::string check_common(const Scenario& s) {
  std::ostringstream o;
  const double ts = s.sample_period, h = s.plant.h_int;
  if (!(std::isfinite(ts) && ts > 0)) return "timing.sample_period: must be > 0";
  if (!(std::isfinite(h) && h > 0 && h <= ts)) return "timing.plant_step: must be in (0, sample_period]";
  const double ratio = ts / h;
  if (std::fabs(ratio - std::round(ratio)) > 1e-9 * ratio) {
    o << "timing.plant_step: " << h << " s does not divide the sample period " << ts << " s";
    return o.str();
  }
  if (!(std::isfinite(s.duration) && s.duration > ts)) return "timing.duration: must be > sample_period";
  if (!(std::isfinite(s.final_window) && s.final_window > 0 && s.final_window <= s.duration))
    return "timing.final_window: must be in (0, duration]";
  if (s.controllers.empty()) return "controllers: at least one is needed";
  if (!s.q0.empty() && s.q0.size() != s.joints()) return detail::joint_msg("initial.q", s.q0.size(), s.joints());
  if (!s.qd0.empty() && s.qd0.size() != s.joints()) return detail::joint_msg("initial.qd", s.qd0.size(), s.joints());
  if (s.pwm_bits < 0 || s.pwm_bits > 16) return "plant.pwm_bits: must be 0 (off) or 1..16";
  // Uncertainty that a mujoco plant cannot apply is an error, not a silent no-op.
  if (s.plant.kind == PlantKind::Mujoco) {
    if (s.plant.integrator != plant::Integrator::Rk4)
      return "timing.integrator: dopri5 applies to the analytic arms only (a mujoco plant steps with MuJoCo's "
             "integrator at plant_step)";
    if (s.uncertainty.mass > 0)
      return "uncertainty.mass: applies to the analytic arms only (a mujoco plant's masses are the model file's)";
    for (std::size_t i = 0; i < s.plant.joints.size(); ++i)
      if (s.uncertainty.damping > 0 && std::isnan(s.plant.joints[i].damping))
        return "uncertainty.damping: plant.joints[" + std::to_string(i) +
               "].damping is not given, so the model file's damping applies and is not perturbed; give it";
  }
  // Bounded work and a step the plant's fastest part can take (sim/limits.hpp).
  return check_limits(s);
}

}  // namespace

// Every joint-count edge asks the one table (dispatch.hpp).
static std::string joint_count_message(std::size_t n) {
  return "plant.joints: " + std::to_string(n) + " joints; this build supports " + compiled_joint_counts_text();
}

bool joint_count_supported(std::size_t n) { return joint_count_compiled(n); }

std::string supported_joint_counts() { return compiled_joint_counts_text(); }

std::string check_scenario(const Scenario& s) {
  if (std::string e = check_common(s); !e.empty()) return e;
  std::string err;
  if (!dispatch_joints(s.joints(), [&](auto n) { err = detail::check_n<decltype(n)::value>(s); }))
    return joint_count_message(s.joints());
  return err;
}

RunResult simulate(const Scenario& s, std::size_t index, const RunOptions& opt) {
  if (std::string e = check_common(s); !e.empty()) throw std::invalid_argument(e);
  if (index >= s.controllers.size()) throw std::invalid_argument("controller index out of range");
  RunResult r;
  if (!dispatch_joints(s.joints(), [&](auto n) { r = detail::run_n<decltype(n)::value>(s, index, opt); }))
    throw std::invalid_argument(joint_count_message(s.joints()));
  return r;
}

std::vector<RunResult> simulate_all(const Scenario& s, const RunOptions& opt) {
  if (std::string e = check_scenario(s); !e.empty()) throw std::invalid_argument(e);
  std::vector<RunResult> out;
  const std::size_t n = s.controllers.size();
  for (std::size_t i = 0; i < n; ++i) {
    RunOptions o = opt;
    if (opt.progress) o.progress = [&opt, i, n](double f) { opt.progress((static_cast<double>(i) + f) / static_cast<double>(n)); };
    out.push_back(simulate(s, i, o));
    if (out.back().interrupted) break;
  }
  return out;
}

void reference_at(const Scenario& s, double t, std::vector<double>& q, std::vector<double>& qd,
                  std::vector<double>& qdd) {
  std::string err;
  if (!dispatch_joints(s.joints(), [&](auto n) { err = detail::reference_n<decltype(n)::value>(s, t, q, qd, qdd); }))
    throw std::invalid_argument(joint_count_message(s.joints()));
  if (!err.empty()) throw std::invalid_argument(err);
}

}  // namespace snarc::sim
