// MuJoCo plants: the joint limits the scenario does not give are taken from the model file
// (snarc::model's import: URDF <limit>, MJCF range / forcerange / ctrlrange x gear /
// actuatorfrcrange). A torque plant joint with no torque limit anywhere is an error naming the
// field to set.
#include <cmath>
#include <stdexcept>
#include <string>

#include "schema.hpp"
#ifdef SNARC_IO_HAS_MODEL
#include "snarc/model/model_import.hpp"
#endif

namespace snarc::io::detail {

void fill_from_model(const Value& plant, sim::Scenario& s) {
#ifdef SNARC_IO_HAS_MODEL
  sim::PlantSpec& p = s.plant;
  if (p.kind != sim::PlantKind::Mujoco || p.model.empty()) return;
  const Map m(plant, {"kind", "arm", "model", "motors_enabled", "pwm_bits", "joint_defaults", "joints"});
  model::ImportedModel im;
  try {
    im = model::import_model(p.model);
  } catch (const std::runtime_error& e) {
    m.get("model").fail_detail(e.what());
  }
  const Value js = m.get("joints");
  const bool defaults_limit = m.has("joint_defaults") && m.get("joint_defaults").is_map() &&
                              m.get("joint_defaults").node()["torque_limit"].IsDefined();
  for (std::size_t i = 0; i < p.joints.size(); ++i) {
    sim::JointSpec& j = p.joints[i];
    const Value ji = js.at(i);
    std::size_t k = 0;
    try {
      k = im.joint_index(j.mujoco_joint);
    } catch (const std::runtime_error& e) {
      Value(ji.context(), ji.node()["mujoco_joint"], ji.path() + ".mujoco_joint").fail_detail(e.what());
    }
    const model::JointInfo& mj = im.joints[k];
    if (mj.type != "hinge" && mj.type != "slide")
      Value(ji.context(), ji.node()["mujoco_joint"], ji.path() + ".mujoco_joint")
          .fail_detail("joint '" + mj.name + "' is a " + mj.type + " joint; snarc drives hinge and slide joints");
    if (mj.limited && std::isnan(j.position_min)) j.position_min = mj.range_min;
    if (mj.limited && std::isnan(j.position_max)) j.position_max = mj.range_max;
    if (std::isnan(j.velocity_max)) j.velocity_max = mj.velocity_max;
    // Torque plants: the model's torque limit unless the scenario gives one.
    const bool given = defaults_limit || (ji.is_map() && ji.node()["torque_limit"].IsDefined());
    if (p.motors_enabled || given) continue;
    if (!(mj.torque_limit > 0))
      ji.fail_detail("joint '" + mj.name + "' has no torque limit in the model (no forcerange, ctrlrange x gear, "
                     "actuatorfrcrange or URDF effort" + im.actuator_hint() + "): set " + ji.path() + ".torque_limit (N m)");
    j.torque_limit = mj.torque_limit;
  }
#else
  (void)plant;
  (void)s;
#endif
}

}  // namespace snarc::io::detail
