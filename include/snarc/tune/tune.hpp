// snarc::tune: finds the gains, saturation levels, actuator-budget split and network design of
// one snarc controller of a scenario, under the actuator limit, robustly over draws of the
// scenario's uncertainty, with NLopt (a global stage, then a local one). No I/O inside: the
// caller gives a Scenario and TuneOptions and gets a TuneResult (history, best, tuned scenario,
// held-out re-check). docs/tuning.md describes the parameter space, constraints and objective.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "snarc/sim/montecarlo.hpp"
#include "snarc/sim/results.hpp"
#include "snarc/sim/scenario.hpp"

namespace snarc::tune {

enum class Scale { Linear, Log };

/// One decision variable of the search, in physical units. Free variables are searched on
/// [lo, hi] (on a log scale when scale is Log); a fixed one keeps `value`. `choices` non-empty:
/// a discrete set (the network width l), searched by index.
struct Variable {
  std::string name;        ///< e.g. "K1[0]", "kd[1]", "share_fb[1]", "count"
  std::string family;      ///< "K1", "kd", ...: the name without the joint index
  double lo = 0, hi = 0;   ///< bounds (physical units)
  double vlo = 0, vhi = 0; ///< validity: any value outside is refused
  double value = 0;        ///< start value (fixed: the value used)
  bool fixed = false;
  Scale scale = Scale::Linear;
  std::vector<double> choices;
  /// Searched as (start value) x one factor its whole family shares (TuneOptions::tie): the
  /// bounds are start x [f_lo, f_hi], the same f_lo, f_hi for every tied joint of the family.
  bool tied = false;
};

/// "--bound Lambda=5:100" (all joints) or "--bound Lambda[1]=5:100". Frees a default-fixed variable.
struct Bound {
  std::string name;
  double lo = 0, hi = 0;
  std::string where = {};  ///< where it was given, for messages ("" = "--bound NAME=LO:HI")
};

/// "--fix kd=30" (all joints of a per-joint family, or one with "K1[0]").
struct Fix {
  std::string name;
  double value = 0;
  std::string where = {};  ///< where it was given, for messages ("" = "--fix NAME=VALUE")
};

/// The first term of the objective (each relative to the start candidate's value).
enum class Objective {
  FinalError,  ///< max over joints of e_f / e_f(start)   (default)
  WorstFinalError,  ///< max over joints of e_f / (max over joints of e_f(start)): the worst joint alone
  TaskRms,     ///< task-space rms error / that of the start (planar arms)
  PeakAfter,   ///< max over joints of max|e| after settle_time / that of the start
  RmsU,        ///< max over joints of rms(u) / that of the start
};
enum class Robust { Mean, Worst };
enum class GlobalAlgo { Crs2, Esch, Mlsl, None };
enum class LocalAlgo { Bobyqa, Sbplx, None };

/// Indices of one candidate, aggregated over the search draws (mean or worst, as robust).
struct Evaluation {
  std::size_t index = 0;
  std::string stage;             ///< "start", "global", "local"
  std::vector<double> u;         ///< normalized coordinates of the free variables (0..1)
  std::vector<double> values;    ///< physical value of every variable (TuneResult::space order)
  std::vector<double> M, w_bar;  ///< derived per joint: feedback bound M_i, projection bound
  double alpha_bar = 0;          ///< derived
  double sigma_sup = 0;          ///< sup ||sigma(x_d)|| the certificate used (1-norm for Box)
  std::vector<double> bound;     ///< certified output bound per joint (output units)
  bool rejected = false;         ///< failed validation: never simulated
  std::string reason;            ///< why rejected
  double objective = 0;          ///< rejected: kRejectedObjective
  std::vector<double> e_f, rms_e, e_M, rms_u, tv;  ///< per joint, mean over the draws
  double task_rms_mm = 0;
  std::size_t diverged = 0;      ///< draws that diverged
};

/// The families tied when TuneOptions::tie is unset and the arm has 3 or more joints.
inline const std::vector<std::string> kAutoTie{"K1", "Lambda", "Gamma_W", "share_fb"};

/// The tie when TuneOptions::tie is unset: kd on every arm (the paper's scalar k_d, searched as
/// that one scalar), plus kAutoTie on 3 or more joints.
inline std::vector<std::string> default_tie(std::size_t joints) {
  std::vector<std::string> t = joints >= 3 ? kAutoTie : std::vector<std::string>{};
  t.push_back("kd");
  return t;
}

/// Objective value given to the optimiser for a rejected candidate / a diverged draw.
inline constexpr double kRejectedObjective = 1e4;
inline constexpr double kDivergedObjective = 1e3;

/// What tune() reports after each evaluation (from the calling thread).
struct Progress {
  std::size_t evals = 0, simulated = 0, rejected = 0, max_evals = 0;
  double best = 0;                 ///< best objective so far
  std::vector<double> best_e_f;    ///< its e_f per joint (rad)
  double elapsed_s = 0, max_time_s = 0;
  std::string stage;
};

struct TuneOptions {
  std::string controller;          ///< name of the snarc controller; "" = the first snarc one
  std::vector<Bound> bounds;
  std::vector<Fix> fixes;
  std::vector<double> count_choices;  ///< allowed network widths l; empty = l fixed at the start's
  /// Per-joint families searched as one common factor on the start's per-joint values ("K1",
  /// "Lambda", ...): one search coordinate per family instead of one per joint. A joint with its
  /// own --bound or --fix (NAME[j]) is searched or fixed alone. Unset: default_tie(joints)
  /// (kd, plus kAutoTie on 3 or more joints); an empty list ties nothing.
  std::optional<std::vector<std::string>> tie;
  Objective objective = Objective::FinalError;
  double weight_rms = 0.2;         ///< weight of mean_j rms(e_j)/rms(e_j)(start)
  double weight_tv = 0.05;         ///< weight of mean_j TV(u_j)/TV(u_j)(start)
  double settle_time = 1.0;        ///< s, for Objective::PeakAfter
  std::size_t draws = 4;           ///< K draws of the uncertainty per candidate (>= 1)
  std::size_t holdout = 8;         ///< held-out draws for the re-check (0: none)
  Robust robust = Robust::Mean;
  std::uint64_t seed = 1;          ///< seeds the draws and the optimiser
  unsigned threads = 0;            ///< draws simulated in parallel; 0 = all hardware threads
  std::size_t max_evals = 200;     ///< evaluations (simulated + rejected), start included
  double max_time_s = 0;           ///< wall-clock budget, s; 0 = none
  double global_fraction = 0.6;    ///< share of max_evals (and of max_time_s) for the global stage
  GlobalAlgo global = GlobalAlgo::Crs2;
  LocalAlgo local = LocalAlgo::Bobyqa;
  double stability_margin = 0.5;   ///< sampled-time rule: Ts * max(k_d,i, Lambda_i) <= this
  /// Evaluations of an earlier run with the same options (resume): replayed instead of
  /// simulated while the optimiser asks for the same points.
  std::vector<Evaluation> replay;
  std::function<void(const Progress&)> progress;
  const std::atomic<bool>* stop = nullptr;  ///< set to stop cleanly (the best so far is kept)
  /// Test hook: called with every candidate scenario right before its draws are simulated.
  std::function<void(const sim::Scenario&)> on_simulate;

  /// "" when the options are usable (not the bounds: those are checked against the scenario).
  std::string validate() const;
  /// A canonical text of everything that determines the search path (not threads, not the
  /// budget of time); equal for runs that must give equal histories.
  std::string fingerprint() const;
};

/// Aggregates of one candidate over a set of draws, per joint.
struct DrawStats {
  std::vector<sim::JointStats> joints;
  sim::Stat task_rms_mm;
  std::size_t runs = 0, diverged = 0, clamped = 0;
};

struct TuneResult {
  std::string controller;          ///< tuned controller's name
  std::size_t controller_index = 0;
  std::vector<Variable> space;     ///< every variable, with the bounds in effect
  std::vector<Evaluation> history; ///< every evaluation, in order
  std::size_t best = 0;            ///< index into history
  std::size_t simulated = 0, rejected = 0;
  std::map<std::string, std::size_t> reject_reasons;  ///< first words of the reason -> count
  std::string stop_reason;         ///< "evals", "time", "stopped", "converged", "nothing free"
  bool stopped = false;            ///< ended by the stop flag
  double wall_s = 0, cpu_s = 0;    ///< of the search (process CPU time, all threads)
  std::vector<double> best_objective_at;  ///< after each evaluation: best so far
  std::vector<double> elapsed_at;         ///< after each evaluation: wall seconds (not in history)
  sim::Scenario tuned;             ///< the input scenario with the tuned controller replaced
  sim::RunResult start_nominal, tuned_nominal;  ///< on the nominal scenario (series recorded)
  DrawStats start_search, tuned_search;         ///< on the search draws
  DrawStats start_holdout, tuned_holdout;       ///< on the held-out draws (never searched)
};

/// Options from a scenario's tune: section (sim::TuneSpec; defaults equal TuneOptions').
TuneOptions options_from_spec(const sim::TuneSpec& t);

/// The search coordinates of a space: for each, the indices of the variables it sets (one free
/// variable, or every tied variable of a family), in the order of their first variable.
std::vector<std::vector<std::size_t>> coordinates(const std::vector<Variable>& space);

/// The parameter space for controller `index` of s under `opt` (bounds and fixes applied).
/// Throws std::invalid_argument naming the variable, the value and the allowed range.
std::vector<Variable> make_space(const sim::Scenario& s, std::size_t index, const TuneOptions& opt);

/// Index of the controller to tune (opt.controller, or the first snarc one). Throws
/// std::invalid_argument when there is none or it is not a snarc controller.
std::size_t find_controller(const sim::Scenario& s, const std::string& name);

/// Runs the search. Throws std::invalid_argument for bad options, bounds or scenario.
TuneResult tune(const sim::Scenario& s, const TuneOptions& opt);

/// history.csv text: a comment line "# snarc tune history v1; <fingerprint>", a header, one row
/// per evaluation (values printed with 17 significant digits: they read back exactly).
std::string history_csv(const TuneResult& r, const std::string& fingerprint);

/// Parses history_csv() text back into evaluations for TuneOptions::replay. Throws
/// std::invalid_argument when the text is malformed or its fingerprint differs from the given one.
std::vector<Evaluation> parse_history_csv(const std::string& text, const std::string& fingerprint,
                                          std::size_t joints);

}  // namespace snarc::tune
