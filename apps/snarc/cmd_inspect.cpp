// snarc inspect MODEL [--json]: the model as snarc will use it (snarc::model), and the notes
// printed before a MuJoCo run (what the import rewrote, model damping, passive joints).
#include <cmath>
#include <iostream>
#include <set>
#include <stdexcept>

#include "commands.hpp"
#ifdef SNARC_APP_HAS_MODEL
#include "snarc/model/inspect.hpp"
#endif

namespace snarc::app {

int cmd_inspect(const Options& o) {
#ifdef SNARC_APP_HAS_MODEL
  try {
    const model::Inspection in = model::inspect(o.scenario);
    std::cout << (o.json ? model::inspect_json(in) : model::inspect_text(in)) << std::flush;
  } catch (const std::runtime_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kBadInput;
  }
  return kOk;
#else
  (void)o;
  std::cerr << "error: this build has no MuJoCo backend (install libmujoco-dev and libtinyxml2-dev and rebuild)\n";
  return kOther;
#endif
}

void print_model_notes(const sim::Scenario& s, std::ostream& err) {
#ifdef SNARC_APP_HAS_MODEL
  if (s.plant.kind != sim::PlantKind::Mujoco) return;
  model::ImportedModel im;
  try {
    im = model::import_model(s.plant.model);
  } catch (const std::runtime_error&) {
    return;  // the run itself reports it
  }
  err << "note: model " << s.plant.model << ": " << im.rewrites.size()
      << " import rewrite(s) (model actuators removed from the dynamics; `snarc inspect` lists them)\n";
  for (const std::string& n : im.notes)
    if (n.rfind("skipped", 0) == 0) err << "note: " << n << "\n";
  std::set<std::string> controlled;
  for (std::size_t i = 0; i < s.plant.joints.size(); ++i) {
    const sim::JointSpec& j = s.plant.joints[i];
    controlled.insert(j.mujoco_joint);
    if (!std::isnan(j.damping)) continue;
    for (const model::JointInfo& mj : im.joints)
      if (mj.name == j.mujoco_joint && mj.damping > 0)
        err << "note: joint " << i + 1 << " (" << mj.name << "): the model's damping " << mj.damping
            << " N m s/rad applies; override with --set plant.joints[" << i << "].damping=VALUE\n";
  }
  std::string passive;
  // Ball joints are never driven: listed as passive too, with their type.
  for (const model::JointInfo& mj : im.joints)
    if ((mj.type == "hinge" || mj.type == "slide") && !controlled.count(mj.name)) passive += " " + mj.name;
    else if (mj.type == "ball") passive += " " + mj.name + " (ball)";
  if (!passive.empty())
    err << "note: joints not controlled, passive (free under gravity, their damping and the coupling):" << passive << "\n";
#else
  (void)s;
  (void)err;
#endif
}

}  // namespace snarc::app
