// Model import (snarc::model): an MJCF or URDF file as a user downloads it, rewritten with
// tinyxml2 so that MuJoCo 2.2.2 parses it and so that the only torque on the arm is snarc's.
// The rules (import_rules_text(), docs/mujoco.md "Import rules"):
//  - <include> files are inlined (paths relative to the including file, then the main file);
//    non-regular files (FIFOs, devices) and include cycles are refused.
//  - Model actuators are deleted from the dynamics (the <actuator> block, keyframe ctrl/act,
//    sensors reading actuators); their force/ctrl ranges are read first, as torque limits.
//  - Mesh, texture and skin files that are missing (or ROS package:// URIs that do not resolve)
//    are skipped with one note; the geoms using a skipped mesh are dropped. If such a geom
//    would have given a body its inertia (no <inertial>, or inertiafromgeom="true"), the import
//    fails: that would change the dynamics.
//  - Attributes newer than MuJoCo 2.2.2 are rewritten and reported: integrator="implicitfast"
//    -> "implicit"; kv, dampratio, inheritrange on actuators dropped (actuators are deleted);
//    joint actuatorfrcrange/actuatorfrclimited read as torque limits, then dropped;
//    actuatorgravcomp and body gravcomp dropped (no model-side gravity compensation);
//    autolimits="true" added when the file does not set it (the default of current MuJoCo).
// Units: SI, angles in rad (MuJoCo converts degrees at compile time).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

struct mjModel_;

namespace snarc::model {

inline constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

/// One joint of the compiled model (after the rewrite).
struct JointInfo {
  std::string name;             ///< the model's name ("" for unnamed joints)
  std::string type;             ///< hinge, slide, ball, free
  bool limited = false;         ///< position range applies
  double range_min = kNone;     ///< rad (hinge) or m (slide); NaN when not limited
  double range_max = kNone;
  double velocity_max = kNone;  ///< rad/s or m/s (URDF <limit velocity>); NaN = none
  double torque_limit = kNone;  ///< N m or N, symmetric bound; NaN = none in the model
  std::string torque_source;    ///< where torque_limit came from ("" when none)
  double damping = 0.0;         ///< N m s/rad, the model's dof damping
  double armature = 0.0;        ///< kg m^2
  double frictionloss = 0.0;    ///< N m
  double home = 0.0;            ///< home position: keyframe "home" (or the first key), else qpos0
  std::vector<std::string> actuators;  ///< model actuators on this joint (all removed)
  std::string coupled_to;       ///< the joint an MJCF <equality><joint> ties this one to ("" none)
};

/// One actuator of the original model and what snarc does with it.
struct ActuatorInfo {
  std::string name;
  std::string joint;        ///< "" when not a joint transmission
  std::string target;       ///< what it drives when not a joint ("tendon split ...")
  std::string kind;         ///< "motor", "position servo (kp 2000)", "general", ...
  std::string limit;        ///< what was read from it as a torque limit ("" none)
};

/// The imported model: the rewritten document and what was read from it.
struct ImportedModel {
  std::string path;                      ///< the file given
  bool urdf = false;
  std::string xml;                       ///< the document MuJoCo parses (actuators removed)
  std::vector<std::string> rewrites;     ///< what was changed, one line each
  std::vector<std::string> notes;        ///< skipped files, inferred limits
  std::vector<JointInfo> joints;         ///< every joint of the compiled model, in model order
  std::vector<ActuatorInfo> actuators;   ///< the original model's actuators
  std::string actuator_error;            ///< MuJoCo's error on the <actuator> block ("" when read)
  /// Index of the joint named `name` in `joints`; throws std::runtime_error listing the valid
  /// names when there is none.
  std::size_t joint_index(const std::string& name) const;
  /// "shoulder_pan, shoulder_lift, ..." (hinge and slide joints).
  std::string joint_names() const;
  /// "" or, when the <actuator> block could not be read, "; its <actuator> block was not read
  /// (MuJoCo 2.2.2: ...), so no torque limit came from it" for the no-limit messages.
  std::string actuator_hint() const;
};

/// Reads, rewrites and compiles `path` once to fill the tables. Throws std::runtime_error
/// naming the file (and the element or line) on any failure.
ImportedModel import_model(const std::string& path);

/// Compiles the rewritten document with MuJoCo (the caller owns the model, mj_deleteModel).
/// `warning` receives MuJoCo's compiler warning. Throws std::runtime_error on failure.
mjModel_* compile(const ImportedModel& m, std::string& warning);

/// Largest model, include or mesh file the import reads or lets MuJoCo read, bytes: 16 MiB or
/// SNARC_MAX_INPUT_BYTES, as for scenario files (snarc::io::max_input_bytes).
std::uintmax_t input_limit_bytes();

/// The import rules as printed by `snarc inspect` (several lines).
std::string import_rules_text();

}  // namespace snarc::model
