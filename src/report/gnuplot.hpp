// Running gnuplot and feeding it data (internal to snarc::report): locating the program on
// PATH, quoting, decimated inline datablocks, running a script and collecting its outputs.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace snarc::report::detail {

/// Full path of an executable found on PATH, or "" when there is none.
std::string find_on_path(std::string_view program);

/// A gnuplot single-quoted string literal ('' stands for ').
std::string gp_quote(std::string_view s);

/// A read-only view of one column of a row-major series: value k is (*v)[k * stride + index].
struct ColumnView {
  const std::vector<double>* v = nullptr;
  std::size_t stride = 1;
  std::size_t index = 0;
  double at(std::size_t k) const;  ///< NaN when out of range
};

/// Points of one curve, ready for a datablock.
struct Curve {
  std::vector<double> x, y;
};

/// Samples k0..k1-1 of (x, y), every m-th so that at most max_points remain (paths).
/// Non-finite points are dropped.
Curve decimate_stride(const ColumnView& x, const ColumnView& y, std::size_t k0, std::size_t k1,
                      std::size_t max_points);

/// Samples k0..k1-1 of y(t) in max_points / 2 buckets of equal time span (a pixel column each
/// when max_points is twice the panel's width in pixels): the minimum and the maximum of each
/// bucket, in time order, so that peaks and chattering survive decimation (at most max_points
/// remain; all samples when there are no more). With abs_max, |y| is used and only each of
/// max_points buckets keeps its maximum (log-scale envelopes).
Curve decimate_envelope(const ColumnView& t, const ColumnView& y, std::size_t k0, std::size_t k1,
                        std::size_t max_points, bool abs_max = false);

/// A rectangle of the plane: what a magnified panel shows.
struct Box {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool contains(double x, double y) const;
};

/// Samples k0..k1-1 of (x, y) that a panel showing only `box` draws: those inside it and their
/// neighbours (so that lines reach the border), every m-th of them so that about max_points
/// remain (each stretch keeps its first and last sample); a NaN point between two stretches
/// (a blank line in the datablock) breaks the line.
Curve decimate_in_box(const ColumnView& x, const ColumnView& y, std::size_t k0, std::size_t k1, const Box& box,
                      std::size_t max_points);

/// Smallest and largest y of the curves (NaN when they are empty).
void y_extent(const Curve& c, double& lo, double& hi);

/// "set yrange" over [lo, hi] with room above for a one-line key inside the graph.
std::string yrange_with_key_room(double lo, double hi);

/// Appends "$name << EOD ... EOD" holding the curve's points (a NaN x: a blank line, a break).
void append_datablock(std::string& script, std::string_view name, const Curve& c);

/// A figure before the terminal is chosen: datablocks, plotting commands, size in pixels.
struct FigureParts {
  std::string data, body;
  int width = 1400, height = 1000;
};

/// The script that draws the body twice: as PNG (pngcairo, or png when cairo is missing)
/// into png_path and as SVG into svg_path.
std::string two_terminal_script(const FigureParts& parts, bool cairo, const std::string& png_path,
                                const std::string& svg_path);

/// Line colours: one per joint, one per controller (cycled).
const char* joint_color(std::size_t j);
const char* series_color(std::size_t i);
/// gnuplot dash type of curve i ("1" solid ... custom patterns); with joint_color / series_color
/// the first 8 curves differ in both colour and dash.
const char* line_dash(std::size_t i);

/// First sample of the final window t >= t_last - window (the last 10 % when window <= 0).
std::size_t final_window_start(const std::vector<double>& t, double window);

/// One figure: the script, and the files it writes (gnuplot writes to the temporaries, which
/// are renamed to the final names when it succeeded).
struct FigureJob {
  std::string script;
  std::vector<std::string> final_paths, tmp_paths;
};

/// Runs gnuplot on the job's script (a temporary file in dir). Returns "" on success, else a
/// message with the end of gnuplot's output. Temporaries are removed either way.
std::string run_gnuplot(const std::string& gnuplot, const std::string& dir, const FigureJob& job);

/// Does this gnuplot have the cairo PNG terminal? (Else the libgd "png" one is used.) Probes
/// with an 8x8 image in dir, removed afterwards.
bool has_pngcairo(const std::string& gnuplot, const std::string& dir);

}  // namespace snarc::report::detail
