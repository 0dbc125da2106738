// Monte Carlo studies: many closed-loop runs of a scenario, each with plant parameters, the
// initial state and the disturbance drawn within the scenario's uncertainty ranges; every
// controller runs on every draw; indices aggregated per controller and joint. Draw k depends
// only on (seed, k), so the results are identical for any number of threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "snarc/sim/results.hpp"
#include "snarc/sim/scenario.hpp"

namespace snarc::sim {

/// Summary of one index over the runs.
struct Stat {
  double mean = 0, std = 0, median = 0, p95 = 0, worst = 0;
};

/// Aggregates of one joint of one controller.
struct JointStats {
  Stat rms_e, rms_u, e_M, e_f, u_peak;
};

struct ControllerStats {
  std::string name;
  std::vector<JointStats> joints;
  std::size_t runs = 0;
  std::size_t runs_at_limit = 0;  ///< runs in which the applied output reached the limit
  std::size_t diverged = 0;       ///< runs stopped early
};

struct MonteCarloOptions {
  std::size_t runs = 100;
  std::uint64_t seed = 1;
  unsigned threads = 1;  ///< 0: all hardware threads
  std::function<void(std::size_t done, std::size_t total)> progress;  ///< from the calling thread
};

struct MonteCarloResult {
  std::vector<ControllerStats> controllers;
  /// Per run and controller, the indices (runs x controllers), for CSV output.
  std::vector<std::vector<RunResult>> runs;
};

/// The scenario of run k: parameters drawn from the uncertainty ranges (k = 0..runs-1).
Scenario draw_scenario(const Scenario& nominal, std::uint64_t seed, std::size_t k);

/// Runs every controller on `runs` draws; throws std::invalid_argument for a bad scenario.
MonteCarloResult monte_carlo(const Scenario& nominal, const MonteCarloOptions& opt);

/// Mean, standard deviation, median, 95th percentile and worst (largest) of `v`.
Stat summarize(std::vector<double> v);

}  // namespace snarc::sim
