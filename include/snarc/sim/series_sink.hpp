// A receiver of a run's time series as it is produced (RunOptions::sink), so that a caller can
// write the samples to disk or decimate them without the simulator holding the whole series.
#pragma once

#include <cstddef>
#include <string>

#include "snarc/sim/results.hpp"

namespace snarc::sim {

/// What one run will record: called once before its first sample.
struct SeriesLayout {
  std::size_t controller_index = 0;  ///< index in Scenario::controllers
  std::string controller;            ///< its name
  std::size_t joints = 0;            ///< N: each per-joint pointer of SampleRow holds N values
  bool has_task = false;             ///< planar arm: SampleRow::p and p_d hold (x, y)
  std::size_t samples = 0;           ///< samples of a complete run (a stopped run has fewer)
  std::size_t final_start = 0;       ///< index of the first sample in the final window T_L
  double sample_period = 0;          ///< Ts, s
};

/// One recorded sample; the pointers are valid during SeriesSink::row() only. Units and
/// meaning as in Series (results.hpp); NaN where a baseline has no observer or network.
struct SampleRow {
  std::size_t k = 0;  ///< sample index
  double t = 0;       ///< s
  const double *q = nullptr, *q_d = nullptr, *e = nullptr, *q_meas = nullptr;  ///< rad, N each
  const double *q_hat = nullptr, *q_hat_dot = nullptr;                         ///< rad, rad/s
  const double *u_cmd = nullptr, *u_applied = nullptr;                         ///< V (or N m)
  const double* w_norm = nullptr;                                              ///< 1
  double alpha = 0;                                                            ///< 1
  const double *p = nullptr, *p_d = nullptr;  ///< m, (x, y); null without a task space
};

/// Receives every sample of every run it is given to (one run at a time). May throw (e.g.
/// std::runtime_error for a failed write): the exception leaves simulate() unchanged.
class SeriesSink {
 public:
  virtual ~SeriesSink() = default;
  /// Before the first sample of a run.
  virtual void begin(const SeriesLayout& layout) = 0;
  /// Each sample, in order.
  virtual void row(const SampleRow& r) = 0;
  /// After the last sample (also when the run stopped early), with the finished result; the
  /// sink may fill result.series (e.g. with a decimated copy for figures).
  virtual void end(RunResult& result) = 0;
};

}  // namespace snarc::sim
