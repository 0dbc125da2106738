// snarc montecarlo: every controller on N draws of the scenario's uncertainty; prints the
// summary table, and with -o writes montecarlo.json / .csv / .md and the resolved scenario.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "output_dir.hpp"
#include "snarc/io/scenario_io.hpp"
#include "snarc/report/montecarlo_report.hpp"
#include "snarc/report/report.hpp"
#include "snarc/sim/montecarlo.hpp"

namespace snarc::app {

namespace {

// Every output file into the temporary folder, then into place.
void write_outputs(const std::string& dir, const sim::Scenario& s, const sim::MonteCarloResult& r, std::uint64_t seed,
                   const std::string& table) {
  OutputDir out(dir);
  report::write_file_atomic(out.file("montecarlo.json"), report::montecarlo_json(s, r, seed));
  report::write_file_atomic(out.file("montecarlo.csv"), report::montecarlo_csv(s, r));
  report::write_file_atomic(out.file("montecarlo.md"), table);
  report::write_file_atomic(out.file("scenario.yaml"), io::dump_scenario(s));
  out.commit();
}

}  // namespace

int cmd_montecarlo(const Options& o) {
  const sim::Scenario s = load(o);
  // Fail on an unusable -o before spending time simulating.
  if (!o.out_dir.empty()) OutputDir::check_target(o.out_dir);

  sim::MonteCarloOptions opt;
  opt.runs = static_cast<std::size_t>(o.runs);
  opt.seed = o.seed;
  opt.threads = static_cast<unsigned>(o.threads);
  // Progress only for a person watching a terminal.
  const bool tty = isatty(2) != 0;
  if (tty)
    opt.progress = [](std::size_t done, std::size_t total) {
      std::fprintf(stderr, "\rmonte carlo %zu/%zu runs", done, total);
    };
  const sim::MonteCarloResult r = sim::monte_carlo(s, opt);
  if (tty) std::fprintf(stderr, "\r%40s\r", "");

  const std::string table = report::montecarlo_table(s, r, o.seed);
  std::cout << table << std::flush;
  if (!o.out_dir.empty()) write_outputs(o.out_dir, s, r, o.seed, table);

  // Diverged draws are a result of the study (counted in the summary), not a failure.
  for (const auto& c : r.controllers)
    if (c.diverged > 0)
      std::cerr << "note: controller " << c.name << ": " << c.diverged << " of " << c.runs << " runs diverged\n";
  return kOk;
}

}  // namespace snarc::app
