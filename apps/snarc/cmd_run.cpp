// snarc run / snarc compare: simulate the controllers, print the Table-I-like Markdown
// table, and with -o write indices, series, the resolved scenario and figures.
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "builtin.hpp"
#include "bundled.hpp"
#include "commands.hpp"
#include "guard.hpp"
#include "output_dir.hpp"
#include "preflight.hpp"
#include "series_output.hpp"
#include "snarc/io/scenario_io.hpp"
#include "snarc/report/report.hpp"
#include "snarc/report/stdout_table.hpp"
#include "snarc/sim/simulator.hpp"

namespace snarc::app {

namespace {

// The names a run output uses besides the figures (checked against the folder up front).
std::vector<std::string> output_names(const sim::Scenario& s, const SeriesOptions& so) {
  std::vector<std::string> n{"indices.json", "table.md", "scenario.yaml", "report.html"};
  if (so.mode != SeriesOptions::Mode::None) {
    for (const auto& c : s.controllers) n.push_back(series_file_name(c.name, so));
    n.push_back(reference_file_name(so));
  }
  return n;
}

int stage_and_commit(OutputDir& out, const sim::Scenario& s, const std::vector<sim::RunResult>& runs,
                     report::FigureDrawer& figures);

// Every other output file into the staging folder (the series are there already, the figures
// of the runs begun), then into place. Returns an exit code; the message says which output
// the folder holds.
int write_outputs(OutputDir& out, const sim::Scenario& s, const std::vector<sim::RunResult>& runs,
                  report::FigureDrawer& figures) {
  try {
    return stage_and_commit(out, s, runs, figures);
  } catch (const std::exception& e) {
    // Before the commit point nothing in dir changed; commit's own errors say where things are.
    if (out.committing()) throw;
    throw std::runtime_error(std::string(e.what()) + "; nothing replaced: " + out.target() + " holds the output it had before");
  }
}

int stage_and_commit(OutputDir& out, const sim::Scenario& s, const std::vector<sim::RunResult>& runs,
                     report::FigureDrawer& figures) {
  const std::string& dir = out.target();
  out.write("indices.json", report::indices_json(s, runs));
  out.write("table.md", report::markdown_table(s, runs));
  out.write("scenario.yaml", io::dump_scenario(s));
  // The series were streamed into the staging folder during the run (SeriesOutput); the
  // runs hold only their decimated copies, which the figures and report.html draw. Each run's
  // figure was begun when the run ended; now the overlay, and wait for all.
  // Figures: a missing plotting tool is a stated skip; a failed figure is an error.
  const report::FigureResult fig = figures.finish(runs);
  const bool figure_interrupted = fig.signal == SIGINT || fig.signal == SIGTERM;
  if (stop_flag().load() || figure_interrupted) {
    const int sig = stop_flag().load() ? stop_signal() : fig.signal;
    std::cerr << "snarc: interrupted by " << signal_name(sig) << " while writing; nothing replaced: " << dir
              << " holds the output it had before\n";
    return 128 + sig;
  }
  if (fig.failed) {
    std::cerr << "error: figures: " << fig.message << "; nothing replaced: " << dir << " holds the output it had before\n";
    return kOther;
  }
  if (!fig.made) std::cerr << "snarc: figures skipped: " << fig.message << " (the other files are written)\n";
  out.write("report.html", report::html_report(s, runs, report::svg_figures(fig.files)));
  out.commit();
  if (stop_flag().load()) {
    std::cerr << "snarc: interrupted by " << signal_name(stop_signal()) << " after the new output was complete: " << dir
              << " holds it\n";
    return 128 + stop_signal();
  }
  return kOk;
}

}  // namespace

int simulate_and_report(const sim::Scenario& s, const std::string& out_dir, const Options& o) {
  const SeriesOptions so = parse_series_options(o.series, o.series_format, o.series_precision);
  const std::vector<std::string> names = output_names(s, so);
  // Fail on an unusable -o, a too large output or too little disk before spending time simulating.
  if (!out_dir.empty()) {
    OutputDir::check_target(out_dir, names);
    preflight_output(s, out_dir, estimate_series_bytes(s, so));
  }
  print_model_notes(s, std::cerr);

  // Progress only for a person watching a terminal. Signals stop at a sample boundary.
  const SignalDefer defer;
  // The output is staged as soon as the first run starts (the scenario builds by then): the
  // series stream into it as they are produced, so memory stays flat in the run's duration.
  std::unique_ptr<OutputDir> out;
  const auto staging = [&]() -> std::string {
    if (!out) out = std::make_unique<OutputDir>(out_dir, names);
    return out->path();
  };
  // Each run's figure is drawn into the staging folder as soon as the run ends, while the next
  // one simulates (declared after `out`: gone, its gnuplot processes waited for, before it).
  std::unique_ptr<report::FigureDrawer> figures;
  std::function<void(const sim::RunResult&)> draw;
  if (!out_dir.empty())
    draw = [&](const sim::RunResult& r) {
      if (!figures) figures = std::make_unique<report::FigureDrawer>(staging(), s);
      figures->add(r);
    };
  SeriesOutput sink(s, so, out_dir.empty() ? std::function<std::string()>() : std::function<std::string()>(staging), draw);
  sim::RunOptions opt;
  opt.stop = &stop_flag();
  opt.record_series = false;
  opt.sink = &sink;
  opt.vector_step = o.vector_step;
  const bool tty = isatty(2) != 0;
  if (tty) opt.progress = [](double f) { std::fprintf(stderr, "\rsimulating %3.0f%%", 100.0 * f); };
  std::vector<sim::RunResult> runs;
  try {
    runs = sim::simulate_all(s, opt);
    if (!stop_flag().load()) sink.finish();
  } catch (const std::runtime_error& e) {
    // A failed series write: the staging goes with `out`, the folder keeps its old output.
    if (!out) throw;
    throw std::runtime_error(std::string(e.what()) + "; nothing replaced: " + out_dir + " holds the output it had before");
  }
  if (tty) std::fprintf(stderr, "\r               \r");
  if (stop_flag().load()) {
    double t = 0;
    for (const auto& r : runs) t = r.t_end;
    std::cerr << "snarc: interrupted by " << signal_name(stop_signal()) << " at t = " << t << " s of " << s.duration
              << " s (controller " << runs.size() << " of " << s.controllers.size() << "); nothing written"
              << (out_dir.empty() ? "" : ": " + out_dir + " is unchanged") << "\n";
    return 128 + stop_signal();
  }

  // Within 100 columns for any joint count; the full Table I layout goes to table.md.
  std::cout << report::stdout_table(s, runs) << std::flush;
  if (!out_dir.empty()) {
    staging();
    if (!figures) figures = std::make_unique<report::FigureDrawer>(out->path(), s);
    const int code = write_outputs(*out, s, runs, *figures);
    if (code != kOk) return code;
  }

  // A diverged run keeps its results but fails the command; so do runs whose result is
  // not trustworthy (sim::run_verdict).
  int code = kOk;
  for (const auto& r : runs)
    if (!r.completed) {
      std::cerr << "error: controller " << r.controller << ": " << r.error << " (results up to then kept)\n";
      code = kDiverged;
    }
  if (const int v = judge_runs(s, runs); v != kOk && code == kOk) code = v;
  return code;
}

int cmd_run(const Options& o) {
  sim::Scenario s = load(o);
  // --controller keeps only that one.
  if (!o.controller.empty()) {
    std::vector<sim::ControllerSpec> keep;
    std::string names;
    for (const auto& c : s.controllers) {
      if (c.name == o.controller) keep.push_back(c);
      names += (names.empty() ? "" : ", ") + c.name;
    }
    if (keep.empty()) {
      std::cerr << "error: --controller: found '" << o.controller << "', allowed one of " << names << "\n";
      return kBadInput;
    }
    s.controllers = keep;
  }
  return simulate_and_report(s, o.out_dir, o);
}

int cmd_compare(const Options& o) {
  // --list: the embedded scenarios, then the bundled scenario files (with their path).
  if (o.list) {
    for (const auto& b : builtin_scenarios()) std::cout << "builtin:" << b.name << "  (embedded)\n";
    for (const auto& b : bundled_scenarios()) {
      bool embedded = false;
      for (const auto& e : builtin_scenarios()) embedded = embedded || b.name == e.name;
      if (!embedded) std::cout << "builtin:" << b.name << "  " << b.path << "\n";
    }
    return kOk;
  }
  return simulate_and_report(load(o), o.out_dir, o);
}

}  // namespace snarc::app
