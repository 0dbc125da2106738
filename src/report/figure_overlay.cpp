// The overlay: all controllers on common axes, |e_j|(t) on a log scale above u_j(t), one
// column per joint; every joint, in groups of at most four columns (small multiples).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "figure_parts.hpp"
#include "format.hpp"
#include "snarc/report/stdout_table.hpp"

namespace snarc::report::detail {

namespace {

inline constexpr std::size_t kMaxColumns = 4;  ///< joints side by side; more go to further rows

// Datablock name of run i, quantity q, joint j.
std::string block(std::size_t i, const char* q, std::size_t j) {
  return std::string("r").append(std::to_string(i)).append(q).append(std::to_string(j + 1));
}

// Top row: the envelope of |e_j| in mrad, log scale.
void panel_abs_e(FigureParts& f, const sim::Scenario& sc, const std::vector<const sim::RunResult*>& runs, std::size_t j) {
  f.body += "set title " + gp_quote("|e_" + std::to_string(j + 1) + "|, joint " + joint_label(sc, j) + " (log scale)") + "\n";
  f.body += "set xlabel 't (s)'\nset ylabel '|e| (mrad)'\nset logscale y\nset format y '%g'\nset key inside top right opaque box\n";
  std::string plot;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const sim::Series& s = runs[i]->series;
    if (j >= s.joints) continue;
    const std::string name = block(i, "e", j);
    append_datablock(f.data, name, decimate_envelope({&s.t, 1, 0}, {&s.e, s.joints, j}, 0, s.t.size(), kPanelPixels, true));
    plot += std::string(plot.empty() ? "plot " : ", ") + "$" + name + " using 1:($2 > 0 ? $2*1000 : 1/0) with lines lw 1 lc rgb '" +
            series_color(i) + "' dt " + line_dash(i) + " title " + gp_quote(runs[i]->controller);
  }
  f.body += (plot.empty() ? "plot 1/0 notitle" : plot) + "\nunset logscale y\nset format y '% h'\n";
}

// Bottom row: commanded u_j with the joint's limit.
void panel_u(FigureParts& f, const sim::Scenario& sc, const std::vector<const sim::RunResult*>& runs, std::size_t j) {
  const std::string unit = u_unit(sc);
  f.body += "set title " + gp_quote("u_" + std::to_string(j + 1) + ", joint " + joint_label(sc, j) + " (commanded)") + "\n";
  f.body += "set xlabel 't (s)'\nset ylabel " + gp_quote("u (" + unit + ")") + "\nset key inside top center horizontal opaque box\n";
  std::string plot;
  double lo = std::numeric_limits<double>::quiet_NaN(), hi = lo;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const sim::Series& s = runs[i]->series;
    if (j >= s.joints) continue;
    const std::string name = block(i, "u", j);
    const Curve c = decimate_envelope({&s.t, 1, 0}, {&s.u_cmd, s.joints, j}, 0, s.t.size(), kMaxPoints);
    append_datablock(f.data, name, c);
    y_extent(c, lo, hi);
    // Partly transparent (#AARRGGBB) so that overlapping controllers stay visible.
    plot += std::string(plot.empty() ? "plot " : ", ") + "$" + name + " using 1:2 with lines lw 1 lc rgb '#50" +
            std::string(series_color(i) + 1) + "' dt " + line_dash(i) + " title " + gp_quote(runs[i]->controller);
  }
  const double lim = u_limit(sc, j);
  if (!plot.empty() && std::isfinite(lim) && lim < 1e8) {
    const std::string l = shortest(lim);
    y_extent(Curve{{0.0, 0.0}, {-lim, lim}}, lo, hi);
    plot += ", " + l + " with lines dt 2 lw 1.5 lc rgb '#555555' title " + gp_quote("±u_max = " + readable(lim, 3) + " " + unit) +
            ", -" + l + " with lines dt 2 lw 1.5 lc rgb '#555555' notitle";
  }
  f.body += yrange_with_key_room(lo, hi) + (plot.empty() ? "plot 1/0 notitle" : plot) + "\nset autoscale y\n";
}

}  // namespace

// Groups of up to kMaxColumns joints; per group a row of |e_j| above a row of u_j.
FigureParts overlay_figure(const sim::Scenario& sc, const std::vector<const sim::RunResult*>& runs) {
  FigureParts f;
  std::size_t joints = 1;
  for (const sim::RunResult* r : runs) joints = std::max(joints, r->series.joints);
  const std::size_t columns = std::min(joints, kMaxColumns);
  const std::size_t groups = (joints + kMaxColumns - 1) / kMaxColumns;
  f.width = static_cast<int>(std::max<std::size_t>(2, columns)) * 700;
  f.height = static_cast<int>(groups) * 900;
  f.body = "reset\nset grid\nset multiplot layout " + std::to_string(2 * groups) + "," + std::to_string(columns) +
           " rowsfirst title " + gp_quote("Comparison of the controllers  -  scenario " + sc.name) + " font ',13'\n";
  for (std::size_t g = 0; g < groups; ++g) {
    const std::size_t first = g * kMaxColumns, last = std::min(joints, first + kMaxColumns);
    for (std::size_t j = first; j < last; ++j) panel_abs_e(f, sc, runs, j);
    for (std::size_t j = last; j < first + columns; ++j) f.body += "set multiplot next\n";
    for (std::size_t j = first; j < last; ++j) panel_u(f, sc, runs, j);
    for (std::size_t j = last; j < first + columns; ++j) f.body += "set multiplot next\n";
  }
  f.body += "unset multiplot\n";
  return f;
}

}  // namespace snarc::report::detail
