// The shared pieces of the report pages (see html_page.hpp).
#include "html_page.hpp"

#include <sstream>
#include <stdexcept>

#include "format.hpp"
#include "snarc/io/utf8.hpp"

namespace snarc::report::html {

std::string esc(std::string_view t) {
  std::string out;
  out.reserve(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
    // Bytes that are not UTF-8 (a model's names are raw bytes) as U+FFFD: the page stays UTF-8.
    if (const std::size_t n = io::utf8_length(t, i); n == 0) {
      out += io::kReplacementUtf8;
      continue;
    } else if (n > 1) {
      out.append(t.substr(i, n));
      i += n - 1;
      continue;
    }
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

const char* const kStyle =
    "body{font-family:system-ui,sans-serif;margin:1.5em auto;max-width:1200px;padding:0 1em;color:#222}"
    "table{border-collapse:collapse;margin:.5em 0 1.5em}th,td{border:1px solid #ccc;padding:.25em .5em}"
    "th{background:#f3f3f3;text-align:left}td.n{text-align:right;font-variant-numeric:tabular-nums}"
    "td.bad{background:#fde2e2}td.good{background:#e4f5e4}h2{border-bottom:1px solid #ddd;margin-top:1.5em}"
    "figure{margin:1em 0}figure img{max-width:100%;border:1px solid #eee}figcaption{color:#555}"
    "dt{font-weight:bold;margin-top:.4em}a{color:#0645ad}.grid{display:flex;flex-wrap:wrap;gap:0 2em}";

std::string page_head(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + esc(title) +
         "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<h1>" + esc(title) + "</h1>\n";
}

std::string page_end() { return "</body>\n</html>\n"; }

std::string num_cell(double v, double scale, const std::string& path) {
  return "<td class=\"n\" data-path=\"" + esc(path) + "\" data-raw=\"" + detail::json_number(v) + "\">" +
         esc(detail::readable(v * scale)) + "</td>";
}

std::string count_cell(std::uint64_t n, const std::string& path, bool flag_nonzero) {
  const std::string t = std::to_string(n);
  return std::string("<td class=\"") + (flag_nonzero && n > 0 ? "n bad" : "n") + "\" data-path=\"" + esc(path) +
         "\" data-raw=\"" + t + "\">" + t + "</td>";
}

std::string th_link(const std::string& id, const std::string& label) {
  return "<th><a href=\"#def-" + esc(id) + "\">" + esc(label) + "</a></th>";
}

std::string figure_tag(const HtmlFigure& f) {
  return "<figure><img alt=\"" + esc(f.title) + "\" src=\"" + svg_data_uri(f.svg) +
         "\"><figcaption>" + esc(f.title) + "</figcaption></figure>\n";
}

std::string joint_label(const sim::Scenario& s, std::size_t j) {
  std::string name = "joint " + std::to_string(j + 1);
  if (j < s.plant.joints.size() && !s.plant.joints[j].mujoco_joint.empty())
    name += " (" + s.plant.joints[j].mujoco_joint + ")";
  return name;
}

std::string scenario_section(const sim::Scenario& s) {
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

const IndexDef& index_def(std::string_view key) {
  for (const IndexDef& d : kJointIndices)
    if (key == d.key) return d;
  throw std::logic_error("report.html: no index '" + std::string(key) + "'");
}

std::string unit_of(const IndexDef& d, const std::string& u_unit) {
  const std::string_view unit = d.unit;
  return unit == "u" ? u_unit : unit == "u/s" ? u_unit + "/s" : std::string(unit);
}

std::string index_heading(const IndexDef& d, const std::string& u_unit) {
  return std::string("<h3 id=\"idx-") + d.key + "\"><a href=\"#def-" + d.key + "\">" + esc(d.label) + "</a> (" +
         esc(unit_of(d, u_unit)) + ")</h3>\n";
}

std::string counter_heads() {
  return th_link("runs", "runs") + th_link("runs_at_limit", "at limit") + th_link("diverged", "diverged") +
         th_link("nonfinite", "non-finite") + th_link("unbuildable", "unbuildable") +
         th_link("verdict_failed", "failed verdict");
}

std::string counter_cells(const sim::ControllerStats& cs, const std::string& base) {
  return count_cell(cs.runs, base + "runs") + count_cell(cs.runs_at_limit, base + "runs_at_limit") +
         count_cell(cs.diverged, base + "diverged", true) + count_cell(cs.nonfinite, base + "nonfinite", true) +
         count_cell(cs.unbuildable, base + "unbuildable", true) +
         count_cell(cs.verdict_failed, base + "verdict_failed", true);
}

std::vector<Definition> index_definitions(const std::vector<std::string>& keys) {
  std::vector<Definition> out;
  for (const std::string& k : keys) {
    const IndexDef& d = index_def(k);
    out.push_back({d.key, d.label, d.meaning});
  }
  return out;
}

std::vector<Definition> study_definitions() {
  std::vector<Definition> d;
  for (const StudyIndex& i : kStudyIndices) {
    const IndexDef& x = index_def(i.key);
    d.push_back({x.key, x.label, x.meaning});
  }
  const std::vector<Definition> more = {
      {"mean", "mean", "arithmetic mean over the runs (a non-finite value is left out; no finite value: n/a)"},
      {"std", "std", "sample standard deviation over the runs (n - 1; 0 for one run)"},
      {"median", "median", "50th percentile over the runs (linear interpolation between order statistics)"},
      {"p95", "p95", "95th percentile over the runs (exact up to 10,000 runs, then from a sketch within 0.5 %)"},
      {"worst", "worst", "the largest value over the runs"},
      {"runs", "runs", "runs aggregated (draws of the scenario's uncertainty; 1 for a nominal sweep cell)"},
      {"runs_at_limit", "at limit", "runs in which |u applied| reached the actuator limit on any joint"},
      {"diverged", "diverged", "runs stopped early (divergence)"},
      {"nonfinite", "non-finite", "runs with a non-finite state estimate or index"},
      {"unbuildable", "unbuildable", "draws whose scenario could not be built"},
      {"verdict_failed", "failed verdict",
       "runs that completed with finite indices but whose result is not trustworthy (every sample rejected, an "
       "empty final window)"},
  };
  d.insert(d.end(), more.begin(), more.end());
  return d;
}

std::string definitions_section(const std::string& intro, const std::vector<Definition>& defs) {
  std::ostringstream o;
  o << "<h2 id=\"definitions\">Definitions</h2>\n<p>" << esc(intro) << "</p>\n<dl>\n";
  for (const Definition& d : defs)
    o << "<dt id=\"def-" << esc(d.id) << "\">" << esc(d.label) << "</dt><dd>" << esc(d.meaning) << "</dd>\n";
  o << "</dl>\n";
  return o.str();
}

}  // namespace snarc::report::html
