// Reports of a Monte Carlo study (snarc::studies): the per-controller, per-joint summary as
// JSON and as a Markdown table, and every run's indices as CSV. SI units, as report.hpp.
#pragma once

#include <cstddef>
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

/// The CSV is written as the study streams: the header, then one line per run x controller x
/// joint: run, controller, joint (1-based), that run's indices (rms_e, rms_u, e_M, e_f, u_peak,
/// u_peak_applied, frac_at_limit, tv_per_s: `indices[0..8)`), completed, t_end, then e_M_settled,
/// rms_u_feedback, rms_u_network, rms_u_robust (`indices[8..12)`).
std::string montecarlo_csv_header(const sim::Scenario& s);
void append_montecarlo_csv_row(std::string& out, std::size_t run, const std::string& controller, std::size_t joint,
                               const double* indices, bool completed, double t_end);

/// Markdown: heading, units note, one row per controller x joint x index with mean, std,
/// median, p95 and worst; then runs at the limit and diverged runs per controller.
std::string montecarlo_table(const sim::Scenario& s, const sim::MonteCarloResult& r, std::uint64_t seed);

/// report.html: one self-contained page (as html_report): the scenario, the study (runs, seed,
/// uncertainty ranges), one table per index with the statistics over the runs (mean, std,
/// median, p95, worst) per controller and joint, the runs per controller (at limit, diverged,
/// non-finite, unbuildable, failed verdict) and the definitions. Each number carries data-path
/// (its place in montecarlo.json, e.g. "controllers.0.joints.1.e_f.p95") and data-raw.
std::string montecarlo_html(const sim::Scenario& s, const sim::MonteCarloResult& r, std::uint64_t seed);

}  // namespace snarc::report
