// The paired comparison of a study (filled by snarc::studies, written by snarc::report): per
// cell, the ratio of each index between a reference controller and each other one, paired by
// Monte Carlo draw (draw k of both ran on the same drawn plant), as a geometric mean with a
// 95 % confidence interval; and the per-term rms of (10) of every compared controller.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace snarc::sim {

/// Verdict of one ratio against the tolerance tol: the CI below 1 - tol, above 1 + tol, or
/// neither; kNotAvailable when the CI is undefined (fewer than 2 pairs, no finite pair).
enum PairedVerdict : int { kRefLower = -1, kWithin = 0, kRefHigher = 1, kNotAvailable = 2 };

struct PairedRatio {
  std::size_t cell = 0;        ///< sweep cell
  std::size_t other = 0;       ///< position in PairedResult::others
  std::size_t joint = 0;       ///< 0-based
  std::size_t index = 0;       ///< position in PairedResult::indices
  double ratio = std::numeric_limits<double>::quiet_NaN();  ///< geometric mean of ref/other over the pairs
  double lo = std::numeric_limits<double>::quiet_NaN();     ///< 95 % CI (Student t on the log-ratios)
  double hi = std::numeric_limits<double>::quiet_NaN();
  std::size_t pairs = 0;       ///< draws with both values finite and > 0
  std::size_t zero_pairs = 0;  ///< draws with both values exactly 0 (ratio taken as 1 when no other pair)
  double ref_mean = std::numeric_limits<double>::quiet_NaN();    ///< over the cell's finite values
  double other_mean = std::numeric_limits<double>::quiet_NaN();
  int verdict = kNotAvailable;
};

/// Mean over the draws of one controller's rms of the three terms of (10) and of u, one joint
/// (units of u; NaN for a controller without those terms).
struct PairedTerms {
  std::size_t cell = 0, controller = 0, joint = 0;  ///< controller: 0 = reference, k = others[k-1]
  std::array<double, 4> rms{};                       ///< feedback, network, robust, u
};

struct PairedResult {
  std::string reference;
  std::vector<std::string> others;
  std::vector<std::string> indices;      ///< e.g. e_f, rms_u (units in index_units)
  std::vector<std::string> index_units;  ///< "rad", "V", "V/s", "1"
  double tolerance = 0.01;
  std::size_t draws = 0;                 ///< per cell (max(draws, 1))
  std::vector<std::string> cell_labels;  ///< per cell
  std::vector<PairedRatio> rows;         ///< cell-major, then other, joint, index
  std::vector<PairedTerms> terms;        ///< cell-major, then controller, joint
};

}  // namespace snarc::sim
