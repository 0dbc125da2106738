// Monte Carlo plan (draw k -> record) and its aggregate sink.
#include "snarc/studies/montecarlo.hpp"

#include <limits>
#include <stdexcept>

#include "snarc/sim/simulator.hpp"

namespace snarc::studies {

namespace {

const char* type_text(sim::ControllerType t) {
  switch (t) {
    case sim::ControllerType::Snarc: return "snarc";
    case sim::ControllerType::Pd: return "pd";
    case sim::ControllerType::ComputedTorque: return "computed_torque";
  }
  return "?";
}

RecordLayout layout_of(const sim::Scenario& s) { return {s.controllers.size(), s.joints()}; }

}  // namespace

StudyPlan montecarlo_plan(const sim::Scenario& nominal, std::size_t runs, std::uint64_t seed,
                          const std::string& identity_extra) {
  if (std::string e = sim::check_scenario(nominal); !e.empty()) throw std::invalid_argument(e);
  if (runs == 0) throw std::invalid_argument("runs: must be >= 1");
  const RecordLayout L = layout_of(nominal);
  StudyPlan p;
  p.items = runs;
  p.record_size = L.size();
  p.compute = [nominal, seed, L](std::size_t k, double* out) {
    simulate_into(sim::draw_scenario(nominal, seed, k), L, out);
  };
  p.failed = [L](const double* r) { return failed_any(L, r); };
  p.identity = "snarc montecarlo v1\nruns " + std::to_string(runs) + "\nseed " + std::to_string(seed) + "\n" +
               identity_extra;
  return p;
}

RunAggregate::RunAggregate(const RecordLayout& L)
    : L_(L), s_(L.controllers * L.joints * kJointFields), div_(L.controllers), nonfinite_(L.controllers),
      unbuildable_(L.controllers), at_limit_(L.controllers), verdict_(L.controllers) {}

void RunAggregate::reset() { *this = RunAggregate(L_); }

void RunAggregate::add(const double* rec) {
  ++runs_;
  failed_items_ += failed_any(L_, rec) ? 1 : 0;
  for (std::size_t c = 0; c < L_.controllers; ++c) {
    const int st = status_of(L_, c, rec);
    div_[c] += st == kDiverged ? 1 : 0;
    unbuildable_[c] += st == kUnbuildable ? 1 : 0;
    const int flags = st != kUnbuildable ? flags_of(L_, c, rec) : 0;
    nonfinite_[c] += (flags & kNonFinite) != 0 ? 1 : 0;
    verdict_[c] += (flags & kBadVerdict) != 0 ? 1 : 0;
    bool limit = false;
    for (std::size_t j = 0; j < L_.joints; ++j) {
      const double* q = rec + L_.joint_at(c, j);
      limit = limit || q[kFracAtLimit] > 0;
      for (std::size_t f = 0; f < kJointFields; ++f) s_[(c * L_.joints + j) * kJointFields + f].add(q[f]);
    }
    at_limit_[c] += limit ? 1 : 0;
  }
}

sim::Stat RunAggregate::stat(const Summary& s) {
  sim::Stat t;
  if (s.count() == 0) {
    // Nothing finite to summarize (every run failed): NaN, shown as null / empty / n/a.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan, nan, nan};
  }
  t.mean = s.mean();
  t.std = s.stddev();
  t.median = s.quantile(0.5);
  t.p95 = s.quantile(0.95);
  t.worst = s.max();
  return t;
}

sim::ControllerStats RunAggregate::controller_stats(std::size_t c, const std::string& name, bool& exact) const {
  sim::ControllerStats cs;
  cs.name = name;
  cs.runs = runs_;
  cs.runs_at_limit = at_limit_[c];
  cs.diverged = div_[c];
  cs.nonfinite = nonfinite_[c];
  cs.unbuildable = unbuildable_[c];
  cs.verdict_failed = verdict_[c];
  for (std::size_t j = 0; j < L_.joints; ++j) {
    const auto st = [&](std::size_t f) {
      exact = exact && at(c, j, f).exact();
      return stat(at(c, j, f));
    };
    cs.joints.push_back({st(kRmsE), st(kRmsU), st(kEM), st(kEF), st(kUPeakCmd)});
  }
  return cs;
}

MonteCarloSink::MonteCarloSink(const sim::Scenario& nominal, std::function<void(std::size_t, const double*)> row)
    : agg_(layout_of(nominal)), row_(std::move(row)) {
  for (const auto& c : nominal.controllers) {
    names_.push_back(c.name);
    types_.push_back(type_text(c.type));
  }
}

void MonteCarloSink::consume(std::size_t item, const double* record) {
  agg_.add(record);
  if (row_) row_(item, record);
}

sim::MonteCarloResult MonteCarloSink::result() const {
  sim::MonteCarloResult r;
  r.runs = agg_.runs();
  r.types = types_;
  const RecordLayout& L = agg_.layout();
  for (std::size_t c = 0; c < L.controllers; ++c) r.controllers.push_back(agg_.controller_stats(c, names_[c], r.exact_quantiles));
  return r;
}

sim::MonteCarloResult monte_carlo(const sim::Scenario& nominal, std::size_t runs, std::uint64_t seed,
                                  const StudyOptions& opt) {
  const StudyPlan plan = montecarlo_plan(nominal, runs, seed);
  MonteCarloSink sink(nominal);
  run(plan, opt, sink);
  return sink.result();
}

}  // namespace snarc::studies
