// Reports of a Monte Carlo study (sim::monte_carlo): the per-controller, per-joint summary as
// JSON and as a Markdown table, and every run's indices as CSV. SI units, as report.hpp.
#pragma once

#include <cstdint>
#include <string>

#include "snarc/sim/montecarlo.hpp"
#include "snarc/sim/scenario.hpp"

namespace snarc::report {

/// {"scenario", "runs", "seed", "final_window_s", "units", "uncertainty": {...},
///  "controllers": [{"name", "type", "runs", "runs_at_limit", "diverged",
///  "joints": [{"rms_e": {"mean", "std", "median", "p95", "worst"}, "rms_u", "e_M", "e_f",
///  "u_peak"}]}]}. Nothing depends on the thread count, so equal seeds give equal text.
std::string montecarlo_json(const sim::Scenario& s, const sim::MonteCarloResult& r, std::uint64_t seed);

/// One line per run x controller x joint: run, controller, joint, then that run's indices
/// (rms_e, rms_u, e_M, e_f, u_peak, u_peak_applied, frac_at_limit, tv_per_s), completed, t_end.
std::string montecarlo_csv(const sim::Scenario& s, const sim::MonteCarloResult& r);

/// Markdown: heading, units note, one row per controller x joint x index with mean, std,
/// median, p95 and worst; then runs at the limit and diverged runs per controller.
std::string montecarlo_table(const sim::Scenario& s, const sim::MonteCarloResult& r, std::uint64_t seed);

}  // namespace snarc::report
