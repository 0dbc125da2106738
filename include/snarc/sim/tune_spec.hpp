// The `tune:` section of a scenario file: what `snarc tune` searches and how, as plain data
// (read and validated by snarc::io, turned into tune::TuneOptions by tune::options_from_spec;
// command-line options override it). Other commands ignore it. docs/tuning.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace snarc::sim {

/// A search range of one decision variable ("Lambda", "K1[0]"), in its physical units.
struct TuneBoundSpec {
  std::string name;
  double lo = 0, hi = 0;
  std::string where = {};  ///< "file:line: tune.bounds.NAME", for messages
};

/// A decision variable fixed at a value.
struct TuneFixSpec {
  std::string name;
  double value = 0;
  std::string where = {};
};

/// Defaults equal tune::TuneOptions' defaults.
struct TuneSpec {
  bool present = false;                ///< the scenario has a tune: section (dumped only then)
  std::string controller;              ///< "" = the first snarc controller
  std::vector<TuneFixSpec> fixes;      ///< tune.fix
  std::vector<TuneBoundSpec> bounds;   ///< tune.bounds
  std::vector<double> count_choices;   ///< tune.choices.count: network widths l
  std::string objective = "e_f";       ///< e_f | task_rms | e_M_after | rms_u
  std::string robust = "mean";         ///< mean | worst
  double weight_rms = 0.2, weight_tv = 0.05;
  double settle = 1.0;                 ///< s, for objective e_M_after
  std::size_t draws = 4, holdout = 8;
  std::size_t evals = 200;             ///< evaluation budget (start included)
  double time = 0;                     ///< wall-clock budget, s; 0 = none
  std::uint64_t seed = 1;
  double margin = 0.5;                 ///< sampled-time rule Ts * max(kd_i, Lambda_i) <= margin
  std::string global = "crs2";         ///< crs2 | esch | mlsl | none
  std::string local = "bobyqa";        ///< bobyqa | sbplx | none
  double global_fraction = 0.6;
};

}  // namespace snarc::sim
