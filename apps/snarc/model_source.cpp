// --model FILE: a scenario built from the model alone (snarc::model::plan_from_model), sized
// against the network's sup ||sigma||_1, and the torque-sufficiency check before any run.
#include <iostream>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "snarc/io/scenario_io.hpp"
#ifdef SNARC_APP_HAS_MODEL
#include "snarc/model/scenario_from_model.hpp"
#include "snarc/sim/sizing.hpp"
#endif

namespace snarc::app {

#ifdef SNARC_APP_HAS_MODEL
namespace {

// The plan's YAML loaded twice: once to measure the network's sup ||sigma||_1, then sized.
sim::Scenario build(const Options& o, std::string* text, bool refuse) {
  model::ModelPlan plan;
  try {
    plan = model::plan_from_model(o.model, o.model_joints, !refuse, o.model_torque_limits);
  } catch (const std::runtime_error& e) {
    throw io::ScenarioError(o.model, 0, 0, "", "", "", e.what());
  }
  const std::string name = "--model " + o.model;
  // show --model on a model without some torque limit: the unsized text, the fields to set named.
  if (!plan.missing_limits.empty()) {
    std::cerr << "warning: --model " << o.model << ": no torque limit in the model for";
    for (std::size_t i : plan.missing_limits)
      std::cerr << " plant.joints[" << i << "] (" << plan.joints[i].name << ")";
    std::cerr << "; the scenario below has .nan there (torque_limit, control_sat M and L, projection w_bar of that joint): "
                 "set them and run it with snarc run FILE; its shares are not sized (sup||sigma||_1 taken as 1): "
                 "lower w_bar until the certificate the run prints holds, or add the limit to the model\n";
    if (text) *text = model::plan_yaml(plan, 0.0);
    return sim::Scenario{};
  }
  sim::Scenario s = io::load_scenario_text(model::plan_yaml(plan, 0.0), name, o.sets);
  const double sigma = sim::network_sigma_sup(s, 0);
  const std::string yaml = model::plan_yaml(plan, sigma);
  s = io::load_scenario_text(yaml, name, o.sets);
  if (text) *text = yaml;
  // The check uses the loaded (possibly --set) trajectory and projection.
  const sim::ControllerSpec& c = s.controllers.at(0);
  const double sig = sim::network_sigma_sup(s, 0);
  plan.alpha_bar = c.snarc.alpha_bar;
  for (std::size_t i = 0; i < plan.joints.size() && i < s.joints(); ++i) {
    model::JointPlan& j = plan.joints[i];
    j.centre = s.trajectory.offset.at(i);
    j.amp = s.trajectory.amp.at(i);
    j.omega = s.trajectory.omega.at(i);
    j.torque_limit = s.plant.joints[i].torque_limit;
    j.network = c.snarc.w_bar.at(i) * sig;
  }
  model::inverse_dynamics_peaks(plan);
  const std::string short_ = model::torque_sufficiency(plan);
  if (!short_.empty() && !refuse) std::cerr << "warning: torque-sufficiency check: a run would be refused:\n" << short_;
  if (!short_.empty() && refuse)
    throw std::invalid_argument("torque-sufficiency check (before the run): the certified bound cannot hold the "
                                "trajectory's torque:\n" + short_);
  return s;
}

}  // namespace
#endif

sim::Scenario load_model_scenario(const Options& o, std::string* text, bool refuse) {
#ifdef SNARC_APP_HAS_MODEL
  return build(o, text, refuse);
#else
  (void)o;
  (void)text;
  (void)refuse;
  throw std::runtime_error("--model: this build has no MuJoCo backend (install libmujoco-dev and libtinyxml2-dev)");
#endif
}

}  // namespace snarc::app
