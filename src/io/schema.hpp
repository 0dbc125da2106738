// Internal: one reader per section of the scenario schema (docs/scenarios.md). Each reader
// overlays the fields present in the YAML onto an already default-filled struct.
#pragma once

#include <cstddef>

#include "snarc/sim/scenario.hpp"
#include "yaml_reader.hpp"

namespace snarc::io::detail {

/// timing: sample_period, plant_step, duration, final_window, divergence_velocity.
void read_timing(const Value& v, sim::Scenario& s);
/// timing.integrator, tolerance and the plant step's default and divisibility (after read_plant:
/// the defaults depend on the plant kind).
void resolve_integration(const Value& v, sim::Scenario& s);
/// The RK4 plant step when timing.integrator is rk4 (or the plant mujoco) and no plant_step is given, s.
inline constexpr double kRk4DefaultStep = 1e-4;
/// plant: kind, arm, model, motors_enabled, pwm_bits, joint_defaults, joints. Sets N.
void read_plant(const Value& v, sim::Scenario& s);
/// MuJoCo plants: joint limits not given in the scenario, from the model file (schema_model_limits.cpp).
void fill_from_model(const Value& plant, sim::Scenario& s);
/// trajectory: kind infinity | joint_sinusoid (needs N and the arm).
void read_trajectory(const Value& v, sim::Scenario& s);
/// initial: q, relative, qd.
void read_initial(const Value& v, sim::Scenario& s);
/// uncertainty: mass, friction, damping, motor, initial_q, disturbance, reseed_disturbance.
void read_uncertainty(const Value& v, sim::Scenario& s);
/// tune: the snarc tune section (after controllers: it names one and needs N and Ts).
void read_tune(const Value& v, sim::Scenario& s);
/// controllers: a sequence of controller entries (with base: inheritance).
void read_controllers(const Value& v, sim::Scenario& s);

/// Default-filled controller specs for N joints (the core's ControllerParams defaults).
sim::SnarcSpec default_snarc(std::size_t n);
/// The keys of a snarc controller entry (besides name, type, base) into c.
void read_snarc(const Map& m, const Value& v, const sim::Scenario& s, sim::SnarcSpec& c);

}  // namespace snarc::io::detail
