// The series of `snarc run` / `snarc compare` streamed to disk as the run goes (one file per
// controller and one reference file, in the output's staging folder), with a bounded
// decimated copy kept in memory for the figures and report.html. Options: --series,
// --series-format, --series-precision.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "snarc/sim/results.hpp"
#include "snarc/sim/scenario.hpp"
#include "snarc/sim/series_sink.hpp"

namespace snarc::app {

/// What goes into the series files.
struct SeriesOptions {
  enum class Mode { Full, Every, None };
  enum class Format { Csv, CsvGz };
  enum class Precision { Resolution, Exact, Digits };
  Mode mode = Mode::Full;
  std::uint64_t every = 1;                      ///< Mode::Every: every K-th sample (k % K == 0), K >= 1
  Format format = Format::CsvGz;                ///< default: gzip (docs/outputs.md says why)
  Precision precision = Precision::Resolution;  ///< default: each column to its resolution
  int digits = 0;                               ///< Precision::Digits: significant digits, 1..17
};

/// Parses the three option texts ("full" | "every=K" | "none"; "csv" | "csv.gz";
/// "resolution" | "exact" | 1..17). Throws std::invalid_argument naming the option, the value
/// found and the values allowed (exit 2).
SeriesOptions parse_series_options(const std::string& series, const std::string& format, const std::string& precision);

/// File name of a controller's series: series_<name>.csv or series_<name>.csv.gz.
std::string series_file_name(const std::string& controller, const SeriesOptions& o);

/// File name of the reference (t, q_d, x_d, y_d), written once per output: reference.csv or
/// reference.csv.gz.
std::string reference_file_name(const SeriesOptions& o);

/// How one column is written: fixed with `decimals` decimals (trailing zeros dropped), or
/// `significant` significant digits, or (both 0 / -1) the shortest round-trip text.
struct ColumnFormat {
  int decimals = -1;    ///< >= 0: fixed notation
  int significant = 0;  ///< > 0: %.*g
};

/// The format of each column kind under o for scenario s, in the order of the CSV columns
/// (t, q, q_d, e, q_meas, q_hat, q_hat_dot, u_cmd, u_applied, w_norm, alpha, task); see
/// docs/outputs.md "Precision" for the rule of each.
std::vector<ColumnFormat> series_column_formats(const sim::Scenario& s, const SeriesOptions& o);

/// Bytes of the series files of s under o, estimated before the run (for the size and
/// free-space checks): fields x rows x bytes per field, times the compression ratio.
double estimate_series_bytes(const sim::Scenario& s, const SeriesOptions& o);

/// At most this many rows of a run are kept in memory for the figures: half before the final
/// window, half inside it.
inline constexpr std::size_t kKeptRows = 16384;

/// The sink given to sim::RunOptions::sink. With a folder function, each run's rows go to
/// <folder()>/<series_file_name> (via a temporary, renamed when complete and checked; folder()
/// is first called at the first run's begin(), i.e. once the scenario is known to build),
/// and the reference of each sample, once, to <folder()>/<reference_file_name> (from the
/// first run that reaches the sample; placed by finish());
/// without one (no -o) or with --series none nothing is written. Either way end() puts into RunResult::series
/// a decimated copy of at most kKeptRows rows, each a real sample: per bucket of samples the
/// first one and those where e_j and u_cmd,j reach their minimum and maximum and where the
/// path gap is largest, so peaks survive. Throws std::runtime_error naming the file when a
/// write fails. `ended` (when given) is called with each finished result, its kept copy in
/// place (e.g. to start drawing its figure while the next run simulates).
class SeriesOutput final : public sim::SeriesSink {
 public:
  SeriesOutput(const sim::Scenario& s, const SeriesOptions& o, std::function<std::string()> folder,
               std::function<void(const sim::RunResult&)> ended = {});
  ~SeriesOutput() override;
  SeriesOutput(const SeriesOutput&) = delete;
  SeriesOutput& operator=(const SeriesOutput&) = delete;

  void begin(const sim::SeriesLayout& layout) override;
  void row(const sim::SampleRow& r) override;
  void end(sim::RunResult& result) override;
  /// After the last run: the reference file finished, checked and renamed (nothing to do
  /// without a folder or with --series none). Throws std::runtime_error naming the file.
  void finish();

  /// Files written and closed so far (full paths).
  const std::vector<std::string>& files() const { return files_; }

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  std::vector<std::string> files_;
};

}  // namespace snarc::app
