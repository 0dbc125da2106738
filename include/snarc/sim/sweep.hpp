// The result of a parameter sweep (filled by snarc::studies, written by snarc::report): the
// swept axes, and per cell and controller the summary of its runs (one run per cell without
// draws, else the Monte Carlo statistics of the cell's draws).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "snarc/sim/montecarlo.hpp"

namespace snarc::sim {

/// One swept `--set` path and its values, in grid order.
struct SweepAxis {
  std::string path;            ///< e.g. "trajectory.omega"
  std::string spec;            ///< as given, e.g. "0.5:2:7"
  std::vector<double> values;
  /// A named-cell axis (a study file's `cells:`, docs/saturation-study.md): value i applies
  /// every "path=value" of sets[i] at once and is printed as labels[i]; `values` are then the
  /// indices 0..n-1. Both empty for a grid axis.
  std::vector<std::string> labels;
  std::vector<std::vector<std::string>> sets;
  bool named() const { return !labels.empty(); }
};

struct SweepRow {
  std::size_t cell = 0;                 ///< row-major over the axes (the last axis fastest)
  std::vector<std::size_t> index;       ///< per axis
  std::size_t controller = 0;
  ControllerStats stats;                ///< over the cell's runs (runs = max(draws, 1))
  std::string note;                     ///< why the cell could not be built ("" when it could)
};

struct SweepResult {
  std::vector<SweepAxis> axes;
  std::size_t draws = 0;                ///< Monte Carlo draws per cell; 0 = the nominal scenario once
  std::uint64_t seed = 1;
  std::vector<std::string> types;       ///< per controller
  std::vector<SweepRow> rows;           ///< cell-major, then controller
  bool exact_quantiles = true;
};

}  // namespace snarc::sim
