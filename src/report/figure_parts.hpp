// The figures' contents as gnuplot datablocks and commands (internal to snarc::report).
#pragma once

#include <cstddef>
#include <vector>

#include "gnuplot.hpp"
#include "snarc/sim/results.hpp"
#include "snarc/sim/scenario.hpp"

namespace snarc::report::detail {

/// Width of one panel in pixels: the figures are two panels (1400 px) wide, the overlay 700 px
/// per joint column (a panel's plot area is narrower still).
inline constexpr std::size_t kPanelPixels = 700;

/// At most this many points per curve: the minimum and the maximum of each pixel column
/// (docs/outputs.md "Figures"); a log-scale envelope keeps one maximum per column.
inline constexpr std::size_t kMaxPoints = 2 * kPanelPixels;

/// One controller, 2 x 2: (a) path, (b) magnified part, (c) u_j(t), (d) e_j(t).
/// The run must have at least two samples.
FigureParts run_figure(const sim::Scenario& s, const sim::RunResult& r);

/// All controllers: |e_j|(t) on a log scale (top row) and u_j(t) (bottom row), one column
/// per joint. Every run must have at least two samples.
FigureParts overlay_figure(const sim::Scenario& s, const std::vector<const sim::RunResult*>& runs);

}  // namespace snarc::report::detail
