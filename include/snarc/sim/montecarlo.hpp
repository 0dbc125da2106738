// Monte Carlo studies: the draws (plant parameters, the initial state and the disturbance drawn
// within the scenario's uncertainty ranges; draw k depends only on (seed, k)) and the summary
// types. The study itself runs on the studies engine (snarc/studies/montecarlo.hpp).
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
  std::size_t nonfinite = 0;      ///< runs with a non-finite state estimate or index
  std::size_t unbuildable = 0;    ///< draws whose scenario could not be built (check_scenario)
  /// Completed, finite runs whose result is still not trustworthy (sim::run_verdict: every
  /// sample rejected, an empty final window).
  std::size_t verdict_failed = 0;
};

struct MonteCarloResult {
  std::vector<ControllerStats> controllers;
  std::size_t runs = 0;                ///< draws aggregated
  std::vector<std::string> types;      ///< controller types, per controller
  bool exact_quantiles = true;         ///< false: median/p95 from the streaming sketch
};

/// The scenario of run k: parameters drawn from the uncertainty ranges (k = 0..runs-1).
Scenario draw_scenario(const Scenario& nominal, std::uint64_t seed, std::size_t k);

/// Mean, standard deviation, median, 95th percentile and worst (largest) of `v`.
Stat summarize(std::vector<double> v);

}  // namespace snarc::sim
