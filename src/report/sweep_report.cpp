// Sweep reports: CSV / JSON / Markdown rows per cell and controller, heat maps via gnuplot.
#include "snarc/report/sweep_report.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "format.hpp"
#include "gnuplot.hpp"
#include "json_writer.hpp"

namespace snarc::report {

namespace {

namespace fs = std::filesystem;
using StatMember = sim::Stat sim::JointStats::*;
const StatMember kMembers[] = {&sim::JointStats::rms_e, &sim::JointStats::rms_u, &sim::JointStats::e_M,
                               &sim::JointStats::e_f, &sim::JointStats::u_peak};

// CSV fields and Markdown cells (format.hpp).
using detail::csv_text;
std::string cell_text(std::string t) { return detail::md_cell(std::move(t)); }

std::string type_of(const sim::SweepResult& r, std::size_t c) { return c < r.types.size() ? r.types[c] : ""; }

// Value i of an axis as text: its label for a named-cell axis, else the number.
std::string value_text(const sim::SweepAxis& a, std::size_t i) {
  return a.named() ? a.labels[i] : detail::readable(a.values[i]);
}

std::size_t joints_of(const sim::SweepResult& r) { return r.rows.empty() ? 0 : r.rows.front().stats.joints.size(); }

void write_stat(detail::JsonWriter& w, const sim::Stat& s) {
  w.begin_object();
  w.member("mean", s.mean);
  w.member("std", s.std);
  w.member("median", s.median);
  w.member("p95", s.p95);
  w.member("worst", s.worst);
  w.end_object();
}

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

}  // namespace

const std::vector<std::string>& sweep_index_names() {
  static const std::vector<std::string> names = {"rms_e", "rms_u", "e_M", "e_f", "u_peak"};
  return names;
}

std::string sweep_csv(const sim::Scenario& base, const sim::SweepResult& r) {
  const std::string u = detail::u_unit(base);
  const std::size_t nj = joints_of(r);
  const bool spread = r.draws > 1;
  std::string out = "cell";
  for (std::size_t a = 0; a < r.axes.size(); ++a) out += ",i_" + std::to_string(a);
  for (const auto& a : r.axes) {
    out += ',';
    out += csv_text(a.path);
  }
  out += ",controller,type,runs,diverged,nonfinite,unbuildable,at_limit";
  for (std::size_t j = 0; j < nj; ++j)
    for (std::size_t f = 0; f < 5; ++f) {
      const std::string unit = f == 1 || f == 4 ? u : "rad";
      const std::string n = sweep_index_names()[f] + "_j" + std::to_string(j + 1);
      out += ',';
      out += n + "[" + unit + "]";
      if (spread) {
        out += ',';
        out += n + "_p95[" + unit + "]," + n + "_worst[" + unit + "]";
      }
    }
  out += ",note\n";
  for (const sim::SweepRow& row : r.rows) {
    out += std::to_string(row.cell);
    for (std::size_t i : row.index) {
      out += ',';
      out += std::to_string(i);
    }
    for (std::size_t a = 0; a < r.axes.size(); ++a) {
      out += ',';
      out += r.axes[a].named() ? csv_text(r.axes[a].labels[row.index[a]]) : detail::csv_number(r.axes[a].values[row.index[a]]);
    }
    const sim::ControllerStats& cs = row.stats;
    out += ',';
    out += csv_text(cs.name) + "," + type_of(r, row.controller) + "," + std::to_string(cs.runs) + "," +
           std::to_string(cs.diverged) + "," + std::to_string(cs.nonfinite) + "," + std::to_string(cs.unbuildable) +
           "," + std::to_string(cs.runs_at_limit);
    for (const sim::JointStats& js : cs.joints)
      for (StatMember m : kMembers) {
        const sim::Stat& st = js.*m;
        out += ',';
        out += detail::csv_number(st.mean);
        if (spread) {
          out += ',';
          out += detail::csv_number(st.p95) + "," + detail::csv_number(st.worst);
        }
      }
    out += ',';
    out += csv_text(row.note) + "\n";
  }
  return out;
}

std::string sweep_json(const sim::Scenario& base, const sim::SweepResult& r) {
  detail::JsonWriter w;
  w.begin_object();
  w.member("scenario", base.name);
  std::size_t cells = 1;
  for (const auto& a : r.axes) cells *= a.values.size();
  w.member("cells", static_cast<std::uint64_t>(cells));
  w.member("draws", static_cast<std::uint64_t>(r.draws));
  w.member("seed", r.seed);
  w.member("quantiles", r.exact_quantiles ? "exact" : "sketch");
  w.key("units");
  w.begin_object();
  w.member("e", "rad");
  w.member("u", detail::u_unit(base));
  w.end_object();
  w.key("axes");
  w.begin_array();
  for (const auto& a : r.axes) {
    w.begin_object();
    w.member("path", a.path);
    w.member("spec", a.spec);
    w.key("values");
    w.number_array(a.values);
    if (a.named()) {
      w.key("labels");
      w.begin_array();
      for (const std::string& l : a.labels) w.value(l);
      w.end_array();
    }
    w.end_object();
  }
  w.end_array();
  w.key("rows");
  w.begin_array();
  for (const sim::SweepRow& row : r.rows) {
    w.begin_object();
    w.member("cell", static_cast<std::uint64_t>(row.cell));
    w.key("index");
    w.begin_array();
    for (std::size_t i : row.index) w.value(static_cast<std::uint64_t>(i));
    w.end_array();
    std::vector<double> vals;
    for (std::size_t a = 0; a < r.axes.size(); ++a) vals.push_back(r.axes[a].values[row.index[a]]);
    w.key("values");
    w.number_array(vals);
    const sim::ControllerStats& cs = row.stats;
    w.member("controller", cs.name);
    w.member("type", type_of(r, row.controller));
    w.member("runs", static_cast<std::uint64_t>(cs.runs));
    w.member("diverged", static_cast<std::uint64_t>(cs.diverged));
    w.member("nonfinite", static_cast<std::uint64_t>(cs.nonfinite));
    w.member("unbuildable", static_cast<std::uint64_t>(cs.unbuildable));
    w.member("runs_at_limit", static_cast<std::uint64_t>(cs.runs_at_limit));
    w.member("note", row.note);
    w.key("joints");
    w.begin_array();
    for (const sim::JointStats& js : cs.joints) {
      w.begin_object();
      for (std::size_t f = 0; f < 5; ++f) {
        w.key(sweep_index_names()[f]);
        write_stat(w, js.*kMembers[f]);
      }
      w.end_object();
    }
    w.end_array();
    w.end_object();
  }
  w.end_array();
  w.end_object();
  std::string out = w.text();
  out.push_back('\n');
  return out;
}

std::string sweep_table(const sim::Scenario& base, const sim::SweepResult& r) {
  const std::string u = detail::u_unit(base);
  std::size_t cells = 1;
  for (const auto& a : r.axes) cells *= a.values.size();
  std::string out = "## Sweep: " + cell_text(base.name) + "\n\n";
  out += std::to_string(cells) + " cells";
  for (const auto& a : r.axes) out += ", " + cell_text(a.path) + " = " + cell_text(a.spec);
  out += r.draws == 0 ? "; the nominal scenario once per cell"
                      : "; " + std::to_string(r.draws) + " draws per cell (seed " + std::to_string(r.seed) +
                            "), means over the draws";
  out += ". Errors in mrad, control in " + u + ".\n\n";
  std::string head = "|", rule = "|";
  for (const auto& a : r.axes) {
    head += " " + cell_text(a.path) + " |";
    rule += " ---: |";
  }
  head += " controller |";
  rule += " --- |";
  const std::size_t nj = joints_of(r);
  for (std::size_t j = 0; j < nj; ++j)
    for (std::size_t f = 0; f < 5; ++f) {
      const bool err = f != 1 && f != 4;
      head += " " + sweep_index_names()[f] + " " + std::to_string(j + 1) + (err ? " (mrad)" : " (" + u + ")") + " |";
      rule += " ---: |";
    }
  head += " failed |\n";
  rule += " ---: |\n";
  out += head + rule;
  for (const sim::SweepRow& row : r.rows) {
    out += "|";
    for (std::size_t a = 0; a < r.axes.size(); ++a) {
      out += ' ';
      out += cell_text(value_text(r.axes[a], row.index[a])) + " |";
    }
    out += ' ';
    out += cell_text(row.stats.name) + " |";
    for (const sim::JointStats& js : row.stats.joints)
      for (std::size_t f = 0; f < 5; ++f) {
        const double k = f != 1 && f != 4 ? 1e3 : 1.0;
        out += ' ';
        out += detail::readable(k * (js.*kMembers[f]).mean) + " |";
      }
    const auto& cs = row.stats;
    const std::size_t failed = cs.diverged + cs.nonfinite + cs.unbuildable;
    out += ' ';
    out += std::to_string(failed) + (row.note.empty() ? "" : " (" + cell_text(row.note) + ")") + " |\n";
  }
  return out;
}

HeatmapSpec parse_heatmap(const std::string& text, const sim::SweepResult& r, std::size_t joints) {
  HeatmapSpec h;
  if (text.empty()) {
    if (r.axes.size() < 2) throw std::invalid_argument("--heatmap: needs two swept axes");
    return {r.axes[0].path, r.axes[1].path, "e_f_j1"};
  }
  std::vector<std::string> parts;
  std::size_t a = 0;
  for (std::size_t i = 0; i <= text.size(); ++i)
    if (i == text.size() || text[i] == ',') {
      parts.push_back(text.substr(a, i - a));
      a = i + 1;
    }
  if (parts.size() != 3) throw std::invalid_argument("--heatmap '" + text + "': expected AXIS1,AXIS2,INDEX");
  std::string paths;
  for (int k = 0; k < 2; ++k) {
    bool found = false;
    for (const auto& ax : r.axes) found = found || ax.path == parts[static_cast<std::size_t>(k)];
    if (!found) {
      for (const auto& ax : r.axes) paths += (paths.empty() ? "" : ", ") + ax.path;
      throw std::invalid_argument("--heatmap '" + text + "': '" + parts[static_cast<std::size_t>(k)] +
                                  "' is not a swept axis (swept: " + paths + ")");
    }
  }
  if (parts[0] == parts[1]) throw std::invalid_argument("--heatmap '" + text + "': two different axes needed");
  bool ok = false;
  std::string allowed;
  for (std::size_t j = 0; j < joints; ++j)
    for (const auto& n : sweep_index_names()) {
      const std::string name = n + "_j" + std::to_string(j + 1);
      ok = ok || name == parts[2];
      allowed += (allowed.empty() ? "" : ", ") + name;
    }
  if (!ok) throw std::invalid_argument("--heatmap '" + text + "': index '" + parts[2] + "' unknown (allowed: " + allowed + ")");
  return {parts[0], parts[1], parts[2]};
}

FigureResult sweep_heatmaps(const std::string& dir, const sim::Scenario& base, const sim::SweepResult& r,
                            const HeatmapSpec& h) {
  FigureResult result;
  const std::string gnuplot = detail::find_on_path("gnuplot");
  if (gnuplot.empty()) {
    result.message = "heat maps skipped: gnuplot not found (install gnuplot-nox)";
    return result;
  }
  std::size_t ax = 0, ay = 0;
  for (std::size_t a = 0; a < r.axes.size(); ++a) {
    if (r.axes[a].path == h.x) ax = a;
    if (r.axes[a].path == h.y) ay = a;
  }
  // "<name>_j<J>" -> index f, joint j.
  const auto us = h.index.rfind("_j");
  const std::string name = h.index.substr(0, us);
  const std::size_t j = std::stoul(h.index.substr(us + 2)) - 1;
  std::size_t f = 0;
  while (f < 5 && sweep_index_names()[f] != name) ++f;
  const bool err = f != 1 && f != 4;
  const double scale = err ? 1e3 : 1.0;
  const std::string unit = err ? "mrad" : detail::u_unit(base);
  const bool cairo = has_pngcairo(gnuplot, dir);
  result.made = true;
  for (std::size_t c = 0; c < r.types.size(); ++c) {
    // Cells whose other axes are at index 0, as (x index, y index, value).
    std::string data = "$map << EOD\n";
    for (const sim::SweepRow& row : r.rows) {
      if (row.controller != c) continue;
      bool on = true;
      for (std::size_t a = 0; a < row.index.size(); ++a) on = on && (a == ax || a == ay || row.index[a] == 0);
      if (!on || j >= row.stats.joints.size()) continue;
      const double v = scale * (row.stats.joints[j].*kMembers[f]).mean;
      data += std::to_string(row.index[ax]) + " " + std::to_string(row.index[ay]) + " " +
              (std::isfinite(v) ? detail::shortest(v) : std::string("NaN")) + "\n";
    }
    data += "EOD\n";
    const auto tics = [](const sim::SweepAxis& a) {
      std::string t = "(";
      for (std::size_t i = 0; i < a.values.size(); ++i)
        t += (i ? ", " : "") + detail::gp_quote(value_text(a, i)) + " " + std::to_string(i);
      return t + ")";
    };
    std::string name_c = r.rows.empty() ? std::to_string(c) : std::string();
    for (const auto& row : r.rows)
      if (row.controller == c) {
        name_c = row.stats.name;
        break;
      }
    detail::FigureParts parts;
    parts.width = 1000;
    parts.height = 800;
    parts.data = data;
    parts.body = "set title " + detail::gp_quote(name_c + ": " + h.index + " (" + unit + "), mean") + "\n" +
                 "set xlabel " + detail::gp_quote(h.x) + "\nset ylabel " + detail::gp_quote(h.y) + "\n" +
                 "set xtics " + tics(r.axes[ax]) + "\nset ytics " + tics(r.axes[ay]) + "\n" +
                 "set xrange [-0.5:" + std::to_string(r.axes[ax].values.size()) + "-0.5]\n" +
                 "set yrange [-0.5:" + std::to_string(r.axes[ay].values.size()) + "-0.5]\n" +
                 "set palette rgbformulae 33,13,10\nset cblabel " + detail::gp_quote(unit) + "\n" +
                 "plot $map using 1:2:3 with image notitle\n";
    detail::FigureJob job;
    const std::string stem = "heatmap_" + detail::file_safe(name_c) + "_" + detail::file_safe(h.index);
    const std::string suffix = ".tmp." + std::to_string(::getpid());
    for (const char* ext : {".png", ".svg"}) {
      job.final_paths.push_back((fs::path(dir) / (stem + ext)).string());
      job.tmp_paths.push_back(job.final_paths.back() + suffix);
    }
    job.script = detail::two_terminal_script(parts, cairo, job.tmp_paths[0], job.tmp_paths[1]);
    const std::string e = detail::run_gnuplot(gnuplot, dir, job);
    if (!e.empty()) {
      result.made = false;
      result.message += (result.message.empty() ? "" : "; ") + stem + ": " + e;
      continue;
    }
    result.files.insert(result.files.end(), job.final_paths.begin(), job.final_paths.end());
  }
  return result;
}

}  // namespace snarc::report
