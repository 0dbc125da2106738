// Study file -> sweep setup (see sweep_study.hpp).
#include "sweep_study.hpp"

#include <stdexcept>

#include "snarc/io/scenario_io.hpp"
#include "snarc/io/study_io.hpp"
#include "snarc/studies/sweep.hpp"

namespace snarc::app {

namespace {

std::string names_of(const sim::Scenario& s) {
  std::string t;
  for (const auto& c : s.controllers) t += (t.empty() ? "" : ", ") + c.name;
  return t;
}

}  // namespace

SweepSetup sweep_setup(const Options& o) {
  SweepSetup st;
  st.options = o;
  st.draws = static_cast<std::size_t>(o.draws);
  st.seed = o.seed;
  if (o.study.empty()) {
    if (o.quick) throw std::invalid_argument("--quick: only with --study FILE (the study file's `quick` section)");
    if (o.grids.empty()) throw std::invalid_argument("sweep: --grid is required (or --study FILE)");
    for (const std::string& g : o.grids) st.axes.push_back(studies::parse_grid(g));
    return st;
  }
  if (!o.scenario.empty())
    throw std::invalid_argument("--study " + o.study + ": the study file names its scenario; do not give one (" +
                                o.scenario + ") as well");
  const io::StudyFile f = io::load_study(o.study);
  if (o.quick && !f.has_quick)
    throw std::invalid_argument("--quick: " + o.study + " has no `quick` section");
  st.study_file = o.study;
  st.options.scenario = f.scenario;
  st.options.sets = f.sets;
  if (o.quick) st.options.sets.insert(st.options.sets.end(), f.quick_sets.begin(), f.quick_sets.end());
  st.options.sets.insert(st.options.sets.end(), o.sets.begin(), o.sets.end());
  st.draws = o.draws_given ? static_cast<std::size_t>(o.draws) : o.quick ? f.quick_draws : f.draws;
  st.seed = o.seed_given ? o.seed : f.seed;
  // The named cells as one axis (the quick subset in the file's order).
  if (!f.cells.empty()) {
    sim::SweepAxis a;
    a.path = "cell_name";
    a.spec = f.name;
    for (const auto& c : f.cells) {
      bool on = !o.quick || f.quick_cells.empty();
      for (const auto& q : f.quick_cells) on = on || q == c.name;
      if (!on) continue;
      a.values.push_back(static_cast<double>(a.labels.size()));
      a.labels.push_back(c.name);
      a.sets.push_back(c.sets);
    }
    st.axes.push_back(std::move(a));
  }
  for (const auto& g : f.grids) {
    try {
      st.axes.push_back(studies::parse_grid(g.text));
    } catch (const std::invalid_argument& e) {
      throw io::ScenarioError(o.study, g.line, 0, "grid", "", "", e.what());
    }
  }
  for (const std::string& g : o.grids) st.axes.push_back(studies::parse_grid(g));
  st.controllers = f.controllers;
  st.reference = f.reference;
  st.others = f.others;
  st.tolerance = f.tolerance;
  return st;
}

void keep_controllers(sim::Scenario& s, const std::vector<std::string>& keep, const std::string& study_file) {
  if (keep.empty()) return;
  for (const std::string& k : keep) controller_position(s, k, study_file);
  std::vector<sim::ControllerSpec> kept;
  for (auto& c : s.controllers)
    for (const std::string& k : keep)
      if (c.name == k) kept.push_back(std::move(c));
  s.controllers = std::move(kept);
}

std::size_t controller_position(const sim::Scenario& s, const std::string& name, const std::string& study_file) {
  for (std::size_t i = 0; i < s.controllers.size(); ++i)
    if (s.controllers[i].name == name) return i;
  throw std::invalid_argument(study_file + ": controller '" + name + "' is not in the scenario (it has: " + names_of(s) + ")");
}

}  // namespace snarc::app
