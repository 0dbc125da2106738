// report.html of a Monte Carlo output: the scenario, the study (runs, seed, uncertainty), one
// table per index with the statistics over the runs per controller and joint, the counters
// per controller, the definitions. Every number carries its place in montecarlo.json.
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "format.hpp"
#include "html_page.hpp"
#include "snarc/report/montecarlo_report.hpp"

namespace snarc::report {

namespace {

// The shared pieces of the report pages (html_page.hpp).
using namespace html;

// Runs, seed, quantile method and the uncertainty ranges the runs were drawn from.
std::string study_section(const sim::Scenario& s, const sim::MonteCarloResult& r, std::uint64_t seed) {
  std::ostringstream o;
  const sim::UncertaintySpec& u = s.uncertainty;
  o << "<h2 id=\"study\">Study</h2>\n<table>\n<tr>" << th_link("runs", "runs") << count_cell(r.runs, "runs")
    << "</tr>\n<tr><th>seed</th>" << count_cell(seed, "seed") << "</tr>\n<tr>" << th_link("p95", "quantiles") << "<td>"
    << (r.exact_quantiles ? "exact" : "sketch (within 0.5 %)") << "</td></tr>\n<tr><th>final window T_L (s)</th>"
    << num_cell(s.final_window, 1.0, "final_window_s") << "</tr>\n";
  const std::pair<const char*, double> ranges[] = {{"mass", u.mass},       {"friction", u.friction},
                                                   {"damping", u.damping}, {"motor", u.motor},
                                                   {"initial_q", u.initial_q}, {"disturbance", u.disturbance}};
  for (const auto& [name, v] : ranges) {
    const std::string path = std::string("uncertainty.") + name;
    o << "<tr>" << th_link("uncertainty", path) << num_cell(v, 1.0, path) << "</tr>\n";
  }
  o << "<tr>" << th_link("uncertainty", "uncertainty.reseed_disturbance")
    << "<td data-path=\"uncertainty.reseed_disturbance\" data-raw=\"" << (u.reseed_disturbance ? "true" : "false")
    << "\">" << (u.reseed_disturbance ? "yes" : "no") << "</td></tr>\n</table>\n";
  return o.str();
}

// One table per index: rows controller x joint, columns the statistics over the runs.
std::string statistics_section(const sim::Scenario& s, const sim::MonteCarloResult& r) {
  std::ostringstream o;
  const std::string u = detail::u_unit(s);
  o << "<h2 id=\"statistics\">Statistics over the runs</h2>\n<p>Per controller and joint; click a heading for its "
       "definition.</p>\n";
  for (const html::StudyIndex& idx : html::kStudyIndices) {
    const html::IndexDef& d = html::index_def(idx.key);
    o << index_heading(d, u) << "<table>\n<tr><th>controller</th><th>joint</th>";
    for (const html::StatColumn& c : html::kStatColumns) o << th_link(c.key, c.key);
    o << "</tr>\n";
    for (std::size_t c = 0; c < r.controllers.size(); ++c)
      for (std::size_t j = 0; j < r.controllers[c].joints.size(); ++j) {
        const sim::Stat& st = r.controllers[c].joints[j].*idx.stat;
        const std::string base = "controllers." + std::to_string(c) + ".joints." + std::to_string(j) + "." + d.key + ".";
        o << "<tr><td>" << esc(r.controllers[c].name) << "</td><td>" << esc(html::joint_label(s, j)) << "</td>";
        for (const html::StatColumn& col : html::kStatColumns) o << num_cell(st.*col.value, d.scale, base + col.key);
        o << "</tr>\n";
      }
    o << "</table>\n";
  }
  return o.str();
}

// Per controller: type, runs and how many ran into the limit, diverged or failed otherwise.
std::string counters_section(const sim::MonteCarloResult& r) {
  std::ostringstream o;
  o << "<h2 id=\"counters\">Runs per controller</h2>\n<table>\n<tr><th>controller</th><th>type</th>" << counter_heads()
    << "</tr>\n";
  for (std::size_t c = 0; c < r.controllers.size(); ++c) {
    const sim::ControllerStats& cs = r.controllers[c];
    const std::string base = "controllers." + std::to_string(c) + ".";
    o << "<tr><td>" << esc(cs.name) << "</td><td>" << esc(c < r.types.size() ? r.types[c] : std::string()) << "</td>"
      << counter_cells(cs, base) << "</tr>\n";
  }
  o << "</table>\n";
  return o.str();
}

}  // namespace

// The page: header, scenario, study, statistics, counters, definitions.
std::string montecarlo_html(const sim::Scenario& s, const sim::MonteCarloResult& r, std::uint64_t seed) {
  std::string out = html::page_head("snarc montecarlo: " + s.name);
  out += "<p><a href=\"#scenario\">scenario</a> · <a href=\"#study\">study</a> · <a href=\"#statistics\">statistics</a>"
         " · <a href=\"#counters\">runs per controller</a> · <a href=\"#definitions\">definitions</a></p>\n";
  out += html::scenario_section(s);
  out += study_section(s, r, seed);
  out += statistics_section(s, r);
  out += counters_section(r);
  std::vector<html::Definition> defs = html::study_definitions();
  defs.push_back({"uncertainty", "uncertainty",
                  "the spread each draw is taken within: a fraction of the nominal value (mass, friction, damping, "
                  "motor, disturbance) or an absolute offset (initial_q, rad); reseed_disturbance: new disturbance "
                  "and noise seeds per run (docs/scenarios.md)"});
  out += html::definitions_section("As in snarc's docs/outputs.md (Monte Carlo, montecarlo.json). Errors are shown in "
                                   "mrad here and stored in rad; u in " + detail::u_unit(s) + ".",
                                   defs);
  out += html::page_end();
  return out;
}

}  // namespace snarc::report
