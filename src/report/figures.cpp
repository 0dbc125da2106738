// make_figures: one figure per controller and the overlay, drawn by gnuplot when it is on
// PATH (skipped with a message otherwise). Each figure is written as PNG and SVG.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <system_error>

#include "figure_parts.hpp"
#include "figure_terms.hpp"
#include "format.hpp"
#include "gnuplot.hpp"
#include "snarc/report/report.hpp"

namespace snarc::report {

namespace {

namespace fs = std::filesystem;

// Does this gnuplot have the cairo PNG terminal? (Else the libgd "png" one is used.)
bool has_pngcairo(const std::string& gnuplot, const std::string& dir) {
  const std::string probe = (fs::path(dir) / (".snarc_gnuplot_probe." + std::to_string(::getpid()))).string();
  detail::FigureJob job;
  job.script = "set terminal pngcairo size 8,8\nset output '" + probe + ".png'\nplot 0 notitle\nunset output\n";
  job.final_paths = {probe + ".png"};
  job.tmp_paths = {probe + ".png"};
  const bool ok = detail::run_gnuplot(gnuplot, dir, job).empty();
  std::error_code ec;
  fs::remove(probe + ".png", ec);
  return ok;
}

// Draw one figure into <dir>/<stem>.png and .svg; appends the files or the failure.
void draw(const std::string& gnuplot, bool cairo, const std::string& dir, const std::string& stem,
          const detail::FigureParts& parts, FigureResult& result) {
  detail::FigureJob job;
  const std::string suffix = ".tmp." + std::to_string(::getpid());
  for (const char* ext : {".png", ".svg"}) {
    job.final_paths.push_back((fs::path(dir) / (stem + ext)).string());
    job.tmp_paths.push_back(job.final_paths.back() + suffix);
  }
  job.script = detail::two_terminal_script(parts, cairo, job.tmp_paths[0], job.tmp_paths[1]);
  const std::string err = detail::run_gnuplot(gnuplot, dir, job);
  if (!err.empty()) {
    result.made = false;
    result.failed = true;
    const std::string killed = "gnuplot was killed by signal ";
    if (err.rfind(killed, 0) == 0) result.signal = std::atoi(err.c_str() + killed.size());
    result.message += (result.message.empty() ? "" : "; ") + stem + ": " + err;
    return;
  }
  result.files.insert(result.files.end(), job.final_paths.begin(), job.final_paths.end());
}

}  // namespace

// Check the tool and the folder, then draw every run with data and the overlay.
FigureResult make_figures(const std::string& dir, const sim::Scenario& s, const std::vector<sim::RunResult>& runs) {
  FigureResult result;
  const std::string gnuplot = detail::find_on_path("gnuplot");
  if (gnuplot.empty()) {
    result.message = "figures skipped: gnuplot not found (install gnuplot-nox)";
    return result;
  }
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    result.message = "figures skipped: output folder '" + dir + "' does not exist";
    return result;
  }
  const bool cairo = has_pngcairo(gnuplot, dir);
  result.made = true;
  std::vector<const sim::RunResult*> drawable;
  std::set<std::string> stems;
  for (const sim::RunResult& r : runs) {
    if (r.series.t.size() < 2 || r.series.joints == 0) {
      result.message += (result.message.empty() ? "" : "; ") + r.controller + ": no series, no figure";
      continue;
    }
    // Unique file names even when sanitised names collide.
    std::string stem = "fig_" + detail::file_safe(r.controller);
    for (int k = 2; stems.count(stem) > 0; ++k) stem = "fig_" + detail::file_safe(r.controller) + "_" + std::to_string(k);
    stems.insert(stem);
    drawable.push_back(&r);
    draw(gnuplot, cairo, dir, stem, detail::run_figure(s, r), result);
  }
  if (drawable.empty()) {
    result.made = false;
    result.message += (result.message.empty() ? "" : "; ") + std::string("no run has a series to plot");
    return result;
  }
  draw(gnuplot, cairo, dir, "overlay", detail::overlay_figure(s, drawable), result);
  // The terms of (10), when a controller has them (docs/outputs.md).
  if (const auto with_terms = detail::runs_with_terms(runs); !with_terms.empty())
    draw(gnuplot, cairo, dir, "terms", detail::terms_figure(s, with_terms), result);
  if (result.made && result.message.empty())
    result.message = "wrote " + std::to_string(result.files.size()) + " figure files" + (cairo ? "" : " (png terminal, no cairo)");
  return result;
}

}  // namespace snarc::report
