// snarc sweep --study FILE: a study file (include/snarc/io/study_io.hpp) turned into what the
// sweep runs: the scenario options, the axes (the named cells first, then the grids), draws,
// seed, the controllers kept and the paired comparison.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "commands.hpp"
#include "snarc/sim/scenario.hpp"
#include "snarc/sim/sweep.hpp"

namespace snarc::app {

struct SweepSetup {
  Options options;                       ///< scenario and overrides (study's, quick's, then --set)
  std::vector<sim::SweepAxis> axes;
  std::size_t draws = 0;
  std::uint64_t seed = 1;
  std::vector<std::string> controllers;  ///< kept (scenario order); empty = all
  std::string reference;                 ///< paired comparison; "" = none
  std::vector<std::string> others;
  double tolerance = 0.01;
  std::string study_file;                ///< "" without --study
};

/// From the command line alone, or from o.study (with o.quick): --grid axes are added after the
/// study's, --draws / --seed given on the command line replace the study's. Throws
/// io::ScenarioError / std::invalid_argument (exit 2): a bad file, a scenario given twice,
/// --quick without --study or without a `quick` section.
SweepSetup sweep_setup(const Options& o);

/// Removes the controllers not in `keep` (empty = keep all); throws std::invalid_argument
/// naming a kept controller the scenario does not have.
void keep_controllers(sim::Scenario& s, const std::vector<std::string>& keep, const std::string& study_file);

/// Position of controller `name` in s; throws std::invalid_argument naming the study file.
std::size_t controller_position(const sim::Scenario& s, const std::string& name, const std::string& study_file);

}  // namespace snarc::app
