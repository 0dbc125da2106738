// snarc montecarlo: every controller on N draws of the scenario's uncertainty, on the studies
// engine (threads, MPI ranks under mpirun); prints the summary table, and with -o writes
// montecarlo.json / .csv / .md, report.html and the resolved scenario. The CSV streams into DIR.partial
// beside the checkpoint while the study runs; nothing is held per draw in memory.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "output_dir.hpp"
#include "study_cli.hpp"
#include "snarc/io/scenario_io.hpp"
#include "snarc/report/montecarlo_report.hpp"
#include "snarc/report/report.hpp"
#include "snarc/studies/montecarlo.hpp"
#include "snarc/studies/mpi.hpp"

namespace snarc::app {

namespace {

const std::vector<std::string> kNames{"montecarlo.json", "montecarlo.csv", "montecarlo.md", "scenario.yaml",
                                      "report.html"};

}  // namespace

int cmd_montecarlo(const Options& o) {
  const sim::Scenario s = load(o);
  // Fail on an unusable -o / --resume before spending time simulating.
  const StudyFolders folders = study_folders(o.out_dir, o.resume_dir, kNames);
  const std::string yaml = io::dump_scenario(s);
  const studies::StudyPlan plan = studies::montecarlo_plan(s, static_cast<std::size_t>(o.runs), o.seed, yaml);
  const studies::RecordLayout L{s.controllers.size(), s.joints()};

  // Each folded draw: its CSV lines into the working folder.
  std::unique_ptr<StreamFile> csv;
  if (studies::mpi::is_root() && !folders.out.empty()) {
    csv = std::make_unique<StreamFile>(folders.partial + "/montecarlo.csv");
    csv->write(report::montecarlo_csv_header(s));
  }
  std::string line;
  studies::MonteCarloSink sink(s, [&](std::size_t k, const double* rec) {
    if (!csv) return;
    line.clear();
    for (std::size_t c = 0; c < L.controllers; ++c)
      for (std::size_t j = 0; j < L.joints; ++j)
        report::append_montecarlo_csv_row(line, k, s.controllers[c].name, j, rec + L.joint_at(c, j),
                                          studies::status_of(L, c, rec) == studies::kCompleted, rec[L.at(c) + 2]);
    csv->write(line);
  });

  const studies::StudyOutcome r = run_study("montecarlo", plan, folders, o.threads, sink);
  if (!r.root) return kOk;
  if (!r.complete) return report_interrupted("montecarlo", folders, r);

  const sim::MonteCarloResult res = sink.result();
  const std::string table = report::montecarlo_table(s, res, o.seed);
  std::cout << table << std::flush;
  if (!folders.out.empty()) {
    csv->close();
    OutputDir out(folders.out, kNames);
    std::filesystem::rename(csv->path(), out.file("montecarlo.csv"));
    report::write_file_atomic(out.file("montecarlo.json"), report::montecarlo_json(s, res, o.seed));
    report::write_file_atomic(out.file("montecarlo.md"), table);
    report::write_file_atomic(out.file("report.html"), report::montecarlo_html(s, res, o.seed));
    report::write_file_atomic(out.file("scenario.yaml"), yaml);
    out.commit();
    remove_partial(folders);
  }

  // A diverged, non-finite or untrustworthy run fails the study unless the caller accepts it.
  std::size_t failed = 0;
  for (const auto& c : res.controllers) {
    const std::size_t n = c.diverged + c.nonfinite + c.unbuildable + c.verdict_failed;
    failed += n;
    if (n > 0)
      std::cerr << (o.allow_divergence ? "note" : "error") << ": controller " << c.name << ": " << c.diverged << " of "
                << c.runs << " runs diverged, " << c.nonfinite << " non-finite, " << c.unbuildable << " unbuildable, "
                << c.verdict_failed << " completed with a failing verdict\n";
  }
  if (failed > 0 && !o.allow_divergence) {
    std::cerr << "error: " << r.failed << " of " << r.total
              << " draws had a failed run (exit 3; --allow-divergence accepts them)\n";
    return kDiverged;
  }
  return kOk;
}

}  // namespace snarc::app
