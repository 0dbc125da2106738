// Indices as Markdown, laid out like the paper's Table I: one row per index, one column per
// controller and joint; then a compact per-controller summary (certificate, safety, task).
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "format.hpp"
#include "snarc/report/report.hpp"

namespace snarc::report {

namespace {

using Cell = std::function<std::string(const sim::RunResult&, std::size_t joint)>;

std::string cell_text(std::string t) { return detail::md_cell(std::move(t)); }

// A Markdown table row from its cells.
std::string row(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const std::string& c : cells) out += " " + c + " |";
  return out + "\n";
}

// Joint-indexed values: one cell per controller and joint.
std::string index_row(const std::string& label, const std::vector<sim::RunResult>& runs, const Cell& cell) {
  std::vector<std::string> cells{label};
  for (const sim::RunResult& r : runs)
    for (std::size_t j = 0; j < r.joints.size(); ++j) cells.push_back(cell(r, j));
  return row(cells);
}

// Per-controller values shown under the controller's first joint (the others stay empty).
std::string run_row(const std::string& label, const std::vector<sim::RunResult>& runs,
                    const std::function<std::string(const sim::RunResult&)>& cell) {
  return index_row(label, runs, [&](const sim::RunResult& r, std::size_t j) { return j == 0 ? cell(r) : std::string(); });
}

std::string mrad(double rad) { return detail::readable(rad * 1e3); }

// The main table (Table I layout plus the extra indices).
std::string main_table(const sim::Scenario& s, const std::vector<sim::RunResult>& runs) {
  const std::string u = detail::u_unit(s);
  std::vector<std::string> head{"index"};
  std::vector<std::string> rule{"---"};
  for (const sim::RunResult& r : runs)
    for (std::size_t j = 0; j < r.joints.size(); ++j) {
      head.push_back(cell_text(r.controller) + " / joint " + std::to_string(j + 1) +
                     (j < s.plant.joints.size() && !s.plant.joints[j].mujoco_joint.empty()
                          ? " (" + cell_text(s.plant.joints[j].mujoco_joint) + ")"
                          : std::string()));
      rule.push_back("---:");
    }
  std::string out = row(head) + row(rule);
  using R = const sim::RunResult&;
  out += index_row("rms(e) (mrad)", runs, [](R r, std::size_t j) { return mrad(r.joints[j].rms_e); });
  out += index_row("rms(u) (" + u + ")", runs, [](R r, std::size_t j) { return detail::readable(r.joints[j].rms_u); });
  out += index_row("e_M (mrad)", runs, [](R r, std::size_t j) { return mrad(r.joints[j].e_M); });
  out += index_row("e_f (mrad)", runs, [](R r, std::size_t j) { return mrad(r.joints[j].e_f); });
  out += index_row("e_M after " + detail::readable(s.settle_time) + " s (mrad)", runs,
                   [](R r, std::size_t j) { return mrad(r.joints[j].e_M_settled); });
  out += index_row("u_peak cmd (" + u + ")", runs, [](R r, std::size_t j) { return detail::readable(r.joints[j].u_peak_cmd); });
  out += index_row("u_peak applied (" + u + ")", runs,
                   [](R r, std::size_t j) { return detail::readable(r.joints[j].u_peak_applied); });
  out += index_row("at limit (%)", runs, [](R r, std::size_t j) { return detail::readable(100.0 * r.joints[j].frac_at_limit, 3); });
  out += index_row("TV(u)/s (" + u + "/s)", runs, [](R r, std::size_t j) { return detail::readable(r.joints[j].tv_per_s); });
  // Which term of (10) does the work: rms of each (paper's controller; a dash for others).
  const auto term = [](double v) { return std::isnan(v) ? std::string("–") : detail::readable(v); };
  out += index_row("rms feedback term (" + u + ")", runs, [&](R r, std::size_t j) { return term(r.joints[j].rms_u_feedback); });
  out += index_row("rms network term (" + u + ")", runs, [&](R r, std::size_t j) { return term(r.joints[j].rms_u_network); });
  out += index_row("rms robust term (" + u + ")", runs, [&](R r, std::size_t j) { return term(r.joints[j].rms_u_robust); });
  out += run_row("task rms (mm)", runs, [](R r) { return r.has_task ? detail::readable(r.task_rms_mm) : std::string("–"); });
  out += run_row("task max (mm)", runs, [](R r) { return r.has_task ? detail::readable(r.task_max_mm) : std::string("–"); });
  // Only the paper's controller has a certificate; baselines show a dash.
  out += run_row("certified", runs, [](R r) { return std::string(r.type != "snarc" ? "–" : r.certified ? "yes" : "no"); });
  return out;
}

// Certified bounds of one run, "b1 / b2" in the command unit ("–" when there are none).
std::string bounds(const sim::RunResult& r) {
  if (r.certified_bound.empty()) return "–";
  std::string out;
  for (std::size_t j = 0; j < r.certified_bound.size(); ++j)
    out += (j > 0 ? " / " : "") + detail::readable(r.certified_bound[j]);
  return out;
}

// One line per controller: type, certificate, safety counters, task errors, completion.
std::string summary_table(const sim::Scenario& s, const std::vector<sim::RunResult>& runs) {
  const std::string u = detail::u_unit(s);
  std::string out = row({"controller", "type", "certified", "bound (" + u + ")", "clamped", "rejected",
                         "task rms (mm)", "task max (mm)", "task final max (mm)", "t_end (s)", "completed"});
  out += row({"---", "---", "---", "---:", "---:", "---:", "---:", "---:", "---:", "---:", "---"});
  for (const sim::RunResult& r : runs) {
    const auto task = [&](double v) { return r.has_task ? detail::readable(v) : std::string("–"); };
    out += row({cell_text(r.controller), cell_text(r.type), r.type != "snarc" ? "–" : r.certified ? "yes" : "no", bounds(r),
                std::to_string(r.clamp_count), std::to_string(r.rejected_samples), task(r.task_rms_mm),
                task(r.task_max_mm), task(r.task_final_max_mm), detail::readable(r.t_end),
                r.completed ? "yes" : "no: " + cell_text(r.error)});
  }
  return out;
}

}  // namespace

// Title, units note, both tables.
std::string markdown_table(const sim::Scenario& s, const std::vector<sim::RunResult>& runs) {
  std::string out = "## Indices: " + cell_text(s.name) + "\n\n";
  out += "Errors e in mrad (1 mrad = 0.001 rad), control u in " + detail::u_unit(s) +
         ", task-space errors in mm. e_M = max |e| over the run, e_f = max |e| over the final " +
         detail::readable(s.final_window) + " s, e_M after " + detail::readable(s.settle_time) +
         " s = max |e| from then on. u_peak applied is after the clamp and PWM. The term rows are the rms of "
         "the three terms of (10) (feedback, network, robust).\n\n";
  out += main_table(s, runs) + "\n";
  out += summary_table(s, runs);
  return out;
}

}  // namespace snarc::report
