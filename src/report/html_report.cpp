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
#include "snarc/report/report.hpp"

namespace snarc::report {

namespace {

// Text safe inside HTML elements and attribute values.
std::string esc(std::string_view t) {
  std::string out;
  out.reserve(t.size());
  for (const char c : t) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out.push_back(c);
    }
  }
  return out;
}

// An SVG as the body of a data: URI inside a double-quoted attribute: percent-encoded where
// the URL or the attribute needs it (% # " & < > and the ':' of URLs, so the page names no
// address), line breaks as spaces (the same to XML), everything else as it is; about the size
// of the SVG itself, where base64 would be 4/3 of it.
std::string svg_data_uri(std::string_view svg) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out = "data:image/svg+xml,";
  out.reserve(out.size() + svg.size() + svg.size() / 16);
  for (const char ch : svg) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n' || c == '\r' || c == '\t') {
      out.push_back(' ');
    } else if (c < 0x20 || c >= 0x7F || c == '%' || c == '#' || c == '"' || c == '&' || c == '<' || c == '>' || c == ':') {
      out.push_back('%');
      out.push_back(kHex[c >> 4]);
      out.push_back(kHex[c & 15u]);
    } else {
      out.push_back(ch);
    }
  }
  return out;
}

// One index of the per-joint tables: its key in indices.json, label, unit and definition.
struct IndexDef {
  const char* key;      ///< member of a joint object in indices.json
  const char* label;    ///< column heading
  double scale;         ///< display = value * scale
  const char* unit;     ///< display unit ("u" = the command's unit)
  const char* meaning;  ///< one-line definition (docs/outputs.md says the same)
};

constexpr IndexDef kJointIndices[] = {
    {"rms_e", "rms(e)", 1e3, "mrad", "root mean square of the tracking error e_j = q_j - q_d,j over the run"},
    {"rms_u", "rms(u)", 1.0, "u", "root mean square of the commanded control u_j over the run"},
    {"e_M", "e_M", 1e3, "mrad", "largest |e_j| over the run (includes the initial offset)"},
    {"e_f", "e_f", 1e3, "mrad", "largest |e_j| over the final window T_L"},
    {"u_peak", "u_peak", 1.0, "u", "largest |u_j| commanded"},
    {"u_peak_applied", "u_peak applied", 1.0, "u", "largest |u_j| applied, after the clamp and PWM"},
    {"frac_at_limit", "at limit", 100.0, "%", "share of samples with |u_j applied| at the actuator limit"},
    {"tv_per_s", "TV(u)/s", 1.0, "u/s", "total variation of u_cmd,j per second (smoothness)"},
};

// Accessor of a joint index by its key (kept next to the table above).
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

// A number cell: readable text, exact value and its JSON path as attributes.
std::string num_cell(double v, double scale, const std::string& path) {
  return "<td class=\"n\" data-path=\"" + esc(path) + "\" data-raw=\"" + detail::json_number(v) + "\">" +
         esc(detail::readable(v * scale)) + "</td>";
}

// The joint's display name: the model's joint name when there is one, else "joint j".
std::string joint_label(const sim::Scenario& s, std::size_t j) {
  std::string name = "joint " + std::to_string(j + 1);
  if (j < s.plant.joints.size() && !s.plant.joints[j].mujoco_joint.empty())
    name += " (" + s.plant.joints[j].mujoco_joint + ")";
  return name;
}

const char* kStyle =
    "body{font-family:system-ui,sans-serif;margin:1.5em auto;max-width:1200px;padding:0 1em;color:#222}"
    "table{border-collapse:collapse;margin:.5em 0 1.5em}th,td{border:1px solid #ccc;padding:.25em .5em}"
    "th{background:#f3f3f3;text-align:left}td.n{text-align:right;font-variant-numeric:tabular-nums}"
    "td.bad{background:#fde2e2}td.good{background:#e4f5e4}h2{border-bottom:1px solid #ddd;margin-top:1.5em}"
    "figure{margin:1em 0}figure img{max-width:100%;border:1px solid #eee}figcaption{color:#555}"
    "dt{font-weight:bold;margin-top:.4em}a{color:#0645ad}.grid{display:flex;flex-wrap:wrap;gap:0 2em}";

// Scenario facts a reader needs to interpret the numbers.
std::string summary_section(const sim::Scenario& s) {
  std::ostringstream o;
  const char* plant = s.plant.kind == sim::PlantKind::Scara2      ? "analytic SCARA (2-link, horizontal)"
                      : s.plant.kind == sim::PlantKind::Vertical2 ? "analytic 2-link (vertical)"
                                                                  : "MuJoCo model";
  o << "<h2 id=\"scenario\">Scenario</h2>\n<table>\n";
  o << "<tr><th>name</th><td>" << esc(s.name) << "</td></tr>\n";
  if (!s.source.empty()) o << "<tr><th>file</th><td>" << esc(s.source) << "</td></tr>\n";
  o << "<tr><th>plant</th><td>" << plant;
  if (s.plant.kind == sim::PlantKind::Mujoco) o << ": " << esc(s.plant.model);
  o << "</td></tr>\n";
  o << "<tr><th>joints</th><td>" << s.joints() << "</td></tr>\n";
  o << "<tr><th>command</th><td>" << (s.plant.motors_enabled ? "motor voltage (V)" : "joint torque (N m)") << "</td></tr>\n";
  o << "<tr><th>sample period</th><td>" << esc(detail::readable(s.sample_period * 1e3)) << " ms</td></tr>\n";
  o << "<tr><th>duration</th><td>" << esc(detail::readable(s.duration)) << " s (final window T_L "
    << esc(detail::readable(s.final_window)) << " s)</td></tr>\n";
  o << "<tr><th>seed</th><td>" << s.seed << "</td></tr>\n</table>\n";
  return o.str();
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
  for (const HtmlFigure& f : figures)
    o << "<figure><img alt=\"" << esc(f.title) << "\" src=\"" << svg_data_uri(f.svg)
      << "\"><figcaption>" << esc(f.title) << "</figcaption></figure>\n";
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
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>snarc: " + esc(s.name) +
                    "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<h1>snarc: " + esc(s.name) + "</h1>\n";
  out += "<p><a href=\"#scenario\">scenario</a> · <a href=\"#certificate\">certificates</a> · <a href=\"#indices\">indices</a>"
         " · <a href=\"#figures\">figures</a> · <a href=\"#definitions\">definitions</a></p>\n";
  out += summary_section(s);
  out += certificate_section(s, runs);
  out += indices_section(s, runs);
  out += figures_section(figures);
  out += definitions_section(s);
  out += "</body>\n</html>\n";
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
