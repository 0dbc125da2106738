// Study files: a sweep described as data (docs/saturation-study.md, "The study file"): the
// scenario, overrides for every cell, named cells (each a list of overrides), optional grids,
// draws, seed, the controllers kept, a paired comparison and a quick version for the tests.
// Every field is validated; unknown keys are refused (ScenarioError with file and line).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace snarc::io {

struct StudyFile {
  struct Cell {
    std::string name;               ///< letters, digits and _ . = + - (unique)
    std::vector<std::string> sets;  ///< "path=value" overrides of this cell
  };
  struct Located {
    std::string text;
    int line = 0;                   ///< 1-based line of the item in the file
  };
  std::string file;                 ///< the study file as given
  std::string name;                 ///< `name` (default: the file's stem)
  std::string scenario;             ///< builtin:<name>, or a path resolved against the study's folder
  std::vector<std::string> sets;    ///< `set`: overrides of every cell
  std::vector<std::string> controllers;  ///< `controllers`: kept, in scenario order; empty = all
  std::vector<Cell> cells;          ///< `cells`; empty = the grids alone
  std::vector<Located> grids;       ///< `grid`: --grid specs, crossed with the cells
  std::size_t draws = 0;            ///< `draws` per cell (0 = the nominal scenario once)
  std::uint64_t seed = 1;
  /// `compare`: reference / each other, paired by draw; reference "" = no comparison.
  std::string reference;
  std::vector<std::string> others;
  double tolerance = 0.01;          ///< verdict band around ratio 1, in (0, 1)
  /// `quick`: what --quick runs (a subset of the cells, fewer draws, extra overrides).
  bool has_quick = false;
  std::vector<std::string> quick_cells;  ///< names of `cells`; empty = all
  std::size_t quick_draws = 0;
  std::vector<std::string> quick_sets;
};

/// Loads and validates a study file. Throws ScenarioError (file, line, field, found, allowed).
StudyFile load_study(const std::string& path);

}  // namespace snarc::io
