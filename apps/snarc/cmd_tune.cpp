// snarc tune SCENARIO|--model FILE -o DIR: tunes one snarc controller of the scenario (snarc::tune) and
// writes tuned.yaml, history.csv, tune.json, table.md, indices.json, scenario.yaml (the input),
// convergence.png/.svg and report.html. A progress line on a terminal; only the summary otherwise. Ctrl-C
// stops after the evaluation in progress, keeps the best and writes everything (exit 130);
// --resume DIR continues from DIR/history.csv.
#include "cmd_tune.hpp"

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "guard.hpp"
#include "output_dir.hpp"
#include "snarc/io/scenario_io.hpp"
#include "snarc/report/report.hpp"
#include "snarc/report/tune_report.hpp"
#include "snarc/tune/tune.hpp"
#include "tune_options.hpp"

namespace snarc::app {

namespace {

// The files a tuning output writes (checked against the folder before the search).
const std::vector<std::string> kTuneNames{"scenario.yaml", "tuned.yaml", "history.csv", "tune.json", "table.md",
                                          "indices.json", "report.html", "convergence.png", "convergence.svg"};

[[noreturn]] void bad(const std::string& msg) { throw std::invalid_argument(msg); }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) bad("--resume: cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string mrad(const std::vector<double>& v) {
  std::string s;
  char b[32];
  for (std::size_t j = 0; j < v.size(); ++j) {
    std::snprintf(b, sizeof b, "%s%.3g", j ? "/" : "", v[j] * 1e3);
    s += b;
  }
  return s + " mrad";
}

int run_tune(const TuneCli& c) {
  // Ctrl-C / SIGTERM: stop after the evaluation in progress; the best so far is kept and
  // written (guard.hpp; a second signal ends the process at once).
  const SignalDefer defer(SecondSignal::Exit);
  const bool resuming = !c.resume.empty();
  if (resuming && (!c.base.scenario.empty() || !c.base.model.empty() || !c.base.sets.empty()))
    bad("--resume " + c.resume + ": the scenario comes from " + c.resume +
        "/scenario.yaml; give no SCENARIO, --model or --set");
  if (c.base.model.empty() && (!c.base.model_joints.empty() || !c.base.model_torque_limits.empty()))
    bad(std::string(c.base.model_joints.empty() ? "--torque-limits" : "--joints") +
        " needs --model FILE (a scenario file names its joints and limits in plant.joints)");
  const std::string out_dir = !c.base.out_dir.empty() ? c.base.out_dir : c.resume;
  if (out_dir.empty()) bad("-o DIR is required (where tuned.yaml, history.csv and the report go)");
  sim::Scenario s;
  if (resuming) {
    Options o;
    o.scenario = c.resume + "/scenario.yaml";
    s = load(o);
  } else if (!c.base.model.empty()) {
    // --model: built as compare --model builds it; the torque-sufficiency check only warns,
    // since the tuner moves the split between feedback and adaptive share it measures.
    if (!c.base.scenario.empty())
      throw io::ScenarioError(c.base.scenario, 0, 0, "", "", "", "give a scenario file or --model FILE, not both");
    s = load_model_scenario(c.base, nullptr, false);
  } else {
    s = load(c.base);
  }
  tune::TuneOptions opt = to_options(c, s.tune);
  if (std::string e = opt.validate(); !e.empty()) bad(e);
  const std::string input_yaml = io::dump_scenario(s);
  const std::string fingerprint = tune_fingerprint(opt, input_yaml);
  if (resuming) opt.replay = tune::parse_history_csv(slurp(c.resume + "/history.csv"), fingerprint, s.joints());
  OutputDir::check_target(out_dir, kTuneNames);

  opt.stop = &stop_flag();
  const bool tty = isatty(2) != 0;
  if (tty)
    opt.progress = [](const tune::Progress& p) {
      const double rate = p.elapsed_s / static_cast<double>(std::max<std::size_t>(p.evals, 1));
      double eta = rate * static_cast<double>(p.max_evals > p.evals ? p.max_evals - p.evals : 0);
      if (p.max_time_s > 0) eta = std::min(eta, std::max(0.0, p.max_time_s - p.elapsed_s));
      std::fprintf(stderr, "\rtune %-6s eval %zu/%zu  best %.4g (e_f %s)  rejected %zu  %.0f s  ETA %.0f s   ",
                   p.stage.c_str(), p.evals, p.max_evals, p.best, mrad(p.best_e_f).c_str(), p.rejected, p.elapsed_s, eta);
    };
  tune::TuneResult r;
  try {
    r = tune::tune(s, opt);
  } catch (...) {
    if (tty) std::fprintf(stderr, "\n");
    throw;
  }
  if (tty) std::fprintf(stderr, "\n");

  // Every output file into the temporary folder, then into place.
  const unsigned threads = opt.threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : opt.threads;
  const std::string table = report::tune_table(r.tuned, r);
  {
    OutputDir out(out_dir, kTuneNames);
    report::write_file_atomic(out.file("scenario.yaml"), input_yaml);
    report::write_file_atomic(out.file("tuned.yaml"), io::dump_scenario(r.tuned));
    report::write_file_atomic(out.file("history.csv"), tune::history_csv(r, fingerprint));
    report::write_file_atomic(out.file("tune.json"), report::tune_json(r, opt, fingerprint, threads));
    report::write_file_atomic(out.file("table.md"), table);
    sim::Scenario one = r.tuned;
    one.controllers = {r.tuned.controllers[r.controller_index]};
    sim::RunResult a = r.start_nominal, b = r.tuned_nominal;
    a.controller = "start";
    b.controller = "tuned";
    report::write_file_atomic(out.file("indices.json"), report::indices_json(one, {a, b}));
    const report::FigureResult fig = report::tune_convergence_figure(out.path(), r);
    if (!fig.made) std::cerr << "note: " << fig.message << "\n";
    report::write_file_atomic(out.file("report.html"), report::tune_html(r, opt, report::svg_figures(fig.files)));
    out.commit();
  }

  std::cout << table;
  const auto& best = r.history[r.best];
  std::cout << "\ntune " << r.controller << ": " << r.history.size() << " evaluations (" << r.simulated << " simulated, "
            << r.rejected << " rejected), stop: " << r.stop_reason << ", best objective " << best.objective << " (start "
            << r.history.front().objective << "), " << r.wall_s << " s wall, " << r.cpu_s << " s CPU on " << threads
            << " threads; wrote " << out_dir << "/tuned.yaml\n";
  if (r.stopped) {
    std::cerr << "interrupted: the best so far is written; continue with: snarc tune --resume " << out_dir
              << " (same options)\n";
    return stop_exit_code();
  }
  return kOk;
}

}  // namespace

bool TuneCommand::parsed() const { return sub->parsed(); }
int TuneCommand::run() const { return run_tune(*cli); }

TuneCommand add_tune(CLI::App& app) {
  TuneCommand t;
  t.cli = std::make_shared<TuneCli>();
  TuneCli& c = *t.cli;
  auto* s = app.add_subcommand("tune", "Tune one snarc controller's gains, saturations, budget split and network (NLopt)");
  t.sub = s;
  c.given = [s](const char* name) { return s->count(std::string("--") + name) > 0; };
  s->add_option("scenario", c.base.scenario, "Scenario YAML file (default: builtin:paper_scara)");
  s->add_option("--model", c.base.model, "Build the scenario from this MJCF/URDF model alone, as compare --model does");
  s->add_option("--joints", c.base.model_joints, "With --model: the joints to drive, in order (the others stay passive)")
      ->delimiter(',');
  s->add_option("--torque-limits", c.base.model_torque_limits,
                "With --model: torque limits of the driven joints (N m, N for slides), one per joint or one for all")
      ->delimiter(',');
  s->add_option("-o,--out", c.base.out_dir, "Output folder: tuned.yaml, history.csv, tune.json, table.md, convergence.png, report.html");
  s->add_option("--set", c.base.sets, "Override a scenario value before validation (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  s->add_option("--controller", c.base.controller, "The snarc controller to tune (default: the first snarc one)");
  s->add_option("--evals", c.evals, "Evaluations (simulated + rejected), the start included")
      ->capture_default_str()
      ->check(CLI::Range(1LL, 100000000LL));
  s->add_option("--time", c.time_s, "Wall-clock budget in s (0: none)")->capture_default_str()->check(CLI::Range(0.0, 1e9));
  s->add_option("--draws", c.draws, "Draws of the scenario's uncertainty per candidate")
      ->capture_default_str()
      ->check(CLI::Range(1LL, 100000LL));
  s->add_option("--holdout", c.holdout, "Held-out draws for the final re-check (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0LL, 100000LL));
  s->add_option("--robust", c.robust, "Aggregate over draws")->capture_default_str()->check(CLI::IsMember({"mean", "worst"}));
  s->add_option("--objective", c.objective,
                "e_f (default), task_rms, e_M_after (after --settle), rms_u, worst_e_f (the worst joint's e_f)")
      ->capture_default_str()
      ->check(CLI::IsMember({"e_f", "task_rms", "e_M_after", "rms_u", "worst_e_f"}));
  s->add_option("--settle", c.settle, "Settling time for --objective e_M_after, s")->capture_default_str();
  s->add_option("--weight-rms", c.weight_rms, "Weight of rms(e) relative to the start")->capture_default_str();
  s->add_option("--weight-tv", c.weight_tv, "Weight of TV(u) relative to the start")->capture_default_str();
  const CLI::Validator non_negative(
      [](std::string& v) { return v.find('-') == std::string::npos ? std::string() : "found " + v + ", allowed >= 0"; },
      "UINT64");
  s->add_option("--seed", c.seed, "Seed of the draws and the optimiser")->capture_default_str()->check(non_negative);
  s->add_option("--threads", c.threads, "Threads simulating the draws; 0 = all cores")
      ->capture_default_str()
      ->check(CLI::Range(0, 4096));
  s->add_option("--global", c.global, "Global stage")->capture_default_str()->check(CLI::IsMember({"crs2", "esch", "mlsl", "none"}));
  s->add_option("--local", c.local, "Local stage")->capture_default_str()->check(CLI::IsMember({"bobyqa", "sbplx", "none"}));
  s->add_option("--global-fraction", c.global_fraction, "Share of --evals for the global stage")->capture_default_str();
  s->add_option("--margin", c.margin, "Sampled-time rule: Ts * max(kd_i, Lambda_i) <= margin")->capture_default_str();
  s->add_option("--fix", c.fixes, "Fix a parameter: NAME=VALUE or NAME[joint]=VALUE (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  s->add_option("--bound", c.bounds, "Search a parameter in LO:HI: NAME=LO:HI or NAME[joint]=LO:HI (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  s->add_option("--choices", c.choices, "Network widths to choose from: count=16,32,64")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  s->add_option("--tie", c.tie, "Search these per-joint families as one common factor each: K1,Lambda,kd,... or none "
                "(default: kd; on 3+ joints also K1,Lambda,Gamma_W,share_fb)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  s->add_option("--resume", c.resume, "Continue the run in DIR from its history.csv (same options)");
  return t;
}

}  // namespace snarc::app
