// initial: the plant's initial joint positions (absolute or relative to q_d(0)) and velocities;
// uncertainty: the parameter spread of Monte Carlo runs.
#include "schema.hpp"

namespace snarc::io::detail {

void read_initial(const Value& v, sim::Scenario& s) {
  const std::size_t n = s.joints();
  s.q0.resize(n, 0.0);
  s.qd0.resize(n, 0.0);
  const Map m(v, {"q", "relative", "qd"});
  if (m.has("q")) per_joint(m.get("q"), n, s.q0, any_number(), "angles in rad (one per joint)");
  m.boolean("relative", s.q0_relative);
  if (m.has("qd")) per_joint(m.get("qd"), n, s.qd0, any_number(), "velocities in rad/s (one per joint)");
}

// Relative spreads (fractions of the nominal value); masses and motor constants stay > 0.
void read_uncertainty(const Value& v, sim::Scenario& s) {
  sim::UncertaintySpec& u = s.uncertainty;
  const Map m(v, {"mass", "friction", "damping", "motor", "initial_q", "disturbance", "reseed_disturbance"});
  const Range below_one{0.0, 1.0, false, true, false};
  m.number("mass", u.mass, below_one);
  m.number("friction", u.friction, closed(0.0, 1.0));
  m.number("damping", u.damping, closed(0.0, 1.0));
  m.number("motor", u.motor, below_one);
  m.number("initial_q", u.initial_q, non_negative());
  m.number("disturbance", u.disturbance, closed(0.0, 1.0));
  m.boolean("reseed_disturbance", u.reseed_disturbance);
}

}  // namespace snarc::io::detail
