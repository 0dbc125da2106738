// report.html: one self-contained page (no network, no scripts) with the scenario summary,
// the certificate per controller, the indices per joint, the figures inline and the
// definitions of every index. Each number carries its exact value and its place in
// indices.json (data-path), so a test can check the page against that file.
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "format.hpp"
#include "html_page.hpp"
#include "snarc/report/report.hpp"

namespace snarc::report {

namespace {

// The shared pieces of the report pages (html_page.hpp).
using html::esc;
using html::IndexDef;
using html::joint_label;
using html::kJointIndices;
using html::num_cell;

// Accessor of a joint index by its key (the keys of html::kJointIndices).
double joint_value(const sim::JointIndices& j, std::string_view key) {
  if (key == "rms_e") return j.rms_e;
  if (key == "rms_u") return j.rms_u;
  if (key == "e_M") return j.e_M;
  if (key == "e_f") return j.e_f;
  if (key == "u_peak") return j.u_peak_cmd;
  if (key == "u_peak_applied") return j.u_peak_applied;
  if (key == "frac_at_limit") return j.frac_at_limit;
  return j.tv_per_s;
}

// Per controller: certificate, bound against the limit per joint, safety counters, completion.
std::string certificate_section(const sim::Scenario& s, const std::vector<sim::RunResult>& runs) {
  std::ostringstream o;
  const std::string u = detail::u_unit(s);
  o << "<h2 id=\"certificate\">Controllers and certificates</h2>\n<table>\n<tr><th>controller</th><th>type</th>"
       "<th><a href=\"#def-certified\">certified</a></th>";
  for (std::size_t j = 0; j < s.joints(); ++j)
    o << "<th>bound / limit, " << esc(joint_label(s, j)) << " (" << esc(u) << ")</th>";
  o << "<th><a href=\"#def-clamp_count\">clamped</a></th><th><a href=\"#def-rejected_samples\">rejected</a></th>"
       "<th>t_end (s)</th><th>completed</th></tr>\n";
  for (std::size_t c = 0; c < runs.size(); ++c) {
    const sim::RunResult& r = runs[c];
    const std::string base = "controllers." + std::to_string(c) + ".";
    o << "<tr><td>" << esc(r.controller) << "</td><td>" << esc(r.type) << "</td>";
    if (r.type != "snarc")
      o << "<td>–</td>";
    else
      o << "<td class=\"" << (r.certified ? "good" : "bad") << "\" data-path=\"" << base << "certified\" data-raw=\""
        << (r.certified ? "true" : "false") << "\">" << (r.certified ? "yes" : "no") << "</td>";
    for (std::size_t j = 0; j < s.joints(); ++j) {
      if (j < r.certified_bound.size()) {
        const double b = r.certified_bound[j];
        o << "<td class=\"n\" data-path=\"" << base << "certified_bound." << j << "\" data-raw=\"" << detail::json_number(b)
          << "\">" << esc(detail::readable(b)) << " / " << esc(detail::readable(detail::u_limit(s, j))) << "</td>";
      } else {
        o << "<td>–</td>";
      }
    }
    o << "<td class=\"n\" data-path=\"" << base << "clamp_count\" data-raw=\"" << r.clamp_count << "\">" << r.clamp_count
      << "</td><td class=\"n\" data-path=\"" << base << "rejected_samples\" data-raw=\"" << r.rejected_samples << "\">"
      << r.rejected_samples << "</td>" << num_cell(r.t_end, 1.0, base + "t_end") << "<td class=\""
      << (r.completed ? "good\">yes" : "bad\">no: " + esc(r.error)) << "</td></tr>\n";
  }
  o << "</table>\n";
  return o.str();
}

// One table per index: controllers as rows, joints as columns (readable for any N).
std::string indices_section(const sim::Scenario& s, const std::vector<sim::RunResult>& runs) {
  std::ostringstream o;
  const std::string u = detail::u_unit(s);
  o << "<h2 id=\"indices\">Indices per joint</h2>\n<p>Table I of the paper gives rms(e), rms(u), e_M and e_f; "
       "the others are added here. Click a heading for its definition.</p>\n<div class=\"grid\">\n";
  for (const IndexDef& d : kJointIndices) {
    const std::string unit = std::string_view(d.unit) == "u" ? u : std::string_view(d.unit) == "u/s" ? u + "/s" : d.unit;
    o << "<div><h3 id=\"idx-" << d.key << "\"><a href=\"#def-" << d.key << "\">" << esc(d.label) << "</a> (" << esc(unit)
      << ")</h3>\n<table>\n<tr><th>controller</th>";
    for (std::size_t j = 0; j < s.joints(); ++j) o << "<th>" << esc(joint_label(s, j)) << "</th>";
    o << "</tr>\n";
    for (std::size_t c = 0; c < runs.size(); ++c) {
      o << "<tr><td>" << esc(runs[c].controller) << "</td>";
      for (std::size_t j = 0; j < runs[c].joints.size(); ++j)
        o << num_cell(joint_value(runs[c].joints[j], d.key), d.scale,
                      "controllers." + std::to_string(c) + ".joints." + std::to_string(j) + "." + d.key);
      o << "</tr>\n";
    }
    o << "</table></div>\n";
  }
  o << "</div>\n";
  // Task-space errors of the planar arms.
  bool any_task = false;
  for (const auto& r : runs) any_task = any_task || r.has_task;
  if (any_task) {
    o << "<h3 id=\"idx-task\"><a href=\"#def-task\">task-space error</a> (mm)</h3>\n<table>\n<tr><th>controller</th>"
         "<th>rms</th><th>max</th><th>final max</th></tr>\n";
    for (std::size_t c = 0; c < runs.size(); ++c) {
      if (!runs[c].has_task) continue;
      const std::string base = "controllers." + std::to_string(c) + ".task.";
      o << "<tr><td>" << esc(runs[c].controller) << "</td>" << num_cell(runs[c].task_rms_mm, 1.0, base + "rms_mm")
        << num_cell(runs[c].task_max_mm, 1.0, base + "max_mm") << num_cell(runs[c].task_final_max_mm, 1.0, base + "final_max_mm")
        << "</tr>\n";
    }
    o << "</table>\n";
  }
  return o.str();
}

// The figures, each as an SVG data URI (self-contained, no id clashes between figures).
std::string figures_section(const std::vector<HtmlFigure>& figures) {
  if (figures.empty()) return "<h2 id=\"figures\">Figures</h2>\n<p>No figures (see the run's messages).</p>\n";
  std::ostringstream o;
  o << "<h2 id=\"figures\">Figures</h2>\n";
  for (const HtmlFigure& f : figures) o << html::figure_tag(f);
  return o.str();
}

// What each value means (the same text as docs/outputs.md, which has the full description).
std::string definitions_section(const sim::Scenario& s) {
  std::ostringstream o;
  o << "<h2 id=\"definitions\">Definitions</h2>\n<p>As in snarc's docs/outputs.md (indices.json). Errors are "
       "shown in mrad here and stored in rad; u in "
    << esc(detail::u_unit(s)) << ".</p>\n<dl>\n";
  for (const IndexDef& d : kJointIndices) o << "<dt id=\"def-" << d.key << "\">" << esc(d.label) << "</dt><dd>" << esc(d.meaning) << "</dd>\n";
  o << "<dt id=\"def-task\">task-space error</dt><dd>Euclidean end-effector error |p - p_d| in the plane (planar "
       "2-link arms): rms and max over the run, max over the final window</dd>\n"
       "<dt id=\"def-certified\">certified</dt><dd>the torque-bound certificate: M + w_bar sup||sigma|| + alpha_bar is "
       "within the actuator limit on every joint, so the controller cannot command more than the limit</dd>\n"
       "<dt id=\"def-clamp_count\">clamped</dt><dd>outputs the controller's safety net had to clamp</dd>\n"
       "<dt id=\"def-rejected_samples\">rejected</dt><dd>measurement samples the controller rejected (non-finite or "
       "implausible)</dd>\n</dl>\n";
  return o.str();
}

}  // namespace

// The page: header, scenario, certificates, indices, figures, definitions.
std::string html_report(const sim::Scenario& s, const std::vector<sim::RunResult>& runs,
                        const std::vector<HtmlFigure>& figures) {
  std::string out = html::page_head("snarc: " + s.name);
  out += "<p><a href=\"#scenario\">scenario</a> · <a href=\"#certificate\">certificates</a> · <a href=\"#indices\">indices</a>"
         " · <a href=\"#figures\">figures</a> · <a href=\"#definitions\">definitions</a></p>\n";
  out += html::scenario_section(s);
  out += certificate_section(s, runs);
  out += indices_section(s, runs);
  out += figures_section(figures);
  out += definitions_section(s);
  out += html::page_end();
  return out;
}

// Reads the SVG files among `files` (as make_figures lists them), in order.
std::vector<HtmlFigure> svg_figures(const std::vector<std::string>& files) {
  std::vector<HtmlFigure> out;
  for (const std::string& f : files) {
    if (f.size() < 4 || f.compare(f.size() - 4, 4, ".svg") != 0) continue;
    std::ifstream in(f, std::ios::binary);
    if (!in) throw std::runtime_error("report.html: cannot read the figure '" + f + "'");
    std::ostringstream text;
    text << in.rdbuf();
    if (!in.good() && !in.eof()) throw std::runtime_error("report.html: cannot read the figure '" + f + "'");
    const std::size_t slash = f.find_last_of('/');
    out.push_back({f.substr(slash == std::string::npos ? 0 : slash + 1), text.str()});
  }
  return out;
}

}  // namespace snarc::report
