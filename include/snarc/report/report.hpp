// Reports of a comparison: indices as JSON and as a Markdown table laid out like the paper's
// Table I, time series as CSV, and figures (analogues of Figs. 5-7 plus an overlay).
// Files are written atomically: to a temporary file in the same folder, then renamed.
#pragma once

#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "snarc/sim/results.hpp"
#include "snarc/sim/scenario.hpp"

namespace snarc::report {

/// {"scenario": ..., "units": {...}, "controllers": [{"name", "type", "certified",
///  "joints": [{"rms_e", "rms_u", "e_M", "e_f", "u_peak", ...}], ...}]} (SI units).
std::string indices_json(const sim::Scenario& s, const std::vector<sim::RunResult>& runs);

/// Markdown table: one row per index, two columns (joints) per controller, as Table I.
std::string markdown_table(const sim::Scenario& s, const std::vector<sim::RunResult>& runs);

/// CSV of one run's series: t, then per joint q, e, q_meas, q_hat, q_hat_dot, u_cmd,
/// u_applied, w_norm, then alpha (and x, y for planar arms). The reference (q_d, x_d, y_d),
/// the same for every controller, is reference_csv. u_unit labels the command columns ("V",
/// or "N m" when the motors are disabled). NaN is an empty field.
std::string series_csv(const sim::RunResult& run, std::string_view u_unit = "V");

/// CSV of the reference the run followed: t, q_d per joint (and x_d, y_d for planar arms).
std::string reference_csv(const sim::RunResult& run);

/// The header fields of series_csv for `joints` joints, in column order ("t[s]", "q_1[rad]",
/// ..., "alpha[1]", then "x[m]", "y[m]" when has_task). With `joint_names`
/// (joint_names(scenario)) the per-joint fields carry them: "q_1(shoulder_pan)[rad]".
std::vector<std::string> series_csv_header(std::size_t joints, bool has_task, std::string_view u_unit = "V",
                                           const std::vector<std::string>& joint_names = {});

/// The header fields of reference_csv: "t[s]", "q_d_1[rad]", ..., then "x_d[m]", "y_d[m]"
/// when has_task (joint names as in series_csv_header).
std::vector<std::string> reference_csv_header(std::size_t joints, bool has_task,
                                              const std::vector<std::string>& joint_names = {});

struct FigureResult {
  bool made = false;      ///< false: skipped (message says why, e.g. gnuplot not installed)
  bool failed = false;    ///< gnuplot is there but a figure could not be made (an error, not a skip)
  int signal = 0;         ///< gnuplot was killed by this signal (e.g. SIGINT from Ctrl-C), else 0
  std::string message;
  std::vector<std::string> files;
};

/// Writes PNG and SVG figures into dir (which must exist): per controller (a) desired and
/// actual task path, (b) a magnified part, (c) control signals, (d) tracking errors; plus one
/// overlay comparing the controllers. Never throws for a missing plotting tool.
FigureResult make_figures(const std::string& dir, const sim::Scenario& s, const std::vector<sim::RunResult>& runs);

/// make_figures in steps, so that the figures are drawn while the next controller simulates:
/// add(run) starts that run's figure at once (gnuplot on a thread of the drawer's own, one
/// core left to the caller), finish(runs) draws the overlay and the terms figure with every
/// core and waits for all; it returns what make_figures(dir, s, runs) returns for the runs
/// added in that order. Destroying the drawer waits for the figures already started and drops
/// the others. s must outlive the drawer.
class FigureDrawer {
 public:
  FigureDrawer(std::string dir, const sim::Scenario& s);
  ~FigureDrawer();
  FigureDrawer(const FigureDrawer&) = delete;
  FigureDrawer& operator=(const FigureDrawer&) = delete;

  void add(const sim::RunResult& r);
  FigureResult finish(const std::vector<sim::RunResult>& runs);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// One figure of report.html: a title and the SVG document's text.
struct HtmlFigure {
  std::string title;
  std::string svg;
};

/// report.html: one self-contained page (no network, no scripts): scenario summary, the
/// certificate per controller, one table per index with controllers as rows and joints as
/// columns, the figures inline (SVG as data: URIs) and the definitions. Each number carries
/// data-path (its place in indices.json, e.g. "controllers.0.joints.1.e_f") and data-raw (the
/// exact value as indices.json writes it).
std::string html_report(const sim::Scenario& s, const std::vector<sim::RunResult>& runs,
                        const std::vector<HtmlFigure>& figures);

/// The SVG files among `files` (e.g. FigureResult::files), read in order. Throws
/// std::runtime_error naming a file that cannot be read.
std::vector<HtmlFigure> svg_figures(const std::vector<std::string>& files);

/// Writes text to path atomically (temp file + rename). Throws std::runtime_error naming the
/// path on failure; never leaves a half-written file at path.
void write_file_atomic(const std::string& path, const std::string& text);

/// As write_file_atomic, the bytes produced by produce(f) (which returns false on a failed
/// write). For large files that should not be held in memory as one string.
void write_file_atomic_with(const std::string& path, const std::function<bool(std::FILE*)>& produce);

/// Writes series_csv(run, u_unit) to f in pieces of about 1 MB (never the whole text in
/// memory); false when a write failed. Use with write_file_atomic_with.
bool write_series_csv_to(std::FILE* f, const sim::RunResult& run, std::string_view u_unit = "V");

/// Per-joint series column: "q_2[rad]", or "q_2(shoulder_lift)[rad]" when names[i] is set
/// (i 0-based; the header number is i + 1).
std::string joint_column_name(std::string_view base, std::size_t i, std::string_view unit,
                              const std::vector<std::string>& names);
/// The model joint name of every scenario joint ("" for analytic plants): the `names` above.
std::vector<std::string> joint_names(const sim::Scenario& s);

}  // namespace snarc::report
