// Builds the scenario's plant behind the Plant<N> interface: the analytic 2-link arms or the
// MuJoCo backend (when built). Internal to snarc::sim.
#pragma once

#include <cmath>
#include <cstddef>
#include <memory>
#include <sstream>
#include <string>

#include "snarc/plant/analytic_plant2.hpp"
#include "snarc/plant/rng.hpp"
#include "snarc/sim/scenario.hpp"
#ifdef SNARC_HAS_MUJOCO
#include "snarc/mujoco/mujoco_plant.hpp"
#endif

namespace snarc::sim::detail {

/// Seed of one joint's stream: the scenario seed mixed with the joint, a stream tag and the
/// part's own seed, so that each joint and part draws independent numbers.
inline std::uint64_t joint_seed(std::uint64_t scenario_seed, std::size_t joint, std::uint64_t tag, std::uint64_t own) {
  std::uint64_t s = scenario_seed ^ (0x9E3779B97F4A7C15ull * (2 * joint + tag)) ^ (own << 1);
  return plant::splitmix64(s);
}

/// Output limit per joint: the motor voltage limit, or the torque limit without motors.
inline std::vector<double> output_limits(const Scenario& s) {
  std::vector<double> lim;
  for (const auto& j : s.plant.joints) lim.push_back(s.plant.motors_enabled ? j.motor.u_max : j.torque_limit);
  return lim;
}

template <std::size_t N>
std::unique_ptr<plant::Plant<N>> make_plant(const Scenario& s, std::string& err) {
  const auto& ps = s.plant;
  if (ps.kind == PlantKind::Mujoco) {
#ifdef SNARC_HAS_MUJOCO
    mujoco::MujocoPlantParams mp;
    mp.model_path = ps.model;
    mp.timestep = ps.h_int;
    mp.sample_period = s.sample_period;
    for (std::size_t i = 0; i < N; ++i) {
      const JointSpec& j = ps.joints[i];
      mujoco::JointDrive d;
      d.joint = j.mujoco_joint;
      d.motor_enabled = ps.motors_enabled;
      d.motor = j.motor;
      d.damping = j.damping;
      d.friction = j.friction;
      d.disturbance = j.disturbance;
      d.disturbance.seed = joint_seed(s.seed, i, 2, j.disturbance.seed);
      d.torque_limit = j.torque_limit;
      mp.joints.push_back(d);
    }
    try {
      return std::make_unique<mujoco::MujocoPlant<N>>(mp);
    } catch (const std::exception& e) {
      err = std::string("plant: ") + e.what();
      return nullptr;
    }
#else
    err = "plant.kind: mujoco, but this build has no MuJoCo backend (install libmujoco-dev and rebuild)";
    return nullptr;
#endif
  }
  if constexpr (N == 2) {
    plant::AnalyticPlant2Params p;
    p.arm = ps.kind == PlantKind::Vertical2 ? plant::ArmKind::Vertical2 : plant::ArmKind::Scara2;
    p.arm_params = ps.arm;
    p.motors_enabled = ps.motors_enabled;
    p.h_int = ps.h_int;
    p.integrator = ps.integrator;
    p.tolerance = ps.tolerance;
    for (std::size_t i = 0; i < 2; ++i) {
      const JointSpec& j = ps.joints[i];
      p.D[i] = std::isnan(j.damping) ? 0.0 : j.damping;  // not given: no link damping
      p.friction[i] = j.friction;
      p.motor[i] = j.motor;
      p.disturbance[i] = j.disturbance;
      p.disturbance[i].seed = joint_seed(s.seed, i, 2, j.disturbance.seed);
    }
    const plant::Validation v = p.validate();
    if (!v) {
      std::ostringstream o;
      o << "plant: invalid " << (v.part[0] ? v.part : "") << (v.index >= 0 ? "[" + std::to_string(v.index) + "]" : "")
        << (v.part[0] ? "." : "") << v.field;
      err = o.str();
      return nullptr;
    }
    return std::make_unique<plant::AnalyticPlant2>(p);
  } else {
    err = "plant.kind: the analytic arms have 2 joints; use kind: mujoco for " + std::to_string(N) + " joints";
    return nullptr;
  }
}

}  // namespace snarc::sim::detail
