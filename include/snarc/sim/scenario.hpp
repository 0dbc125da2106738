// A scenario: everything one closed-loop study needs (plant, actuators, sensors, trajectory,
// timing, controllers). Run-time sized (the edge of the system); the simulator turns it into
// compile-time sized core objects. SI units throughout: rad, rad/s, m, s, V, N m.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "snarc/core/controller_params.hpp"
#include "snarc/plant/arm2.hpp"
#include "snarc/plant/dc_motor.hpp"
#include "snarc/plant/disturbance.hpp"
#include "snarc/plant/encoder.hpp"
#include "snarc/plant/friction.hpp"
#include "snarc/plant/integrator.hpp"
#include "snarc/sim/trajectory.hpp"
#include "snarc/sim/trajectory_joint.hpp"
#include "snarc/sim/tune_spec.hpp"

namespace snarc::sim {

/// One joint's drive train and sensor.
struct JointSpec {
  std::string mujoco_joint;                 ///< joint name in the MuJoCo model (mujoco plants)
  /// Link viscous damping D_ii, N m s/rad. Not given (NaN): 0 for the analytic arms, the
  /// model file's joint damping for mujoco plants.
  double damping = std::numeric_limits<double>::quiet_NaN();
  plant::FrictionParams friction{};         ///< dry friction at the link
  plant::DcMotorParams motor{};             ///< geared DC motor (u_max is the voltage limit)
  plant::DisturbanceParams disturbance{};   ///< external torque tau_d(t)
  plant::EncoderParams encoder{};           ///< position sensor
  double torque_limit = 1e9;                ///< N m, used when motors are disabled
  /// Joint limits: position range (rad) and speed limit (rad/s); NaN = none. For mujoco plants
  /// they come from the model file unless given here; the trajectory is checked against them
  /// before a run.
  double position_min = std::numeric_limits<double>::quiet_NaN();
  double position_max = std::numeric_limits<double>::quiet_NaN();
  double velocity_max = std::numeric_limits<double>::quiet_NaN();
};

enum class PlantKind { Scara2, Vertical2, Mujoco };

struct PlantSpec {
  PlantKind kind = PlantKind::Scara2;
  plant::Arm2Params arm{};        ///< analytic 2-link arms
  std::string model;              ///< MJCF/URDF path (mujoco), resolved against the scenario file
  std::vector<JointSpec> joints;  ///< N = joints.size()
  bool motors_enabled = true;     ///< false: the command is a joint torque (N m)
  /// Plant step, s, dividing the sample period: RK4's or MuJoCo's step, dopri5's largest. These
  /// three are the C++ defaults; a scenario file without them gets dopri5 on the analytic arms
  /// (io::detail::resolve_integration, docs/scenarios.md).
  double h_int = 1e-4;
  plant::Integrator integrator = plant::Integrator::Rk4;  ///< analytic plants; mujoco: must be Rk4
  double tolerance = 1e-10;       ///< dopri5 local error tolerance (AnalyticPlant2Params)
};

enum class TrajectoryKind { Infinity, JointSinusoid, Waypoints, Csv };

struct TrajectorySpec {
  TrajectoryKind kind = TrajectoryKind::Infinity;
  InfinityPathParams infinity{};  ///< l1, l2 are taken from the arm by the loader
  std::vector<double> offset, amp, omega, phase;  ///< joint sinusoid, per joint
  WaypointParams waypoints{};     ///< waypoints (durations empty: from the limits)
  std::string file;               ///< csv: resolved path of the table (for show)
  TrajectoryTable table{};        ///< csv: the table read by the loader

  bool operator==(const TrajectorySpec&) const = default;  ///< every field (construction cache key)
};

enum class ControllerType { Snarc, Pd, ComputedTorque };

struct SaturationSpec {
  core::SaturationKind kind = core::SaturationKind::LinearTanh;
  double M = 1.0;
  double L = 0.5;
};

enum class Placement { ArcLength, Trajectory, Grid };
enum class SigmaSupMode { Trajectory, Global, Value };

/// The RBF network design: how many centres, where, how wide, how the input is scaled.
struct NetworkSpec {
  std::size_t count = 32;                   ///< l (1..256)
  Placement placement = Placement::ArcLength;  ///< along x_d at equal arc length, equal time, or grid
  double width = 0.5;                       ///< lambda in scaled coordinates
  bool auto_scaling = true;                 ///< scale each input by the half-range of x_d
  std::vector<double> gain, offset;         ///< 3N each when auto_scaling is false
  std::vector<std::size_t> grid;            ///< 3N points per dimension (grid placement)
  double grid_margin = 0.1;                 ///< grid box = x_d range enlarged by this fraction

  bool operator==(const NetworkSpec&) const = default;  ///< every field (construction cache key)
};

/// The paper's controller (10)-(16), run-time sized.
struct SnarcSpec {
  std::vector<SaturationSpec> error_sat;    ///< per joint, argument in rad
  std::vector<SaturationSpec> control_sat;  ///< per joint, bound M in output units (V)
  std::vector<double> K1;                   ///< N x N row-major, symmetric positive definite
  std::vector<double> Lambda;               ///< per joint, 1/s
  std::vector<double> kd;                   ///< per joint (diagonal of K_d in (15)-(16)), 1/s
  std::vector<double> Gamma_W;              ///< per joint
  double gamma_alpha = 0.1;
  core::GammaD<double> gamma_d{};
  double nu = 0.2785;
  NetworkSpec network{};
  core::WeightSetKind weight_set = core::WeightSetKind::RowBall;
  std::vector<double> w_bar;                ///< per joint (Frobenius: first entry)
  double alpha_bar = 1.0;
  double alpha0 = 0.0;
  core::ObserverStart observer_start = core::ObserverStart::IntegralZero;  ///< integral of (16) at t = 0
  SigmaSupMode sigma_sup = SigmaSupMode::Trajectory;
  double sigma_sup_value = 0.0;             ///< SigmaSupMode::Value
  bool allow_uncertified = false;
  core::SafetyLimits<double> safety{};
};

/// PD on the position error with a dirty-derivative velocity estimate, output clamped.
struct PdSpec {
  std::vector<double> Kp;        ///< output units per rad
  std::vector<double> Kd;        ///< output units per rad/s
  double derivative_cutoff = 100.0;  ///< rad/s, dirty derivative s / (s / wc + 1)
};

/// Computed torque with the exact model and the true velocity: an ideal upper bound.
struct ComputedTorqueSpec {
  std::vector<double> Kp;  ///< 1/s^2
  std::vector<double> Kd;  ///< 1/s
};

struct ControllerSpec {
  std::string name;
  ControllerType type = ControllerType::Snarc;
  SnarcSpec snarc{};
  PdSpec pd{};
  ComputedTorqueSpec ct{};
};

/// Parameter uncertainty for Monte Carlo studies: each run draws every listed quantity
/// uniformly within +-rel of its nominal value (a fraction), per joint and independently.
struct UncertaintySpec {
  double mass = 0.0;          ///< link masses and inertias (analytic arms only)
  double friction = 0.0;      ///< Coulomb and static friction levels
  double damping = 0.0;       ///< viscous damping (mujoco plants: only where it is given)
  double motor = 0.0;         ///< Kt, Kb, R of each motor
  double initial_q = 0.0;     ///< rad, absolute: added to q0 uniformly in +-initial_q
  double disturbance = 0.0;   ///< scales every disturbance amplitude by 1 +- this
  bool reseed_disturbance = true;  ///< draw a new random-disturbance and sensor-noise seed per run
};

struct Scenario {
  std::string name = "unnamed";
  std::string source;                ///< file it came from ("" for built-in)
  PlantSpec plant{};
  int pwm_bits = 13;                 ///< 0: no PWM quantization
  TrajectorySpec trajectory{};
  std::vector<double> q0;            ///< initial joint positions (rad) ...
  bool q0_relative = true;           ///< ... as offsets from q_d(0) when true
  std::vector<double> qd0;           ///< initial joint velocities (rad/s)
  double sample_period = 1e-3;       ///< controller Ts, s
  double duration = 60.0;            ///< s
  double final_window = 2.0;         ///< T_L, s
  double settle_time = 1.0;          ///< s: e_M_settled = max |e| for t >= settle_time
  std::uint64_t seed = 1;            ///< seeds sensors and disturbances (combined per joint)
  double divergence_velocity = 100.0;  ///< |qd| above this (rad/s) stops the run as diverged
  double max_work = 2e9;             ///< at most this many joint integration steps (all controllers; see sim/limits.hpp)
  std::vector<ControllerSpec> controllers;
  UncertaintySpec uncertainty{};     ///< used by Monte Carlo runs only
  TuneSpec tune{};                   ///< used by snarc tune only

  std::size_t joints() const { return plant.joints.size(); }
};

}  // namespace snarc::sim
