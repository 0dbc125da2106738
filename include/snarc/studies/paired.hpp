// Paired comparison on a sweep: wraps the sweep's sink, keeps each cell's records and, when a
// cell is complete, computes for every compared controller, joint and index the ratio
// reference / other paired by draw (docs/saturation-study.md). Common random numbers make
// the pairs: draw k of every controller in a cell runs on the same drawn scenario.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "snarc/sim/paired.hpp"
#include "snarc/studies/records.hpp"
#include "snarc/studies/runner.hpp"
#include "snarc/studies/sweep.hpp"

namespace snarc::studies {

/// Two-sided 95 % Student t quantile with df degrees of freedom (df >= 1; table to 30, then a
/// Cornish-Fisher expansion, |error| < 1e-4).
double student_t975(std::size_t df);

/// Geometric mean of ref[k] / other[k] over the k where both are finite and > 0, and its
/// 95 % CI (Student t on the log-ratios; NaN bounds with fewer than 2 such pairs). When no
/// such pair exists and every finite pair is 0 / 0, the ratio is 1 with CI [1, 1]. The vectors
/// have equal length (one entry per draw; NaN = no value).
struct Ratio {
  double ratio, lo, hi;
  std::size_t pairs, zero_pairs;
};
Ratio paired_ratio(const std::vector<double>& ref, const std::vector<double>& other);

/// The verdict of a CI [lo, hi] against tolerance tol (sim::PairedVerdict).
int paired_verdict(double lo, double hi, double tol);

/// Indices compared (JointField) and their names / units ("u" = the scenario's unit of u).
struct PairedIndex {
  JointField field;
  const char* name;
  const char* unit;
};
const std::vector<PairedIndex>& paired_indices();

struct PairedSpec {
  std::size_t reference = 0;         ///< controller position in the scenario
  std::vector<std::size_t> others;   ///< controller positions
  std::vector<std::string> names;    ///< every controller's name (scenario order)
  double tolerance = 0.01;
};

/// Forwards every record to `inner` (the sweep's sink) and folds the pairs cell by cell.
class PairedSink : public Sink {
 public:
  PairedSink(Sink& inner, const SweepSpec& spec, const RecordLayout& layout, const PairedSpec& p,
             const std::string& u_unit);
  void consume(std::size_t item, const double* record) override;
  const sim::PairedResult& result() const { return res_; }

 private:
  Sink& inner_;
  SweepSpec spec_;
  RecordLayout L_;
  PairedSpec p_;
  std::vector<double> cell_;  // the current cell's records, draw-major
  sim::PairedResult res_;
};

/// Text of cell c: the axes' values joined by ", " (a named axis by its label, a grid axis as
/// path=value).
std::string cell_label(const std::vector<sim::SweepAxis>& axes, std::size_t c);

}  // namespace snarc::studies
