// Reports of a tuning run: JSON, the before/after tables, the convergence figure.
#include "snarc/report/tune_report.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <system_error>

#include "format.hpp"
#include "gnuplot.hpp"
#include "json_writer.hpp"

namespace snarc::report {
namespace {

using detail::readable;
using detail::shortest;

void stat(detail::JsonWriter& w, const char* k, const sim::Stat& s) {
  w.key(k);
  detail::write_stat(w, s);
}

void draws(detail::JsonWriter& w, const char* k, const tune::DrawStats& d) {
  w.key(k);
  w.begin_object();
  w.member("runs", static_cast<std::uint64_t>(d.runs));
  w.member("diverged", static_cast<std::uint64_t>(d.diverged));
  w.member("clamped", static_cast<std::uint64_t>(d.clamped));
  w.key("joints");
  w.begin_array();
  for (const auto& j : d.joints) {
    w.begin_object();
    stat(w, "e_f", j.e_f);
    stat(w, "rms_e", j.rms_e);
    stat(w, "e_M", j.e_M);
    stat(w, "rms_u", j.rms_u);
    w.end_object();
  }
  w.end_array();
  stat(w, "task_rms_mm", d.task_rms_mm);
  w.end_object();
}

void nominal(detail::JsonWriter& w, const char* k, const sim::RunResult& r) {
  w.key(k);
  w.begin_object();
  w.member("completed", r.completed);
  w.member("certified", r.certified);
  w.key("certified_bound");
  w.number_array(r.certified_bound);
  w.member("clamp_count", r.clamp_count);
  std::vector<double> ef, rms, em, ru;
  for (const auto& j : r.joints) {
    ef.push_back(j.e_f);
    rms.push_back(j.rms_e);
    em.push_back(j.e_M);
    ru.push_back(j.rms_u);
  }
  w.key("e_f");
  w.number_array(ef);
  w.key("rms_e");
  w.number_array(rms);
  w.key("e_M");
  w.number_array(em);
  w.key("rms_u");
  w.number_array(ru);
  w.member("task_rms_mm", r.task_rms_mm);
  w.end_object();
}

// A run whose joint indices are the mean (or worst) over draws, for the Table I layout.
sim::RunResult aggregated(const sim::RunResult& like, const tune::DrawStats& d, const std::string& name, bool worst) {
  sim::RunResult r = like;
  r.controller = name;
  r.series = {};
  for (std::size_t j = 0; j < d.joints.size() && j < r.joints.size(); ++j) {
    auto pick = [worst](const sim::Stat& s) { return worst ? s.worst : s.mean; };
    r.joints[j].rms_e = pick(d.joints[j].rms_e);
    r.joints[j].rms_u = pick(d.joints[j].rms_u);
    r.joints[j].e_M = pick(d.joints[j].e_M);
    r.joints[j].e_f = pick(d.joints[j].e_f);
    r.joints[j].u_peak_cmd = pick(d.joints[j].u_peak);
    // Not aggregated over draws: shown empty rather than the nominal run's value.
    r.joints[j].u_peak_applied = r.joints[j].frac_at_limit = r.joints[j].tv_per_s = std::nan("");
  }
  r.task_max_mm = r.task_final_max_mm = std::nan("");
  r.task_rms_mm = worst ? d.task_rms_mm.worst : d.task_rms_mm.mean;
  r.completed = d.diverged == 0;
  r.clamp_count = d.clamped;
  return r;
}

}  // namespace

const char* objective_name(tune::Objective o) {
  switch (o) {
    case tune::Objective::FinalError: return "e_f";
    case tune::Objective::TaskRms: return "task_rms";
    case tune::Objective::PeakAfter: return "e_M_after";
    case tune::Objective::WorstFinalError: return "worst_e_f";
    case tune::Objective::RmsU: return "rms_u";
  }
  return "?";
}

std::string tune_json(const tune::TuneResult& r, const tune::TuneOptions& o, const std::string& fingerprint,
                      unsigned threads) {
  detail::JsonWriter w;
  w.begin_object();
  w.member("controller", r.controller);
  w.member("fingerprint", fingerprint);
  w.key("options");
  w.begin_object();
  w.member("objective", objective_name(o.objective));
  w.member("weight_rms", o.weight_rms);
  w.member("weight_tv", o.weight_tv);
  w.member("settle_time", o.settle_time);
  w.member("robust", o.robust == tune::Robust::Mean ? "mean" : "worst");
  w.member("draws", static_cast<std::uint64_t>(o.draws));
  w.member("holdout", static_cast<std::uint64_t>(o.holdout));
  w.member("seed", o.seed);
  w.member("threads", static_cast<std::uint64_t>(threads));
  w.member("max_evals", static_cast<std::uint64_t>(o.max_evals));
  w.member("max_time_s", o.max_time_s);
  w.member("global_fraction", o.global_fraction);
  w.member("stability_margin", o.stability_margin);
  w.end_object();
  w.key("space");
  w.begin_array();
  const auto& best = r.history.at(r.best);
  for (std::size_t k = 0; k < r.space.size(); ++k) {
    const auto& v = r.space[k];
    w.begin_object();
    w.member("name", v.name);
    w.member("fixed", v.fixed);
    w.member("tied", v.tied);
    w.member("lo", v.lo);
    w.member("hi", v.hi);
    w.member("scale", v.scale == tune::Scale::Log ? "log" : "linear");
    w.member("start", r.history.front().values[k]);
    w.member("best", best.values[k]);
    if (!v.choices.empty()) {
      w.key("choices");
      w.number_array(v.choices);
    }
    w.end_object();
  }
  w.end_array();
  w.member("evaluations", static_cast<std::uint64_t>(r.history.size()));
  w.member("simulated", static_cast<std::uint64_t>(r.simulated));
  w.member("rejected", static_cast<std::uint64_t>(r.rejected));
  w.key("reject_reasons");
  w.begin_object();
  for (const auto& [k, n] : r.reject_reasons) w.member(k, static_cast<std::uint64_t>(n));
  w.end_object();
  w.member("stop_reason", r.stop_reason);
  w.member("wall_s", r.wall_s);
  w.member("cpu_s", r.cpu_s);
  w.member("best_eval", static_cast<std::uint64_t>(r.best));
  w.member("start_objective", r.history.front().objective);
  w.member("best_objective", best.objective);
  w.key("best_derived");
  w.begin_object();
  w.key("M");
  w.number_array(best.M);
  w.key("w_bar");
  w.number_array(best.w_bar);
  w.member("alpha_bar", best.alpha_bar);
  w.member("sigma_sup", best.sigma_sup);
  w.key("certified_bound");
  w.number_array(best.bound);
  w.end_object();
  nominal(w, "start_nominal", r.start_nominal);
  nominal(w, "tuned_nominal", r.tuned_nominal);
  draws(w, "start_search", r.start_search);
  draws(w, "tuned_search", r.tuned_search);
  draws(w, "start_holdout", r.start_holdout);
  draws(w, "tuned_holdout", r.tuned_holdout);
  w.key("best_objective_at");
  w.number_array(r.best_objective_at);
  w.key("elapsed_at_s");
  w.number_array(r.elapsed_at);
  w.end_object();
  return w.text() + "\n";
}

std::string tune_table(const sim::Scenario& tuned, const tune::TuneResult& r) {
  sim::Scenario one = tuned;
  one.controllers = {tuned.controllers.at(r.controller_index)};
  sim::RunResult s = r.start_nominal, t = r.tuned_nominal;
  s.controller = "start";
  t.controller = "tuned";
  std::string out = "### Nominal scenario\n\n" + markdown_table(one, {s, t});
  out += "\n### Search draws (mean over " + std::to_string(r.tuned_search.runs) + ")\n\n" +
         markdown_table(one, {aggregated(s, r.start_search, "start", false), aggregated(t, r.tuned_search, "tuned", false)});
  if (r.tuned_holdout.runs > 0)
    out += "\n### Held-out draws (" + std::to_string(r.tuned_holdout.runs) + ", never used in the search)\n\n" +
           markdown_table(one, {aggregated(s, r.start_holdout, "start mean", false),
                                aggregated(t, r.tuned_holdout, "tuned mean", false),
                                aggregated(t, r.tuned_holdout, "tuned worst", true)});
  out += "\n### Tuned values (evaluation " + std::to_string(r.best) + " of " + std::to_string(r.history.size()) +
         ", stop: " + r.stop_reason + ")\n\n| parameter | start | tuned | search range |\n| --- | ---: | ---: | --- |\n";
  const auto& b = r.history.at(r.best);
  for (std::size_t k = 0; k < r.space.size(); ++k) {
    const auto& v = r.space[k];
    out += "| " + v.name + " | " + readable(r.history.front().values[k]) + " | " + readable(b.values[k]) + " | " +
           (v.fixed ? std::string("fixed") : readable(v.lo) + " .. " + readable(v.hi) + (v.scale == tune::Scale::Log ? " (log)" : "") +
                                 (v.tied ? ", tied" : "")) +
           " |\n";
  }
  std::string m, w;
  for (std::size_t j = 0; j < b.M.size(); ++j) {
    m += (j ? " / " : "") + readable(b.M[j]);
    w += (j ? " / " : "") + readable(b.w_bar[j]);
  }
  out += "\nBudget: M = " + m + ", w_bar = " + w + ", alpha_bar = " + readable(b.alpha_bar) +
         ", sup||sigma|| = " + readable(b.sigma_sup) + "; evaluations " + std::to_string(r.history.size()) +
         " (simulated " + std::to_string(r.simulated) + ", rejected " + std::to_string(r.rejected) + ").\n";
  return out;
}

FigureResult tune_convergence_figure(const std::string& dir, const tune::TuneResult& r) {
  namespace fs = std::filesystem;
  FigureResult result;
  const std::string gnuplot = detail::find_on_path("gnuplot");
  if (gnuplot.empty()) {
    result.message = "figure skipped: gnuplot not found (install gnuplot-nox)";
    return result;
  }
  detail::Curve all, best;
  for (std::size_t k = 0; k < r.history.size(); ++k) {
    if (!r.history[k].rejected && r.history[k].objective > 0) {
      all.x.push_back(static_cast<double>(k));
      all.y.push_back(r.history[k].objective);
    }
    if (k < r.best_objective_at.size() && r.best_objective_at[k] > 0 && r.best_objective_at[k] < tune::kRejectedObjective) {
      best.x.push_back(static_cast<double>(k));
      best.y.push_back(r.best_objective_at[k]);
    }
  }
  detail::FigureParts parts;
  parts.width = 1200;
  parts.height = 700;
  detail::append_datablock(parts.data, "all", all);
  detail::append_datablock(parts.data, "best", best);
  parts.body = "set title " + detail::gp_quote("snarc tune: objective per evaluation (" + r.controller + ")") +
               "\nset xlabel 'evaluation'\nset ylabel 'objective (start = " + shortest(r.history.front().objective) +
               ")'\nset logscale y\nset grid\nset key top right opaque box\n"
               "plot $all using 1:2 with points pt 7 ps 0.5 lc rgb '#909090' title 'candidate', "
               "$best using 1:2 with steps lw 2 lc rgb '#1f77b4' title 'best so far'\n";
  detail::FigureJob job;
  const std::string suffix = ".tmp." + std::to_string(::getpid());
  for (const char* ext : {".png", ".svg"}) {
    job.final_paths.push_back((fs::path(dir) / (std::string("convergence") + ext)).string());
    job.tmp_paths.push_back(job.final_paths.back() + suffix);
  }
  job.script = detail::two_terminal_script(parts, true, job.tmp_paths[0], job.tmp_paths[1]);
  const std::string err = detail::run_gnuplot(gnuplot, dir, job);
  if (!err.empty()) {
    result.message = "convergence: " + err;
    return result;
  }
  result.made = true;
  result.files = job.final_paths;
  result.message = "wrote convergence.png and .svg";
  return result;
}

}  // namespace snarc::report
