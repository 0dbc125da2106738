// The figures' contents as gnuplot datablocks and commands (internal to snarc::report).
#pragma once

#include <cstddef>
#include <vector>

#include "gnuplot.hpp"
#include "snarc/sim/results.hpp"
#include "snarc/sim/scenario.hpp"

namespace snarc::report::detail {

/// At most this many points per curve.
inline constexpr std::size_t kMaxPoints = 5000;

/// One controller, 2 x 2: (a) path, (b) magnified part, (c) u_j(t), (d) e_j(t).
/// The run must have at least two samples.
FigureParts run_figure(const sim::Scenario& s, const sim::RunResult& r);

/// All controllers: |e_j|(t) on a log scale (top row) and u_j(t) (bottom row), one column
/// per joint. Every run must have at least two samples.
FigureParts overlay_figure(const sim::Scenario& s, const std::vector<const sim::RunResult*>& runs);

}  // namespace snarc::report::detail
