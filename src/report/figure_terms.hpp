// The terms of (10) as a figure (internal to snarc::report): per snarc controller and joint,
// the rms of the feedback, network and robust terms on a log scale, so that a dead term shows.
#pragma once

#include <vector>

#include "gnuplot.hpp"
#include "snarc/sim/results.hpp"
#include "snarc/sim/scenario.hpp"

namespace snarc::report::detail {

/// The runs with the terms of (10) (finite rms of the three terms on every joint).
std::vector<const sim::RunResult*> runs_with_terms(const std::vector<sim::RunResult>& runs);

/// One panel per joint: grouped bars rms(feedback), rms(network), rms(robust) per controller,
/// log scale in the unit of u. `runs` non-empty, each from runs_with_terms.
FigureParts terms_figure(const sim::Scenario& s, const std::vector<const sim::RunResult*>& runs);

}  // namespace snarc::report::detail
