// snarc: run, compare, Monte Carlo and show closed-loop scenarios. Exit codes: 0 ok, 1 other (I/O)
// errors, 2 bad scenario or command line, 3 a run diverged. Never crashes on bad input.
#include <CLI/CLI.hpp>

#include <exception>
#include <new>
#include <iostream>
#include <stdexcept>
#include <string>

#include "cmd_pil.hpp"
#include "cmd_tune.hpp"
#include "commands.hpp"
#include "guard.hpp"
#include "preflight.hpp"
#include "snarc/io/scenario_io.hpp"
#include "snarc/studies/mpi.hpp"

namespace {

using snarc::app::Options;

// --set k=v, one value per occurrence, repeatable.
void add_sets(CLI::App* c, Options& o) {
  c->add_option("--set", o.sets, "Override a scenario value before validation, e.g. controllers[0].kd=20 (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

// --series, --series-format, --series-precision (run and compare; checked in series_output.cpp).
void add_series_options(CLI::App* c, Options& o) {
  c->add_option("--series", o.series, "Series files: full, every=K (every K-th sample) or none (default full)");
  c->add_option("--series-format", o.series_format, "Series file format: csv or csv.gz (default csv.gz)");
  c->add_option("--series-precision", o.series_precision,
                "Series digits: resolution (each column to its resolution, docs/outputs.md), exact, or 1..17 significant");
}

// What every study verb takes besides its own options.
void add_study_options(CLI::App* c, Options& o) {
  c->add_option("--resume", o.resume_dir, "Continue the interrupted study whose output folder is DIR (same options)");
  c->add_flag("--allow-divergence", o.allow_divergence, "Report diverged / non-finite runs but exit 0 (else exit 3)");
}

int dispatch(int argc, char** argv) {
  CLI::App app{"snarc: saturated neural adaptive robust output-feedback control, closed-loop scenarios"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "snarc 0.1.0");
  Options o;

  auto* run = app.add_subcommand("run", "Simulate a scenario's controllers (all, or one with --controller)");
  run->add_option("scenario", o.scenario, "Scenario YAML file (or builtin:<name>); or --model FILE");
  run->add_option("-o,--out", o.out_dir, "Write indices.json, table.md, series_*.csv, scenario.yaml and figures here");
  add_sets(run, o);
  run->add_option("--controller", o.controller, "Run only this controller");
  run->add_option("--model", o.model, "Build the scenario from this MJCF/URDF model alone (instead of a scenario file)");
  run->add_option("--joints", o.model_joints, "With --model: the joints to drive, in order (the others stay passive)")->delimiter(',');
  run->add_option("--torque-limits", o.model_torque_limits,
                  "With --model: torque limits of the driven joints (N m, N for slides), one per joint or one for all; "
                  "they replace the model's")
      ->delimiter(',');
  run->add_option("--max-output", o.max_output, "Refuse an -o output estimated above this many bytes (default 4e9)")
      ->check(CLI::PositiveNumber);
  add_series_options(run, o);
  run->add_flag("--vector-step", o.vector_step, "Vectorised controller step (faster; within docs/performance.md's tolerance, not bit-equal)");

  auto* cmp = app.add_subcommand("compare", "Simulate every controller and compare (default: the built-in paper scenario)");
  cmp->add_option("scenario", o.scenario, "Scenario YAML file (default: builtin:paper_scara)");
  cmp->add_option("-o,--out", o.out_dir, "Output folder, as for run");
  add_sets(cmp, o);
  cmp->add_flag("--list", o.list, "List the built-in scenarios");
  cmp->add_option("--model", o.model, "Build the scenario from this MJCF/URDF model alone (instead of a scenario file)");
  cmp->add_option("--joints", o.model_joints, "With --model: the joints to drive, in order (the others stay passive)")->delimiter(',');
  cmp->add_option("--torque-limits", o.model_torque_limits,
                  "With --model: torque limits of the driven joints (N m, N for slides), one per joint or one for all; "
                  "they replace the model's")
      ->delimiter(',');
  cmp->add_option("--max-output", o.max_output, "As for run")->check(CLI::PositiveNumber);
  add_series_options(cmp, o);
  cmp->add_flag("--vector-step", o.vector_step, "As for run");

  auto* show = app.add_subcommand("show", "Print the resolved scenario (every default filled in) as YAML");
  show->add_option("scenario", o.scenario, "Scenario YAML file (default: builtin:paper_scara)");
  show->add_option("--model", o.model, "Print the scenario snarc builds from this MJCF/URDF model");
  show->add_option("--joints", o.model_joints, "With --model: the joints to drive, in order (the others stay passive)")->delimiter(',');
  show->add_option("--torque-limits", o.model_torque_limits,
                  "With --model: torque limits of the driven joints (N m, N for slides), one per joint or one for all; "
                  "they replace the model's")
      ->delimiter(',');
  add_sets(show, o);

  auto* mc = app.add_subcommand("montecarlo",
                                "Run every controller on N draws of the scenario's uncertainty, aggregate the indices");
  mc->add_option("scenario", o.scenario, "Scenario YAML file (default: builtin:paper_scara)");
  mc->add_option("--runs", o.runs, "Number of draws (>= 1)")->required()->check(CLI::Range(1LL, 100000000LL));
  // CLI11 wraps "-1" into a uint64; a seed is a non-negative integer.
  const CLI::Validator non_negative(
      [](std::string& v) {
        if (v.find('-') != std::string::npos) return "found " + v + ", allowed >= 0";
        // CLI11 saturates a number beyond 2^64 - 1: refuse it instead.
        std::string digits = v;
        while (digits.size() > 1 && digits[0] == '0') digits.erase(0, 1);
        const std::string max = "18446744073709551615";
        const bool all_digits = !digits.empty() && digits.find_first_not_of("0123456789") == std::string::npos;
        if (all_digits && (digits.size() > max.size() || (digits.size() == max.size() && digits > max)))
          return "found " + v + ", allowed an integer in [0, 18446744073709551615]";
        return std::string();
      },
      "UINT64");
  mc->add_option("--seed", o.seed, "Seed of the draws; equal seeds give equal results")
      ->capture_default_str()
      ->check(non_negative);
  mc->add_option("--threads", o.threads, "Worker threads; 0 = all cores")->capture_default_str()->check(CLI::Range(0, 4096));
  mc->add_option("-o,--out", o.out_dir, "Write montecarlo.json, montecarlo.csv, montecarlo.md and scenario.yaml here");
  add_sets(mc, o);
  add_study_options(mc, o);

  auto* sw = app.add_subcommand("sweep", "Run every controller over cartesian grids of --set paths (x Monte Carlo draws per cell)");
  sw->add_option("scenario", o.scenario, "Scenario YAML file (default: builtin:paper_scara)");
  sw->add_option("--grid", o.grids, "path=lo:hi:count, path=lo:hi:count:log or path=[v1,v2,...] (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sw->add_option("--study", o.study, "Study file: scenario, overrides, named cells, grids, draws, comparison (docs/saturation-study.md)");
  sw->add_flag("--quick", o.quick, "With --study: the study file's quick version (its `quick` section)");
  sw->add_option("--draws", o.draws, "Monte Carlo draws per cell (0 = the nominal scenario once)")
      ->capture_default_str()
      ->check(CLI::Range(0LL, 100000000LL));
  sw->add_option("--seed", o.seed, "Seed of the draws")->capture_default_str()->check(non_negative);
  sw->add_option("--threads", o.threads, "Worker threads; 0 = all cores")->capture_default_str()->check(CLI::Range(0, 4096));
  sw->add_option("--heatmap", o.heatmap, "AXIS1,AXIS2,INDEX, e.g. trajectory.omega,actuator.u_max,e_f_j1 (default: first two axes, e_f_j1)");
  sw->add_flag("--force", o.force, "Allow more than 10000 cells");
  sw->add_option("-o,--out", o.out_dir, "Write sweep.csv, sweep.json, sweep.md, scenario.yaml and heat maps here");
  add_sets(sw, o);
  add_study_options(sw, o);

  auto* rec = app.add_subcommand("recover", "Finish or discard an output a killed run left half placed in DIR, and say which");
  rec->add_option("dir", o.out_dir, "The output folder")->required();
  auto* insp = app.add_subcommand("inspect", "Print an MJCF/URDF model as snarc uses it: joints, limits, actuators, inertia range");
  insp->add_option("model", o.scenario, "MJCF (.xml) or URDF file")->required();
  insp->add_flag("--json", o.json, "Print JSON instead of text");

  const auto tune = snarc::app::add_tune(app);
  const auto pil = snarc::app::add_pil(app);

  // Command-line errors: help/version exit 0, everything else exits 2.
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    // An unknown or missing verb: name the verbs.
    std::string verbs;
    for (const auto* sc : app.get_subcommands({})) verbs += (verbs.empty() ? "" : ", ") + sc->get_name();
    const bool no_verb = app.get_subcommands().empty();
    std::cerr << "error: " << e.what();
    if (no_verb) std::cerr << (argc > 1 && argv[1][0] != '-' ? std::string(" ('") + argv[1] + "' is not a subcommand)" : "")
                           << "; the subcommands are: " << verbs;
    std::cerr << "\nrun 'snarc --help' for usage\n";
    return snarc::app::kBadInput;
  }
  if (run->parsed() && o.scenario.empty() && o.model.empty()) {
    std::cerr << "error: run: a scenario is required (a file, builtin:<name>, or --model FILE)\nrun 'snarc --help' for usage\n";
    return snarc::app::kBadInput;
  }
  if (!o.model_joints.empty() && o.model.empty()) {
    std::cerr << "error: --joints needs --model FILE (a scenario file names its joints in plant.joints)\n";
    return snarc::app::kBadInput;
  }
  if (!o.model_torque_limits.empty() && o.model.empty()) {
    std::cerr << "error: --torque-limits needs --model FILE (a scenario file sets plant.joints[i].torque_limit)\n";
    return snarc::app::kBadInput;
  }
  // -o "" is a mistake, not "no files".
  for (auto* sc : {run, cmp, mc})
    if (sc->parsed() && sc->count("--out") > 0 && o.out_dir.empty()) {
      std::cerr << "error: -o: the folder name is empty\n";
      return snarc::app::kBadInput;
    }
  o.draws_given = sw->count("--draws") > 0;
  o.seed_given = sw->count("--seed") > 0;
  snarc::app::set_max_output_bytes(o.max_output);
  if (!o.out_dir.empty() && !rec->parsed()) snarc::app::set_interrupt_note("nothing was written: " + o.out_dir + " is unchanged");
  if (rec->parsed()) return snarc::app::cmd_recover(o);
  if (run->parsed()) return snarc::app::cmd_run(o);
  if (cmp->parsed()) return snarc::app::cmd_compare(o);
  if (mc->parsed()) return snarc::app::cmd_montecarlo(o);
  if (tune.parsed()) return tune.run();
  if (pil.parsed()) return pil.run();
  if (insp->parsed()) return snarc::app::cmd_inspect(o);
  if (sw->parsed()) return snarc::app::cmd_sweep(o);
  return snarc::app::cmd_show(o);
}

}  // namespace

// Standard output must have reached its destination for a success to be a success.
int checked_exit(int code) {
  std::string why;
  if (!snarc::app::flush_stdout(why)) {
    std::cerr << "error: cannot write to standard output (" << why << "): what was printed there is incomplete"
              << " (files written with -o are complete)\n";
    return code == snarc::app::kOk ? snarc::app::kOther : code;
  }
  return code;
}

// Every failure becomes a message and an exit code.
int guarded(int argc, char** argv) {
  try {
    return checked_exit(dispatch(argc, argv));
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory: the scenario needs more memory than this machine gives (exit 2): "
                 "shorten timing.duration or use fewer controllers or joints\n";
    return snarc::app::kBadInput;
  } catch (const snarc::io::ScenarioError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return snarc::app::kBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return snarc::app::kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return snarc::app::kOther;
  } catch (...) {
    std::cerr << "error: unknown failure\n";
    return snarc::app::kOther;
  }
}

int main(int argc, char** argv) {
  snarc::app::install_signal_guards();
  // Under mpirun/srun, MPI lives as long as main; a failure on one rank stops them all.
  snarc::studies::mpi::Session mpi(argc, argv);
  const int code = guarded(argc, argv);
  if (code != snarc::app::kOk && code != snarc::app::kDiverged && code != 130) snarc::studies::mpi::abort_all(code);
  return code;
}
