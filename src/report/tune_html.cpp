// report.html of a tuning output: the scenario, the search, start and tuned in the Table I
// layout (nominal, search draws, held-out draws), the certificate and budget of the tuned
// controller, the variables, the convergence figure, the definitions. Numbers carry their
// place in tune.json.
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "format.hpp"
#include "html_page.hpp"
#include "snarc/report/tune_report.hpp"

namespace snarc::report {

namespace {

// The shared pieces of the report pages (html_page.hpp).
using namespace html;

// One column group of the Table I layout: a nominal run, or the mean (worst) over draws.
struct Case {
  std::string label, path;  ///< heading; member of tune.json
  const sim::RunResult* nominal = nullptr;
  const tune::DrawStats* draws = nullptr;
  bool worst = false;
};

// Index `key` of joint j of a case, as a number cell at its tune.json path.
std::string index_cell(const Case& c, const html::IndexDef& d, std::size_t j) {
  const std::string key = d.key;
  if (c.nominal != nullptr) {
    if (j >= c.nominal->joints.size()) return "<td>–</td>";
    const sim::JointIndices& ji = c.nominal->joints[j];
    const double v = key == "rms_e" ? ji.rms_e : key == "rms_u" ? ji.rms_u : key == "e_M" ? ji.e_M : ji.e_f;
    return num_cell(v, d.scale, c.path + "." + key + "." + std::to_string(j));
  }
  if (j >= c.draws->joints.size()) return "<td>–</td>";
  const sim::JointStats& js = c.draws->joints[j];
  const sim::Stat& st = key == "rms_e" ? js.rms_e : key == "rms_u" ? js.rms_u : key == "e_M" ? js.e_M : js.e_f;
  return num_cell(c.worst ? st.worst : st.mean, d.scale,
                  c.path + ".joints." + std::to_string(j) + "." + key + (c.worst ? ".worst" : ".mean"));
}

// One Table I: a row per index, a column per case and joint; then the task-space rms (planar
// arms: `task`) and the completion (nominal) or diverged draws.
std::string table_one(const sim::Scenario& s, const std::string& title, const std::string& id, const std::vector<Case>& cases,
                      bool task) {
  std::ostringstream o;
  const std::size_t nj = s.joints();
  const std::string cols = std::to_string(nj);
  // A cell ("<td ...") spanning the case's joint columns.
  const auto span = [&cols](std::string cell) { return cell.insert(3, " colspan=\"" + cols + "\""); };
  o << "<h3 id=\"" << id << "\">" << esc(title) << "</h3>\n<div style=\"overflow-x:auto\"><table>\n<tr><th rowspan=\"2\">"
       "index</th>";
  for (const Case& c : cases) o << "<th colspan=\"" << cols << "\">" << esc(c.label) << "</th>";
  o << "</tr>\n<tr>";
  for (std::size_t k = 0; k < cases.size(); ++k)
    for (std::size_t j = 0; j < nj; ++j) o << "<th>" << esc(html::joint_label(s, j)) << "</th>";
  o << "</tr>\n";
  for (const char* key : {"rms_e", "rms_u", "e_M", "e_f"}) {
    const html::IndexDef& d = html::index_def(key);
    o << "<tr>" << th_link(d.key, std::string(d.label) + " (" + html::unit_of(d, detail::u_unit(s)) + ")");
    for (const Case& c : cases)
      for (std::size_t j = 0; j < nj; ++j) o << index_cell(c, d, j);
    o << "</tr>\n";
  }
  if (task) {
    o << "<tr>" << th_link("task_rms_mm", "task rms (mm)");
    for (const Case& c : cases)
      o << span(c.nominal != nullptr ? num_cell(c.nominal->task_rms_mm, 1.0, c.path + ".task_rms_mm")
                                     : num_cell(c.worst ? c.draws->task_rms_mm.worst : c.draws->task_rms_mm.mean, 1.0,
                                                c.path + ".task_rms_mm" + (c.worst ? ".worst" : ".mean")));
    o << "</tr>\n";
  }
  o << "<tr>" << th_link("diverged", "completed / diverged draws");
  for (const Case& c : cases) {
    if (c.nominal != nullptr)
      o << "<td colspan=\"" << cols << "\" class=\"" << (c.nominal->completed ? "good" : "bad") << "\" data-path=\""
        << c.path << ".completed\" data-raw=\"" << (c.nominal->completed ? "true" : "false") << "\">"
        << (c.nominal->completed ? "completed" : "stopped early") << "</td>";
    else
      o << span(count_cell(c.draws->diverged, c.path + ".diverged", true));
  }
  o << "</tr>\n</table></div>\n";
  return o.str();
}

// Objective, budget of evaluations, what was rejected and why, the stop, the time taken.
std::string search_section(const tune::TuneResult& r, const tune::TuneOptions& o) {
  std::ostringstream s;
  s << "<h2 id=\"search\">Search</h2>\n<table>\n<tr><th>controller</th><td>" << esc(r.controller) << "</td></tr>\n<tr>"
    << th_link("objective", "objective") << "<td>" << objective_name(o.objective) << " ("
    << (o.robust == tune::Robust::Mean ? "mean" : "worst") << " over the draws)</td></tr>\n<tr>"
    << th_link("search_draws", "search draws") << count_cell(o.draws, "options.draws") << "</tr>\n<tr>"
    << th_link("holdout", "held-out draws") << count_cell(o.holdout, "options.holdout") << "</tr>\n<tr><th>seed</th>"
    << count_cell(o.seed, "options.seed") << "</tr>\n<tr>" << th_link("evaluations", "evaluations")
    << count_cell(r.history.size(), "evaluations") << "</tr>\n<tr>" << th_link("evaluations", "simulated")
    << count_cell(r.simulated, "simulated") << "</tr>\n<tr>" << th_link("rejected", "rejected")
    << count_cell(r.rejected, "rejected") << "</tr>\n";
  for (const auto& [why, n] : r.reject_reasons) {
    // A reason with a '.' cannot be a dotted path; its count is shown without one.
    s << "<tr><th>rejected: " << esc(why) << "</th>"
      << (why.find('.') == std::string::npos ? count_cell(n, "reject_reasons." + why)
                                             : "<td class=\"n\">" + std::to_string(n) + "</td>")
      << "</tr>\n";
  }
  s << "<tr>" << th_link("stop_reason", "stop") << "<td>" << esc(r.stop_reason) << "</td></tr>\n<tr>"
    << th_link("objective", "start objective") << num_cell(r.history.front().objective, 1.0, "start_objective")
    << "</tr>\n<tr>" << th_link("objective", "best objective") << num_cell(r.history.at(r.best).objective, 1.0, "best_objective")
    << "</tr>\n<tr><th>best evaluation</th>" << count_cell(r.best, "best_eval") << "</tr>\n<tr><th>wall time (s)</th>"
    << num_cell(r.wall_s, 1.0, "wall_s") << "</tr>\n<tr><th>CPU time (s)</th>" << num_cell(r.cpu_s, 1.0, "cpu_s")
    << "</tr>\n</table>\n";
  return s.str();
}

// Start and tuned: certificate and bound against the limit per joint; the tuned budget split.
std::string certificate_section(const tune::TuneResult& r) {
  std::ostringstream o;
  const sim::Scenario& s = r.tuned;
  const std::size_t nj = s.joints();
  const tune::Evaluation& b = r.history.at(r.best);
  o << "<h2 id=\"certificate\">Certificate</h2>\n<table>\n<tr><th></th>" << th_link("certified", "certified");
  for (std::size_t j = 0; j < nj; ++j)
    o << th_link("bound", "bound / limit, " + html::joint_label(s, j) + " (" + detail::u_unit(s) + ")");
  o << th_link("clamp_count", "clamped") << "</tr>\n";
  for (const auto& [label, run, path] : {std::tuple{"start", &r.start_nominal, "start_nominal"},
                                         std::tuple{"tuned", &r.tuned_nominal, "tuned_nominal"}}) {
    const std::string p = path;
    o << "<tr><th>" << label << "</th><td class=\"" << (run->certified ? "good" : "bad") << "\" data-path=\"" << p
      << ".certified\" data-raw=\"" << (run->certified ? "true" : "false") << "\">" << (run->certified ? "yes" : "no")
      << "</td>";
    for (std::size_t j = 0; j < nj; ++j) {
      if (j >= run->certified_bound.size()) {
        o << "<td>–</td>";
        continue;
      }
      const double v = run->certified_bound[j];
      o << "<td class=\"n\" data-path=\"" << p << ".certified_bound." << j << "\" data-raw=\"" << detail::json_number(v)
        << "\">" << esc(detail::readable(v)) << " / " << esc(detail::readable(detail::u_limit(s, j))) << "</td>";
    }
    o << count_cell(run->clamp_count, p + ".clamp_count", true) << "</tr>\n";
  }
  o << "</table>\n<h3 id=\"budget\">Budget of the tuned controller</h3>\n<table>\n<tr><th>joint</th>"
    << th_link("M", "M") << th_link("w_bar", "w_bar") << th_link("bound", "certified bound") << "</tr>\n";
  for (std::size_t j = 0; j < nj; ++j) {
    const std::string i = std::to_string(j);
    o << "<tr><td>" << esc(html::joint_label(s, j)) << "</td>"
      << (j < b.M.size() ? num_cell(b.M[j], 1.0, "best_derived.M." + i) : "<td>–</td>")
      << (j < b.w_bar.size() ? num_cell(b.w_bar[j], 1.0, "best_derived.w_bar." + i) : "<td>–</td>")
      << (j < b.bound.size() ? num_cell(b.bound[j], 1.0, "best_derived.certified_bound." + i) : "<td>–</td>")
      << "</tr>\n";
  }
  o << "</table>\n<table>\n<tr>" << th_link("alpha_bar", "alpha_bar") << num_cell(b.alpha_bar, 1.0, "best_derived.alpha_bar")
    << "</tr>\n<tr>" << th_link("sigma_sup", "sup ||sigma||") << num_cell(b.sigma_sup, 1.0, "best_derived.sigma_sup")
    << "</tr>\n</table>\n";
  return o.str();
}

// Every variable: start, tuned, the range searched (or fixed), the scale.
std::string variables_section(const tune::TuneResult& r) {
  std::ostringstream o;
  o << "<h2 id=\"variables\">Tuned values</h2>\n<table>\n<tr><th>parameter</th>" << th_link("start", "start")
    << th_link("tuned", "tuned") << "<th>low</th><th>high</th><th>scale</th></tr>\n";
  const tune::Evaluation& b = r.history.at(r.best);
  for (std::size_t k = 0; k < r.space.size(); ++k) {
    const tune::Variable& v = r.space[k];
    const std::string p = "space." + std::to_string(k) + ".";
    o << "<tr><td>" << esc(v.name) << "</td>" << num_cell(r.history.front().values[k], 1.0, p + "start")
      << num_cell(b.values[k], 1.0, p + "best");
    if (v.fixed)
      o << "<td colspan=\"2\">fixed</td>";
    else
      o << num_cell(v.lo, 1.0, p + "lo") << num_cell(v.hi, 1.0, p + "hi");
    o << "<td>" << (v.scale == tune::Scale::Log ? "log" : "linear") << "</td></tr>\n";
  }
  o << "</table>\n";
  return o.str();
}

// What the page's headings mean (docs/tuning.md has the full description).
std::vector<html::Definition> tune_definitions() {
  std::vector<html::Definition> d = html::index_definitions({"rms_e", "rms_u", "e_M", "e_f"});
  const std::vector<html::Definition> more = {
      {"task_rms_mm", "task rms", "rms of the Euclidean end-effector error in the plane, mm (planar arms)"},
      {"diverged", "completed / diverged draws", "nominal: whether the run completed; draws: how many stopped early"},
      {"objective", "objective", "the value minimised: the chosen index relative to the start candidate's (1 = as "
                                 "good as the start), plus the weighted rms(e) and TV(u) terms (docs/tuning.md)"},
      {"search_draws", "search draws", "draws of the scenario's uncertainty every candidate is simulated on"},
      {"holdout", "held-out draws", "further draws never used in the search: start and tuned re-checked on them"},
      {"evaluations", "evaluations", "candidates evaluated (the start included): simulated plus rejected"},
      {"rejected", "rejected", "candidates that failed validation (certificate, sampled-time rule, ...) and were "
                               "never simulated"},
      {"stop_reason", "stop", "why the search ended: evals, time, stopped, converged, nothing free"},
      {"certified", "certified", "M + w_bar sup||sigma|| + alpha_bar is within the actuator limit on every joint"},
      {"bound", "bound", "the certified output bound per joint, against the actuator limit"},
      {"clamp_count", "clamped", "outputs the controller's safety net had to clamp (nominal run)"},
      {"M", "M", "the feedback bound per joint"},
      {"w_bar", "w_bar", "the projection bound of the network weights per joint"},
      {"alpha_bar", "alpha_bar", "the bound of the robust term"},
      {"sigma_sup", "sup ||sigma||", "the largest norm of the network's activation vector along the desired path"},
      {"start", "start", "the value in the input scenario"},
      {"tuned", "tuned", "the value of the best evaluation (written to tuned.yaml)"},
  };
  d.insert(d.end(), more.begin(), more.end());
  return d;
}

}  // namespace

// The page: header, scenario, search, Table I (nominal, search, held-out), certificate,
// variables, figures, definitions.
std::string tune_html(const tune::TuneResult& r, const tune::TuneOptions& o, const std::vector<HtmlFigure>& figures) {
  const sim::Scenario& s = r.tuned;
  const bool task = r.start_nominal.has_task;
  std::string out = html::page_head("snarc tune: " + r.controller + " (" + s.name + ")");
  out += "<p><a href=\"#scenario\">scenario</a> · <a href=\"#search\">search</a> · <a href=\"#indices\">start and tuned</a>"
         " · <a href=\"#certificate\">certificate</a> · <a href=\"#variables\">tuned values</a> · <a href=\"#figures\">"
         "convergence</a> · <a href=\"#definitions\">definitions</a></p>\n";
  out += html::scenario_section(s);
  out += search_section(r, o);
  out += "<h2 id=\"indices\">Start and tuned (Table I layout)</h2>\n";
  out += table_one(s, "Nominal scenario", "nominal",
                   {{"start", "start_nominal", &r.start_nominal, nullptr, false},
                    {"tuned", "tuned_nominal", &r.tuned_nominal, nullptr, false}},
                   task);
  out += table_one(s, "Search draws (mean over " + std::to_string(r.tuned_search.runs) + ")", "search_draws",
                   {{"start", "start_search", nullptr, &r.start_search, false},
                    {"tuned", "tuned_search", nullptr, &r.tuned_search, false}},
                   task);
  if (r.tuned_holdout.runs > 0)
    out += table_one(s, "Held-out draws (" + std::to_string(r.tuned_holdout.runs) + ", never used in the search)",
                     "holdout_draws",
                     {{"start mean", "start_holdout", nullptr, &r.start_holdout, false},
                      {"tuned mean", "tuned_holdout", nullptr, &r.tuned_holdout, false},
                      {"tuned worst", "tuned_holdout", nullptr, &r.tuned_holdout, true}},
                     task);
  out += certificate_section(r);
  out += variables_section(r);
  out += "<h2 id=\"figures\">Convergence</h2>\n";
  if (figures.empty()) out += "<p>No figure (see the tuner's messages).</p>\n";
  for (const HtmlFigure& f : figures) out += html::figure_tag(f);
  out += html::definitions_section("As in snarc's docs/tuning.md (Reading the report) and docs/outputs.md. Errors are "
                                   "shown in mrad here and stored in rad in tune.json; u in " + detail::u_unit(s) + ".",
                                   tune_definitions());
  out += html::page_end();
  return out;
}

}  // namespace snarc::report
