// timing: controller sample period, plant integration step, run length, final window.
#include <cmath>
#include <string>
#include <vector>

#include "schema.hpp"

namespace snarc::io::detail {

namespace {
// The keys of the timing section (read in two steps: read_timing, then resolve_integration).
std::vector<std::string> timing_keys() {
  return {"sample_period", "plant_step", "integrator", "tolerance", "duration", "final_window",
          "divergence_velocity", "max_work", "settle_time"};
}
}  // namespace

void read_timing(const Value& v, sim::Scenario& s) {
  const Map m(v, timing_keys());
  m.number("sample_period", s.sample_period, positive());
  m.number("plant_step", s.plant.h_int, positive());
  m.number("duration", s.duration, positive());
  m.number("final_window", s.final_window, positive());
  m.number("divergence_velocity", s.divergence_velocity, positive());
  m.number("max_work", s.max_work, positive());
  m.number("settle_time", s.settle_time, non_negative());
  m.number("tolerance", s.plant.tolerance, closed(1e-14, 1e-2));

  // The node a relation error points at: the key if present, else the section.
  const auto at = [&](const char* key) { return m.has(key) ? m.get(key) : v; };

  // duration > final_window > 0.
  if (!(s.final_window < s.duration))
    at("final_window").fail(number_text(s.final_window) + " (duration " + number_text(s.duration) + ")",
                            "0 < final_window < duration");
  // e_M_settled needs samples after the settling time (checked when given; with the default
  // and a shorter run e_M_settled is NaN, "n/a" in the tables).
  if (m.has("settle_time") && !(s.settle_time < s.duration))
    at("settle_time").fail(number_text(s.settle_time) + " (duration " + number_text(s.duration) + ")",
                           "0 <= settle_time < duration");
  // Keep the run to a sane number of samples (memory of the recorded series).
  if (s.duration / s.sample_period > 1e7)
    at("duration").fail(number_text(s.duration) + " s (" + number_text(s.duration / s.sample_period) +
                            " samples)",
                        "at most 1e7 samples (duration / sample_period)");
  if (!(s.final_window >= s.sample_period))
    at("final_window").fail(number_text(s.final_window), "at least one sample period (" +
                                                             number_text(s.sample_period) + " s)");
}

// Integrator and plant step once the plant kind is known. No integrator given: dopri5 for the
// analytic arms when no plant_step is given either (largest step = the sample period), rk4 when
// a plant_step is given (a file written for fixed-step RK4 keeps its results), MuJoCo's own
// stepping for mujoco plants (plant_step 1e-4 s unless given); rk4 at 1e-4 s when asked for
// without a step. Then the plant step must divide the sample period (AnalyticPlant2's rule,
// relative 1e-9).
void resolve_integration(const Value& v, sim::Scenario& s) {
  const Map m(v, timing_keys());
  const bool mujoco = s.plant.kind == sim::PlantKind::Mujoco;
  using plant::Integrator;
  if (m.has("integrator")) {
    const Value node = m.get("integrator");
    s.plant.integrator = node.choice({"rk4", "dopri5"}) == 0 ? Integrator::Rk4 : Integrator::Dopri5;
    if (mujoco && s.plant.integrator != Integrator::Rk4)
      node.fail("dopri5 with plant.kind mujoco",
                "rk4 (or no key): a mujoco plant steps with MuJoCo's integrator at plant_step; dopri5 is for the "
                "analytic arms");
  } else {
    s.plant.integrator = (mujoco || m.has("plant_step")) ? Integrator::Rk4 : Integrator::Dopri5;
  }
  if (!m.has("plant_step"))
    s.plant.h_int = s.plant.integrator == Integrator::Dopri5 ? s.sample_period : kRk4DefaultStep;
  const Value at = m.has("plant_step") ? m.get("plant_step") : v;
  const double ratio = s.sample_period / s.plant.h_int;
  const double k = std::round(ratio);
  if (!(k >= 1.0) || std::fabs(k * s.plant.h_int - s.sample_period) > 1e-9 * s.sample_period)
    at.fail(number_text(s.plant.h_int) + " (sample_period / plant_step = " + number_text(ratio) + ")",
            "a step that divides sample_period " + number_text(s.sample_period) + " a whole number of times");
}

}  // namespace snarc::io::detail
