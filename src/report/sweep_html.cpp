// report.html of a sweep output: the base scenario, the axes, one table per index with a row
// per cell and controller (means over the cell's runs; p95 and worst with draws), the runs and
// failures per cell, the heat maps inline, the definitions. Numbers carry their place in
// sweep.json.
#include <sstream>
#include <string>

#include "format.hpp"
#include "html_page.hpp"
#include "snarc/report/sweep_report.hpp"

namespace snarc::report {

namespace {

// The shared pieces of the report pages (html_page.hpp).
using namespace html;

// Cells, draws, seed and the axes with their values.
std::string axes_section(const sim::SweepResult& r) {
  std::ostringstream o;
  std::size_t cells = 1;
  for (const auto& a : r.axes) cells *= a.values.size();
  o << "<h2 id=\"study\">Sweep</h2>\n<table>\n<tr>" << th_link("cell", "cells") << count_cell(cells, "cells")
    << "</tr>\n<tr>" << th_link("draws", "draws per cell") << count_cell(r.draws, "draws") << "</tr>\n<tr><th>seed</th>"
    << count_cell(r.seed, "seed") << "</tr>\n<tr>" << th_link("p95", "quantiles") << "<td>"
    << (r.exact_quantiles ? "exact" : "sketch (within 0.5 %)") << "</td></tr>\n</table>\n";
  o << "<table>\n<tr>" << th_link("axis", "axis") << "<th>spec</th><th>values</th></tr>\n";
  for (std::size_t a = 0; a < r.axes.size(); ++a) {
    const sim::SweepAxis& ax = r.axes[a];
    o << "<tr><td>" << esc(ax.path) << "</td><td>" << esc(ax.spec) << "</td><td>";
    for (std::size_t i = 0; i < ax.values.size(); ++i)
      o << (i ? ", " : "") << "<span data-path=\"axes." << a << ".values." << i << "\" data-raw=\""
        << detail::json_number(ax.values[i]) << "\">" << esc(ax.named() ? ax.labels[i] : detail::readable(ax.values[i]))
        << "</span>";
    o << "</td></tr>\n";
  }
  o << "</table>\n";
  return o.str();
}

// The head cells naming the axes and the controller, and a row's cells for them.
std::string axes_head(const sim::SweepResult& r) {
  std::string h;
  for (const auto& a : r.axes) h += "<th>" + esc(a.path) + "</th>";
  return h + "<th>controller</th>";
}
std::string axes_cells(const sim::SweepResult& r, std::size_t k) {
  const sim::SweepRow& row = r.rows[k];
  std::string c;
  for (std::size_t a = 0; a < r.axes.size(); ++a) {
    const sim::SweepAxis& ax = r.axes[a];
    const std::size_t i = row.index[a];
    c += "<td class=\"n\" data-path=\"rows." + std::to_string(k) + ".values." + std::to_string(a) + "\" data-raw=\"" +
         detail::json_number(ax.values[i]) + "\">" + esc(ax.named() ? ax.labels[i] : detail::readable(ax.values[i])) +
         "</td>";
  }
  return c + "<td>" + esc(row.stats.name) + "</td>";
}

// One table per index: a row per cell and controller, per joint the mean (p95, worst with draws).
std::string cells_section(const sim::Scenario& base, const sim::SweepResult& r) {
  std::ostringstream o;
  const std::string u = detail::u_unit(base);
  const std::size_t nj = r.rows.empty() ? 0 : r.rows.front().stats.joints.size();
  const bool spread = r.draws > 1;
  o << "<h2 id=\"cells\">Cells</h2>\n<p>" << (r.draws == 0 ? "The nominal scenario once per cell." : "Over the cell's draws.")
    << " Click a heading for its definition.</p>\n";
  for (const html::StudyIndex& idx : html::kStudyIndices) {
    const html::IndexDef& d = html::index_def(idx.key);
    o << index_heading(d, u) << "<div style=\"overflow-x:auto\"><table>\n<tr>" << axes_head(r);
    for (std::size_t j = 0; j < nj; ++j) {
      const std::string jl = html::joint_label(base, j);
      o << th_link("mean", jl + (spread ? ", mean" : ""));
      if (spread) o << th_link("p95", jl + ", p95") << th_link("worst", jl + ", worst");
    }
    o << "</tr>\n";
    for (std::size_t k = 0; k < r.rows.size(); ++k) {
      o << "<tr>" << axes_cells(r, k);
      for (std::size_t j = 0; j < r.rows[k].stats.joints.size(); ++j) {
        const sim::Stat& st = r.rows[k].stats.joints[j].*idx.stat;
        const std::string p = "rows." + std::to_string(k) + ".joints." + std::to_string(j) + "." + d.key + ".";
        o << num_cell(st.mean, d.scale, p + "mean");
        if (spread) o << num_cell(st.p95, d.scale, p + "p95") << num_cell(st.worst, d.scale, p + "worst");
      }
      o << "</tr>\n";
    }
    o << "</table></div>\n";
  }
  return o.str();
}

// Per cell and controller: runs, the limit and the failures, and why a cell could not be built.
std::string runs_section(const sim::SweepResult& r) {
  std::ostringstream o;
  o << "<h2 id=\"runs\">Runs per cell</h2>\n<div style=\"overflow-x:auto\"><table>\n<tr>" << axes_head(r)
    << "<th>type</th>" << counter_heads() << th_link("note", "note") << "</tr>\n";
  for (std::size_t k = 0; k < r.rows.size(); ++k) {
    const sim::SweepRow& row = r.rows[k];
    const std::string p = "rows." + std::to_string(k) + ".";
    o << "<tr>" << axes_cells(r, k) << "<td>"
      << esc(row.controller < r.types.size() ? r.types[row.controller] : std::string()) << "</td>"
      << counter_cells(row.stats, p) << "<td" << (row.note.empty() ? "" : " class=\"bad\"") << ">" << esc(row.note) << "</td></tr>\n";
  }
  o << "</table></div>\n";
  return o.str();
}

}  // namespace

// The page: header, scenario, axes, cells, runs, heat maps, definitions.
std::string sweep_html(const sim::Scenario& base, const sim::SweepResult& r, const std::vector<HtmlFigure>& heatmaps) {
  std::string out = html::page_head("snarc sweep: " + base.name);
  out += "<p><a href=\"#scenario\">base scenario</a> · <a href=\"#study\">axes</a> · <a href=\"#cells\">cells</a>"
         " · <a href=\"#runs\">runs per cell</a> · <a href=\"#figures\">heat maps</a> · <a href=\"#definitions\">"
         "definitions</a></p>\n";
  out += html::scenario_section(base);
  out += axes_section(r);
  out += cells_section(base, r);
  out += runs_section(r);
  out += "<h2 id=\"figures\">Heat maps</h2>\n";
  if (heatmaps.empty()) out += "<p>No heat map (one needs two swept axes and gnuplot; see the sweep's messages).</p>\n";
  for (const HtmlFigure& f : heatmaps) out += html::figure_tag(f);
  std::vector<html::Definition> defs = html::study_definitions();
  defs.push_back({"axis", "axis", "a swept --set path and its values (a grid PATH=SPEC, or a study file's named cells)"});
  defs.push_back({"cell", "cell", "one combination of the axes' values; cells are row-major over the axes (the last "
                                  "axis varies fastest)"});
  defs.push_back({"draws", "draws", "Monte Carlo draws of the uncertainty per cell; 0: the nominal scenario once"});
  defs.push_back({"note", "note", "why the cell's scenario could not be built (empty when it could)"});
  out += html::definitions_section("As in snarc's docs/outputs.md (Sweep, sweep.json). Errors are shown in mrad here "
                                   "and stored in rad; u in " + detail::u_unit(base) + ".",
                                   defs);
  out += html::page_end();
  return out;
}

}  // namespace snarc::report
