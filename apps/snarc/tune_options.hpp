// snarc tune's options as text (the command line's, or the Python module's keyword arguments)
// and their translation into snarc::tune::TuneOptions, shared by apps/snarc/cmd_tune.cpp and
// python/src/module.cpp so that both refuse bad input with the same messages.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "snarc/sim/tune_spec.hpp"
#include "snarc/tune/tune.hpp"

namespace snarc::app {

struct TuneCli {
  Options base;  // scenario, -o, --set, --controller
  std::size_t evals = 200, draws = 4, holdout = 8;
  double time_s = 0, weight_rms = 0.2, weight_tv = 0.05, settle = 1.0, margin = 0.5, global_fraction = 0.6;
  std::string robust = "mean", objective = "e_f", global = "crs2", local = "bobyqa", resume;
  std::uint64_t seed = 1;
  int threads = 0;
  std::vector<std::string> fixes, bounds, choices;  // "NAME=VALUE", "NAME=LO:HI", "count=A,B,..."
  std::vector<std::string> tie;  // "K1,Lambda" or "none" (repeatable)
  /// Whether the option NAME (the flag without "--": "evals", "weight-rms", ...) was given: a
  /// given option replaces the scenario's tune: value. Empty = every option counts as given.
  std::function<bool(const char*)> given;
};

/// The scenario's tune: section `t` with the options given in c on top (a --fix or --bound
/// replaces the section's entry of the same name, or its whole family: "--fix kd=30" replaces
/// tune.bounds.kd). Throws std::invalid_argument naming the flag and what is wrong (a choice
/// outside its set, --fix / --bound / --choices malformed, a number that is not one); the
/// ranges of the numbers are TuneOptions::validate()'s.
tune::TuneOptions to_options(const TuneCli& c, sim::TuneSpec t = {});

/// The history fingerprint of a run: the options' and the input scenario's YAML's (FNV-1a).
std::string tune_fingerprint(const tune::TuneOptions& opt, const std::string& input_yaml);

}  // namespace snarc::app
