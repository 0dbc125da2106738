// Reports of a parameter sweep: one row per cell and controller, as CSV, JSON and Markdown,
// and heat maps of one index over two swept axes (gnuplot, PNG + SVG).
#pragma once

#include <string>
#include <vector>

#include "snarc/report/report.hpp"
#include "snarc/sim/scenario.hpp"
#include "snarc/sim/sweep.hpp"

namespace snarc::report {

/// Names of the indices a sweep reports per joint: rms_e, rms_u, e_M, e_f, u_peak.
const std::vector<std::string>& sweep_index_names();

/// Header: cell, i_<k> per axis, the axis paths (values), controller, type, runs, diverged,
/// nonfinite, unbuildable, verdict_failed, at_limit, then <index>_j<J> (mean over the cell's runs) for every
/// joint and index; with draws > 1 also <index>_j<J>_p95 and <index>_j<J>_worst; note last.
std::string sweep_csv(const sim::Scenario& base, const sim::SweepResult& r);

/// {"scenario", "cells", "draws", "seed", "units", "axes": [{"path", "spec", "values"}],
///  "rows": [{"cell", "index": [...], "values": [...], "controller", "type", "runs", "diverged",
///  "nonfinite", "unbuildable", "verdict_failed", "runs_at_limit", "note", "joints": [{"rms_e": {mean, std,
///  median, p95, worst}, ...}]}]}.
std::string sweep_json(const sim::Scenario& base, const sim::SweepResult& r);

/// Markdown: heading, the axes, one row per cell and controller with the mean of each index.
std::string sweep_table(const sim::Scenario& base, const sim::SweepResult& r);

/// report.html: one self-contained page (as html_report): the base scenario, the axes, one
/// table per index with a row per cell and controller (means; p95 and worst with draws > 1),
/// the runs and failures per cell, the heat maps inline (SVG) and the definitions. Each number
/// carries data-path (its place in sweep.json) and data-raw (its exact value there).
std::string sweep_html(const sim::Scenario& base, const sim::SweepResult& r, const std::vector<HtmlFigure>& heatmaps);

/// A heat map request: axes by path, index as "<name>_j<J>" (e.g. "e_f_j1"; mean over draws).
struct HeatmapSpec {
  std::string x, y, index;
};

/// Parses "AXIS1,AXIS2,INDEX" against the result; throws std::invalid_argument naming what is
/// unknown. The default (empty text): the first two axes (or the only one against itself is
/// refused: needs two axes) and e_f_j1.
HeatmapSpec parse_heatmap(const std::string& text, const sim::SweepResult& r, std::size_t joints);

/// Draws heatmap_<controller>_<index>.png/.svg into dir per controller; other axes at their
/// first value. Never throws for a missing gnuplot (the message says so).
FigureResult sweep_heatmaps(const std::string& dir, const sim::Scenario& base, const sim::SweepResult& r,
                            const HeatmapSpec& h);

}  // namespace snarc::report
