// snarc sweep: the scenario over cartesian grids of `--set` paths (x optional Monte Carlo draws
// per cell) on the studies engine; prints the table, and with -o writes sweep.csv / .json / .md,
// report.html, the base scenario and heat maps of one index over two swept axes.
#include <iostream>
#include <optional>
#include <string>

#include "commands.hpp"
#include "output_dir.hpp"
#include "study_cli.hpp"
#include "sweep_study.hpp"
#include "snarc/io/scenario_io.hpp"
#include "snarc/report/report.hpp"
#include "snarc/report/paired_report.hpp"
#include "snarc/report/sweep_report.hpp"
#include "snarc/sim/simulator.hpp"
#include "snarc/studies/mpi.hpp"
#include "snarc/studies/paired.hpp"
#include "snarc/studies/sweep.hpp"

namespace snarc::app {

namespace {
// The files a sweep writes (heat maps are heatmap_*.png / .svg, known to OutputDir).
// With a paired comparison (a study file's `compare`) also compare.csv, compare.md, terms.csv.
const std::vector<std::string> kSweepNames{"sweep.csv", "sweep.json", "sweep.md", "scenario.yaml", "report.html",
                                           "compare.csv", "compare.md", "terms.csv"};
}  // namespace

int cmd_sweep(const Options& o) {
  // From --grid/--draws/--seed, or from the study file (--study, --quick).
  const SweepSetup setup = sweep_setup(o);
  studies::SweepSpec spec;
  spec.axes = setup.axes;
  spec.draws = setup.draws;
  spec.seed = setup.seed;
  spec.force = o.force;
  const studies::ScenarioMaker make = [&setup](const std::vector<std::string>& extra) {
    Options c = setup.options;
    c.sets.insert(c.sets.end(), extra.begin(), extra.end());
    sim::Scenario s = load(c);
    keep_controllers(s, setup.controllers, setup.study_file);
    return s;
  };
  // Every path and value is applied to the scenario before any run; the heat map named too.
  const sim::Scenario base = studies::validate_sweep(spec, make);
  if (std::string e = sim::check_scenario(base); !e.empty()) throw std::invalid_argument(e);
  sim::SweepResult shape;
  shape.axes = spec.axes;
  report::HeatmapSpec heat;
  const bool want_heat = !o.heatmap.empty() || spec.axes.size() >= 2;
  if (want_heat) heat = report::parse_heatmap(o.heatmap, shape, base.joints());
  const StudyFolders folders = study_folders(o.out_dir, o.resume_dir, kSweepNames);

  const std::string yaml = io::dump_scenario(base);
  const studies::StudyPlan plan = studies::sweep_plan(spec, make, base, yaml);
  studies::SweepSink sink(spec, make, base);
  // The paired comparison wraps the sweep's sink (same records, same order).
  const bool paired = !setup.reference.empty();
  const std::string u_unit = base.plant.motors_enabled ? "V" : "N m";
  studies::PairedSpec pspec;
  if (paired) {
    pspec.reference = controller_position(base, setup.reference, setup.study_file);
    for (const std::string& n : setup.others) pspec.others.push_back(controller_position(base, n, setup.study_file));
    for (const auto& c : base.controllers) pspec.names.push_back(c.name);
    pspec.tolerance = setup.tolerance;
  }
  std::optional<studies::PairedSink> psink;
  if (paired) psink.emplace(sink, spec, studies::RecordLayout{base.controllers.size(), base.joints()}, pspec, u_unit);
  const studies::StudyOutcome r =
      paired ? run_study("sweep", plan, folders, o.threads, *psink) : run_study("sweep", plan, folders, o.threads, sink);
  if (!r.root) return kOk;
  if (!r.complete) return report_interrupted("sweep", folders, r);

  const sim::SweepResult& res = sink.result();
  const std::string table = report::sweep_table(base, res);
  std::cout << table << std::flush;
  const std::string ptable = paired ? report::paired_table(psink->result(), u_unit) : std::string();
  if (paired) std::cout << "\n" << ptable << std::flush;
  if (!folders.out.empty()) {
    OutputDir out(folders.out, kSweepNames);
    if (paired) {
      report::write_file_atomic(out.file("compare.csv"), report::paired_csv(psink->result()));
      report::write_file_atomic(out.file("compare.md"), ptable);
      report::write_file_atomic(out.file("terms.csv"), report::paired_terms_csv(psink->result(), u_unit));
    }
    report::write_file_atomic(out.file("sweep.csv"), report::sweep_csv(base, res));
    report::write_file_atomic(out.file("sweep.json"), report::sweep_json(base, res));
    report::write_file_atomic(out.file("sweep.md"), table);
    report::write_file_atomic(out.file("scenario.yaml"), yaml);
    report::FigureResult fig;
    if (want_heat) {
      fig = report::sweep_heatmaps(out.path(), base, res, heat);
      if (!fig.message.empty()) std::cerr << "note: " << fig.message << "\n";
    }
    report::write_file_atomic(out.file("report.html"), report::sweep_html(base, res, report::svg_figures(fig.files)));
    out.commit();
    remove_partial(folders);
  }

  std::size_t failed_cells = 0, verdicts = 0;
  for (const sim::SweepRow& row : res.rows) {
    failed_cells += row.controller == 0 && !row.note.empty() ? 1 : 0;
    verdicts += row.stats.verdict_failed;
  }
  if (r.failed > 0) {
    std::cerr << (o.allow_divergence ? "note: " : "error: ") << r.failed << " of " << r.total
              << " runs had a diverged, non-finite, unbuildable or failing-verdict controller (" << failed_cells
              << " cells could not be built; " << verdicts << " controller runs completed with a failing verdict)"
              << (o.allow_divergence ? "\n" : "; exit 3 (--allow-divergence accepts them)\n");
    if (!o.allow_divergence) return kDiverged;
  }
  return kOk;
}

}  // namespace snarc::app
