// The subcommands of the snarc tool and their shared options and exit codes.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "snarc/sim/scenario.hpp"

namespace snarc::app {

/// Process exit codes.
enum Exit : int {
  kOk = 0,
  kOther = 1,     ///< I/O and other errors
  kBadInput = 2,  ///< bad scenario or command line
  kDiverged = 3,  ///< a run diverged (its results up to then are kept)
  kInterrupted = 130,  ///< tune stopped by Ctrl-C (the best so far is written)
};

struct Options {
  std::string scenario;               ///< file; "" = the built-in paper scenario
  std::string out_dir;                ///< -o DIR; "" = no files
  std::vector<std::string> sets;      ///< --set key.path=value
  std::string controller;             ///< run --controller NAME
  bool list = false;                  ///< compare --list
  long long runs = 0;                 ///< montecarlo --runs (>= 1, checked by the parser)
  std::uint64_t seed = 1;             ///< montecarlo --seed
  int threads = 0;                    ///< montecarlo --threads; 0 = all cores
  double max_output = 4e9;            ///< run/compare --max-output, bytes
  bool json = false;                  ///< inspect --json
  std::string model;                  ///< run/compare/show --model FILE: scenario from the model alone
  std::vector<std::string> model_joints;  ///< --joints a,b,...: the model joints --model drives
  std::vector<double> model_torque_limits;  ///< --torque-limits: per driven joint (or one for all), N m or N
  std::string resume_dir;             ///< montecarlo/sweep --resume DIR
  bool allow_divergence = false;      ///< montecarlo/sweep: failed runs exit 0, not 3
  bool vector_step = false;           ///< run/compare: vectorised controller step (sim::RunOptions)
  std::vector<std::string> grids;     ///< sweep --grid path=spec
  long long draws = 0;                ///< sweep --draws per cell
  std::string heatmap;                ///< sweep --heatmap AXIS1,AXIS2,INDEX
  bool force = false;                 ///< sweep --force: more than the maximum of cells
  std::string series = "full";        ///< run/compare --series full|every=K|none
  std::string series_format = "csv.gz";  ///< run/compare --series-format csv|csv.gz
  std::string series_precision = "resolution";  ///< run/compare --series-precision resolution|exact|1..17
  std::string study;                  ///< sweep --study FILE (include/snarc/io/study_io.hpp)
  bool quick = false;                 ///< sweep --quick: the study file's quick version
  bool draws_given = false;           ///< sweep: --draws was on the command line
  bool seed_given = false;            ///< sweep: --seed was on the command line
};

/// Loads the scenario named by o (file, "builtin:<name>" or "" for the built-in one).
/// Throws io::ScenarioError.
sim::Scenario load(const Options& o);

int cmd_run(const Options& o);      ///< snarc run
int cmd_compare(const Options& o);  ///< snarc compare
int cmd_show(const Options& o);     ///< snarc show
int cmd_montecarlo(const Options& o);  ///< snarc montecarlo
int cmd_recover(const Options& o);  ///< snarc recover DIR (out_dir)
int cmd_inspect(const Options& o);  ///< snarc inspect MODEL (o.scenario holds the model path)

/// --model: the scenario built from o.model (docs/mujoco.md "Scenario from a model"); `text`
/// (may be null) receives its YAML. refuse: a failed torque-sufficiency check throws
/// std::invalid_argument (else it is a warning on stderr). Throws io::ScenarioError.
sim::Scenario load_model_scenario(const Options& o, std::string* text, bool refuse);

/// MuJoCo plants: notes on stderr before a run (import rewrites, model damping, passive joints).
void print_model_notes(const sim::Scenario& s, std::ostream& err);
int cmd_sweep(const Options& o);       ///< snarc sweep

/// Simulates s, prints the table, writes -o output; the exit code. The series options are
/// o.series, o.series_format, o.series_precision (apps/snarc/series_output.hpp).
int simulate_and_report(const sim::Scenario& s, const std::string& out_dir, const Options& o);

}  // namespace snarc::app
