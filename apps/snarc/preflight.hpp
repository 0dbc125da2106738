// Checks before a run writes (output size against a ceiling and the free disk space) and the
// verdict after it (a completed run whose result cannot be trusted fails the command).
#pragma once

#include <string>
#include <vector>

#include "snarc/sim/results.hpp"
#include "snarc/sim/scenario.hpp"

namespace snarc::app {

/// Default ceiling of one output folder's size, bytes (--max-output overrides it).
inline constexpr double kDefaultMaxOutputBytes = 4e9;

/// Sets the ceiling (bytes, > 0).
void set_max_output_bytes(double bytes);

/// Estimates the files of a run output in dir; throws std::invalid_argument (exit 2) when
/// they exceed the ceiling, std::runtime_error (exit 1) when the disk holding dir has less
/// free space than the estimate plus 10 %. Both messages give the numbers and the way out.
/// series_bytes: the series files' estimate (< 0: sim::estimate_work's full-precision CSV).
void preflight_output(const sim::Scenario& s, const std::string& dir, double series_bytes = -1);

/// kOk, or kDiverged after saying on stderr why a completed run is not a result
/// (RunResult::verdict); a warning (mostly at the limit) is printed and keeps kOk.
int judge_runs(const sim::Scenario& s, const std::vector<sim::RunResult>& runs);

}  // namespace snarc::app
