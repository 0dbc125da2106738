// The scenario's tune: section (sim::TuneSpec) as tuner options.
#include "snarc/tune/tune.hpp"

namespace snarc::tune {

TuneOptions options_from_spec(const sim::TuneSpec& t) {
  TuneOptions o;
  o.controller = t.controller;
  for (const auto& f : t.fixes) o.fixes.push_back({f.name, f.value, f.where});
  for (const auto& b : t.bounds) o.bounds.push_back({b.name, b.lo, b.hi, b.where});
  o.count_choices = t.count_choices;
  o.objective = t.objective == "task_rms"    ? Objective::TaskRms
                : t.objective == "e_M_after" ? Objective::PeakAfter
                : t.objective == "worst_e_f" ? Objective::WorstFinalError
                : t.objective == "rms_u"     ? Objective::RmsU
                                             : Objective::FinalError;
  o.robust = t.robust == "worst" ? Robust::Worst : Robust::Mean;
  o.weight_rms = t.weight_rms;
  o.weight_tv = t.weight_tv;
  o.settle_time = t.settle;
  o.draws = t.draws;
  o.holdout = t.holdout;
  o.max_evals = t.evals;
  o.max_time_s = t.time;
  o.seed = t.seed;
  o.stability_margin = t.margin;
  o.global = t.global == "esch" ? GlobalAlgo::Esch
             : t.global == "mlsl" ? GlobalAlgo::Mlsl
             : t.global == "none" ? GlobalAlgo::None
                                  : GlobalAlgo::Crs2;
  o.local = t.local == "sbplx" ? LocalAlgo::Sbplx : t.local == "none" ? LocalAlgo::None : LocalAlgo::Bobyqa;
  o.global_fraction = t.global_fraction;
  return o;
}

}  // namespace snarc::tune
