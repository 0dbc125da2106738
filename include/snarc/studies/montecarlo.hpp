// Monte Carlo on the studies engine: item k is draw k of the scenario's uncertainty
// (sim::draw_scenario(nominal, seed, k)); every controller runs on it. The aggregate folds the
// records in draw order into per-controller, per-joint streaming summaries, so memory does
// not grow with the number of draws.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "snarc/sim/montecarlo.hpp"
#include "snarc/sim/scenario.hpp"
#include "snarc/studies/aggregate.hpp"
#include "snarc/studies/records.hpp"
#include "snarc/studies/runner.hpp"

namespace snarc::studies {

/// The plan of `runs` draws; `identity_extra` is appended to the identity (e.g. the command).
/// Throws std::invalid_argument for a scenario that cannot be built or runs == 0.
StudyPlan montecarlo_plan(const sim::Scenario& nominal, std::size_t runs, std::uint64_t seed,
                          const std::string& identity_extra = {});

/// Summaries of the five main indices of each controller and joint, and the counters.
class RunAggregate {
 public:
  RunAggregate(const RecordLayout& L);
  void add(const double* rec);
  void reset();
  const RecordLayout& layout() const { return L_; }
  /// Summary of index f (JointField) of controller c, joint j.
  const Summary& at(std::size_t c, std::size_t j, std::size_t f) const { return s_[(c * L_.joints + j) * kJointFields + f]; }
  std::size_t runs() const { return runs_; }
  std::size_t diverged(std::size_t c) const { return div_[c]; }
  std::size_t nonfinite(std::size_t c) const { return nonfinite_[c]; }
  std::size_t unbuildable(std::size_t c) const { return unbuildable_[c]; }
  std::size_t at_limit(std::size_t c) const { return at_limit_[c]; }
  std::size_t verdict_failed(std::size_t c) const { return verdict_[c]; }
  std::size_t failed_items() const { return failed_items_; }  ///< items with any controller failed
  /// sim::Stat of a summary (mean, std, median, p95, worst = max).
  static sim::Stat stat(const Summary& s);
  /// Controller c's counters and per-joint statistics in the report's form, named `name`;
  /// clears `exact` when any of its quantiles came from the sketch.
  sim::ControllerStats controller_stats(std::size_t c, const std::string& name, bool& exact) const;

 private:
  RecordLayout L_;
  std::vector<Summary> s_;
  std::vector<std::size_t> div_, nonfinite_, unbuildable_, at_limit_, verdict_;
  std::size_t runs_ = 0, failed_items_ = 0;
};

/// The Monte Carlo sink: aggregates, and hands each record to `row` (e.g. a CSV writer).
class MonteCarloSink : public Sink {
 public:
  MonteCarloSink(const sim::Scenario& nominal, std::function<void(std::size_t, const double*)> row = {});
  void consume(std::size_t item, const double* record) override;
  const RunAggregate& aggregate() const { return agg_; }
  /// The summary in the report's form.
  sim::MonteCarloResult result() const;

 private:
  std::vector<std::string> names_, types_;
  RunAggregate agg_;
  std::function<void(std::size_t, const double*)> row_;
};

/// Monte Carlo in one call (library use): runs the plan with opt, returns the summary.
sim::MonteCarloResult monte_carlo(const sim::Scenario& nominal, std::size_t runs, std::uint64_t seed,
                                  const StudyOptions& opt = {});

}  // namespace snarc::studies
