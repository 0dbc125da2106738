// The tuner's search: candidates checked before simulation, draws simulated in parallel,
// the robust objective, NLopt's global then local stage, replay of an earlier history, the
// final re-check on the nominal scenario and on held-out draws.
#include "snarc/tune/tune.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "snarc/sim/simulator.hpp"
#include "snarc/tune/variables.hpp"
#include "space.hpp"

namespace snarc::tune {

std::string TuneOptions::validate() const {
  auto bad_num = [](double x) { return !std::isfinite(x) || x < 0; };
  if (draws < 1) return "--draws: must be >= 1";
  if (max_evals < 1) return "--evals: must be >= 1";
  if (bad_num(weight_rms)) return "--weight-rms: must be a finite number >= 0";
  if (bad_num(weight_tv)) return "--weight-tv: must be a finite number >= 0";
  if (bad_num(settle_time)) return "--settle: must be a finite time >= 0 (s)";
  if (bad_num(max_time_s)) return "--time: must be a finite time >= 0 (s)";
  if (!(global_fraction >= 0 && global_fraction <= 1)) return "global_fraction: must be in [0, 1]";
  if (!(stability_margin > 0 && stability_margin < 2))
    return "--margin: must be in (0, 2) (forward Euler of the observer is unstable at Ts * gain >= 2)";
  for (const std::string& t : tie.value_or(std::vector<std::string>{})) {
    const vars::Family* f = vars::find_family(t);
    if (!f || !f->per_joint)
      return "--tie " + t + ": not a per-joint parameter (allowed: K1, Lambda, kd, Gamma_W, err_M, err_knee, ctl_knee, share_fb)";
  }
  return "";
}

std::string TuneOptions::fingerprint() const {
  std::ostringstream o;
  o.precision(17);
  o << "controller=" << controller << ";objective=" << static_cast<int>(objective) << ";w_rms=" << weight_rms
    << ";w_tv=" << weight_tv << ";settle=" << settle_time << ";draws=" << draws << ";holdout=" << holdout
    << ";robust=" << static_cast<int>(robust) << ";seed=" << seed << ";evals=" << max_evals
    << ";global_fraction=" << global_fraction << ";global=" << static_cast<int>(global)
    << ";local=" << static_cast<int>(local) << ";margin=" << stability_margin << ";bounds=";
  for (const Bound& b : bounds) o << b.name << "=" << b.lo << ":" << b.hi << ",";
  o << ";fixes=";
  for (const Fix& f : fixes) o << f.name << "=" << f.value << ",";
  o << ";choices=";
  for (double c : count_choices) o << c << ",";
  // Absent when unset (the default follows from the scenario, which the caller hashes).
  if (tie) o << ";tie=" << (tie->empty() ? "none" : "");
  for (const std::string& t : tie.value_or(std::vector<std::string>{})) o << t << ",";
  return o.str();
}

namespace {

using Clock = std::chrono::steady_clock;

// Runs the tuned controller with `spec` on every draw, in parallel; slot k holds draw k.
std::vector<sim::RunResult> run_draws(const std::vector<sim::Scenario>& draws, const sim::SnarcSpec& spec,
                                      unsigned threads, bool series) {
  std::vector<sim::RunResult> out(draws.size());
  sim::RunOptions ro;
  ro.record_series = series;
  std::atomic<std::size_t> next{0};
  auto work = [&]() {
    for (std::size_t k = next++; k < draws.size(); k = next++) {
      sim::Scenario d = draws[k];
      d.controllers[0].snarc = spec;
      try {
        out[k] = sim::simulate(d, 0, ro);
      } catch (const std::exception& e) {
        out[k].completed = false;
        out[k].error = e.what();
        out[k].joints.assign(d.joints(), sim::JointIndices{});
      }
    }
  };
  const unsigned t = static_cast<unsigned>(std::min<std::size_t>(threads, draws.size()));
  std::vector<std::thread> pool;
  for (unsigned i = 1; i < t; ++i) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  return out;
}

// max |e_j| for t >= settle (needs the series).
std::vector<double> peak_after(const sim::RunResult& r, double settle) {
  const std::size_t n = r.joints.size();
  std::vector<double> m(n, 0.0);
  const auto& sr = r.series;
  for (std::size_t k = 0; k < sr.t.size(); ++k)
    if (sr.t[k] >= settle)
      for (std::size_t j = 0; j < n; ++j) m[j] = std::fmax(m[j], std::fabs(sr.e[k * n + j]));
  return m;
}

// The start candidate's values that every objective term is relative to.
struct Reference {
  std::vector<double> e_f, rms_e, tv, peak, rms_u;
  double task = 1;
};

double safe(double x) { return x > 1e-15 ? x : 1e-15; }

DrawStats draw_stats(const std::vector<sim::RunResult>& runs) {
  DrawStats d;
  d.runs = runs.size();
  if (runs.empty()) return d;
  const std::size_t n = runs[0].joints.size();
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<double> a, b, m, f, p;
    for (const auto& r : runs) {
      a.push_back(r.joints[j].rms_e);
      b.push_back(r.joints[j].rms_u);
      m.push_back(r.joints[j].e_M);
      f.push_back(r.joints[j].e_f);
      p.push_back(r.joints[j].u_peak_cmd);
    }
    d.joints.push_back({sim::summarize(a), sim::summarize(b), sim::summarize(m), sim::summarize(f), sim::summarize(p)});
  }
  std::vector<double> task;
  for (const auto& r : runs) {
    task.push_back(r.task_rms_mm);
    d.diverged += r.completed ? 0 : 1;
    d.clamped += r.clamp_count > 0 ? 1 : 0;
  }
  d.task_rms_mm = sim::summarize(task);
  return d;
}

// Everything one search carries between NLopt callbacks.
struct Search {
  const TuneOptions* opt = nullptr;
  const sim::Scenario* single = nullptr;
  std::vector<sim::Scenario> draws;
  unsigned threads = 1;
  TuneResult* res = nullptr;
  Reference ref;
  std::vector<std::vector<std::size_t>> coords;  // per search coordinate: the variables it sets
  std::map<std::vector<double>, double> memo;  // objective of points already evaluated
  detail::SupCache sups;
  std::string stage;
  Clock::time_point t0;
  std::size_t replay_pos = 0;
  std::size_t stage_end = 0;   // the stage ends when the history reaches this size
  std::size_t memo_hits = 0;
  bool stage_full = false;     // the stage ended on its budget (not on its own criteria)
  std::string stop_reason, error;

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0).count(); }

  std::vector<double> values_at(const std::vector<double>& u) const {
    std::vector<double> v;
    for (const Variable& x : res->space) v.push_back(x.value);
    for (std::size_t k = 0; k < coords.size(); ++k)
      for (std::size_t i : coords[k]) v[i] = detail::from_unit(res->space[i], u[k]);
    return v;
  }

  // Objective of one draw's run, relative to the start.
  double draw_objective(const sim::RunResult& r) const {
    if (!r.completed || !r.estimates_finite) return kDivergedObjective;
    const std::size_t n = r.joints.size();
    double primary = 0, rms = 0, tv = 0;
    switch (opt->objective) {
      case Objective::FinalError:
        for (std::size_t j = 0; j < n; ++j) primary = std::fmax(primary, r.joints[j].e_f / safe(ref.e_f[j]));
        break;
      case Objective::WorstFinalError: {
        double worst_start = 0;
        for (std::size_t j = 0; j < n; ++j) {
          primary = std::fmax(primary, r.joints[j].e_f);
          worst_start = std::fmax(worst_start, ref.e_f[j]);
        }
        primary /= safe(worst_start);
        break;
      }
      case Objective::TaskRms: primary = r.task_rms_mm / safe(ref.task); break;
      case Objective::PeakAfter: {
        const auto p = peak_after(r, opt->settle_time);
        for (std::size_t j = 0; j < n; ++j) primary = std::fmax(primary, p[j] / safe(ref.peak[j]));
        break;
      }
      case Objective::RmsU:
        for (std::size_t j = 0; j < n; ++j) primary = std::fmax(primary, r.joints[j].rms_u / safe(ref.rms_u[j]));
        break;
    }
    for (std::size_t j = 0; j < n; ++j) {
      rms += r.joints[j].rms_e / safe(ref.rms_e[j]);
      tv += r.joints[j].tv_per_s / safe(ref.tv[j]);
    }
    return primary + opt->weight_rms * rms / static_cast<double>(n) + opt->weight_tv * tv / static_cast<double>(n);
  }

  // Mean indices over the draws and the robust objective.
  void score(const std::vector<sim::RunResult>& runs, Evaluation& ev) const {
    const std::size_t n = single->joints();
    ev.e_f.assign(n, 0);
    ev.rms_e.assign(n, 0);
    ev.e_M.assign(n, 0);
    ev.rms_u.assign(n, 0);
    ev.tv.assign(n, 0);
    ev.task_rms_mm = 0;
    ev.diverged = 0;
    const double k = static_cast<double>(runs.size());
    double mean = 0, worst = 0;
    for (const auto& r : runs) {
      for (std::size_t j = 0; j < n; ++j) {
        ev.e_f[j] += r.joints[j].e_f / k;
        ev.rms_e[j] += r.joints[j].rms_e / k;
        ev.e_M[j] += r.joints[j].e_M / k;
        ev.rms_u[j] += r.joints[j].rms_u / k;
        ev.tv[j] += r.joints[j].tv_per_s / k;
      }
      ev.task_rms_mm += r.task_rms_mm / k;
      ev.diverged += r.completed ? 0 : 1;
      if (!r.certified_bound.empty()) ev.bound = r.certified_bound;
      const double j = draw_objective(r);
      mean += j / k;
      worst = std::fmax(worst, j);
    }
    ev.objective = opt->robust == Robust::Mean ? mean : worst;
  }

  // Appends an evaluation, keeps the best, reports progress.
  void record(Evaluation ev) {
    ev.index = res->history.size();
    ev.stage = stage;
    if (ev.rejected) {
      ++res->rejected;
      std::string key = ev.reason.substr(0, ev.reason.find_first_of(":=0123456789"));
      while (!key.empty() && key.back() == ' ') key.pop_back();
      ++res->reject_reasons[key];
    } else {
      ++res->simulated;
    }
    res->history.push_back(ev);
    const Evaluation& b = res->history[res->best];
    if (!ev.rejected && (b.rejected || ev.objective < b.objective)) res->best = ev.index;
    res->best_objective_at.push_back(res->history[res->best].objective);
    res->elapsed_at.push_back(elapsed());
    if (opt->progress) {
      Progress p;
      p.evals = res->history.size();
      p.simulated = res->simulated;
      p.rejected = res->rejected;
      p.max_evals = opt->max_evals;
      p.best = res->history[res->best].objective;
      p.best_e_f = res->history[res->best].e_f;
      p.elapsed_s = elapsed();
      p.max_time_s = opt->max_time_s;
      p.stage = stage;
      opt->progress(p);
    }
  }

  // Evaluation of a candidate: validated first, simulated only when it passes.
  Evaluation evaluate(const std::vector<double>& u) {
    Evaluation ev;
    ev.u = u;
    ev.values = values_at(u);
    sim::SnarcSpec spec;
    std::string why = detail::apply(*single, res->space, ev.values, opt->stability_margin, spec, ev, true, &sups);
    sim::Scenario cand = *single;
    cand.controllers[0].snarc = spec;
    if (why.empty()) why = sim::check_scenario(cand);
    if (!why.empty()) {
      ev.rejected = true;
      ev.reason = why;
      ev.objective = kRejectedObjective;
      return ev;
    }
    if (opt->on_simulate) opt->on_simulate(cand);
    score(run_draws(draws, spec, threads, opt->objective == Objective::PeakAfter), ev);
    return ev;
  }

  // The NLopt objective: budget and stop checks, memo, replay, evaluation.
  double operator()(const std::vector<double>& u) {
    if (auto it = memo.find(u); it != memo.end()) {
      // A point asked again costs nothing; a stage that only repeats itself is ended.
      if (++memo_hits > 10 * opt->max_evals + 100) {
        stage_full = true;
        throw nlopt::forced_stop();
      }
      return it->second;
    }
    const bool stage_time_up = stage == "global" && opt->max_time_s > 0 && elapsed() >= opt->global_fraction * opt->max_time_s;
    if ((res->history.size() >= stage_end || stage_time_up) && res->history.size() < opt->max_evals) {
      stage_full = true;
      throw nlopt::forced_stop();
    }
    if (opt->stop && opt->stop->load()) stop_reason = "stopped";
    else if (res->history.size() >= opt->max_evals) stop_reason = "evals";
    else if (opt->max_time_s > 0 && elapsed() >= opt->max_time_s) stop_reason = "time";
    if (!stop_reason.empty()) throw nlopt::forced_stop();
    Evaluation ev;
    if (replay_pos < opt->replay.size()) {
      const Evaluation& old = opt->replay[replay_pos];
      if (old.u != u || old.stage != stage) {
        error = "resume: evaluation " + std::to_string(replay_pos) +
                " of the history differs from this run's (different options, scenario or build)";
        throw nlopt::forced_stop();
      }
      ev = old;
      ++replay_pos;
    } else {
      ev = evaluate(u);
    }
    memo[u] = ev.objective;
    record(ev);
    return ev.objective;
  }
};

double nlopt_objective(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  return (*static_cast<Search*>(data))(x);
}

// One NLopt stage from x; returns false when the search must end (stop, budget, error).
void run_stage(Search& st, nlopt::algorithm alg, std::size_t evals, std::vector<double>& x, bool local) {
  const unsigned d = static_cast<unsigned>(x.size());
  nlopt::opt o(alg, d);
  o.set_lower_bounds(std::vector<double>(d, 0.0));
  o.set_upper_bounds(std::vector<double>(d, 1.0));
  o.set_min_objective(nlopt_objective, &st);
  st.stage_end = st.res->history.size() + evals;
  st.stage_full = false;
  nlopt::opt sub(nlopt::LN_BOBYQA, d);
  if (local) {
    o.set_xtol_rel(1e-5);
    o.set_ftol_rel(1e-6);
    o.set_initial_step(std::vector<double>(d, 0.1));
  } else if (alg == nlopt::GN_CRS2_LM || alg == nlopt::GN_ESCH) {
    o.set_population(static_cast<unsigned>(std::clamp<std::size_t>(evals / 4, d + 2, 10 * (d + 1))));
  } else if (alg == nlopt::GN_MLSL_LDS) {
    sub.set_xtol_rel(1e-3);
    sub.set_maxeval(static_cast<int>(std::max<std::size_t>(10, evals / 8)));
    sub.set_lower_bounds(std::vector<double>(d, 0.0));
    sub.set_upper_bounds(std::vector<double>(d, 1.0));
    o.set_local_optimizer(sub);
  }
  nlopt::srand(st.opt->seed);
  double f = 0;
  try {
    o.optimize(x, f);
  } catch (const nlopt::forced_stop&) {
  } catch (const std::exception&) {
    // NLopt's own failures (round-off, invalid step) end the stage, not the search.
  }
}

}  // namespace

TuneResult tune(const sim::Scenario& s, const TuneOptions& opt) {
  if (std::string e = opt.validate(); !e.empty()) throw std::invalid_argument(e);
  if (std::string e = sim::check_scenario(s); !e.empty()) throw std::invalid_argument(e);
  TuneResult res;
  res.controller_index = find_controller(s, opt.controller);
  res.controller = s.controllers[res.controller_index].name;
  res.space = make_space(s, res.controller_index, opt);
  const clock_t c0 = std::clock();

  Search st;
  st.opt = &opt;
  st.res = &res;
  st.t0 = Clock::now();
  sim::Scenario single = s;
  single.controllers = {s.controllers[res.controller_index]};
  st.single = &single;
  st.threads = opt.threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : opt.threads;
  for (std::size_t k = 0; k < opt.draws; ++k) st.draws.push_back(sim::draw_scenario(single, opt.seed, k));
  st.coords = coordinates(res.space);
  std::vector<double> x0;
  for (const auto& c : st.coords) x0.push_back(detail::to_unit(res.space[c[0]], res.space[c[0]].value));

  // Evaluation 0: the start controller exactly as given; the objective is relative to it.
  {
    st.stage = "start";
    Evaluation ev;
    ev.u = x0;
    for (const Variable& v : res.space) ev.values.push_back(v.value);
    sim::SnarcSpec spec;
    if (std::string why = detail::apply(single, res.space, ev.values, opt.stability_margin, spec, ev, false);
        !why.empty())
      throw std::invalid_argument("the start controller " + res.controller + ": " + why +
                                  " (change it, or widen --margin)");
    if (opt.on_simulate) opt.on_simulate(single);
    const auto runs = run_draws(st.draws, spec, st.threads, opt.objective == Objective::PeakAfter);
    const std::size_t n = s.joints();
    st.ref.e_f.assign(n, 0);
    st.ref.rms_e.assign(n, 0);
    st.ref.tv.assign(n, 0);
    st.ref.peak.assign(n, 0);
    st.ref.rms_u.assign(n, 0);
    st.ref.task = 0;
    const double k = static_cast<double>(runs.size());
    for (const auto& r : runs) {
      const auto p = opt.objective == Objective::PeakAfter ? peak_after(r, opt.settle_time) : std::vector<double>(n, 0);
      for (std::size_t j = 0; j < n; ++j) {
        st.ref.e_f[j] += r.joints[j].e_f / k;
        st.ref.rms_e[j] += r.joints[j].rms_e / k;
        st.ref.tv[j] += r.joints[j].tv_per_s / k;
        st.ref.peak[j] += p[j] / k;
        st.ref.rms_u[j] += r.joints[j].rms_u / k;
      }
      st.ref.task += r.task_rms_mm / k;
    }
    if (opt.objective == Objective::TaskRms && !runs[0].has_task)
      throw std::invalid_argument("--objective task_rms: the scenario has no task space (planar 2-link arms only)");
    st.score(runs, ev);
    if (!opt.replay.empty()) {
      if (opt.replay[0].stage != "start" || opt.replay[0].objective != ev.objective)
        throw std::invalid_argument("resume: the history's start evaluation differs from this run's (different scenario, options or build)");
      st.replay_pos = 1;
      ev = opt.replay[0];
    }
    st.memo[x0] = ev.objective;
    st.record(ev);
  }

  // Global stage, then the local one from the best point so far.
  const std::size_t budget = opt.max_evals > 1 ? opt.max_evals - 1 : 0;
  std::vector<double> x = x0;
  if (st.coords.empty()) {
    st.stop_reason = "nothing free";
  } else {
    const std::size_t g_evals = static_cast<std::size_t>(std::floor(opt.global_fraction * static_cast<double>(budget)));
    if (opt.global != GlobalAlgo::None && g_evals > 0) {
      st.stage = "global";
      const nlopt::algorithm alg = opt.global == GlobalAlgo::Crs2   ? nlopt::GN_CRS2_LM
                                   : opt.global == GlobalAlgo::Esch ? nlopt::GN_ESCH
                                                                    : nlopt::GN_MLSL_LDS;
      run_stage(st, alg, g_evals, x, false);
    }
    if (st.stop_reason.empty() && st.error.empty() && opt.local != LocalAlgo::None) {
      st.stage = "local";
      const std::size_t done = res.history.size();
      const std::size_t left = opt.max_evals > done ? opt.max_evals - done : 0;
      x = res.history[res.best].u;
      if (left > 0) run_stage(st, opt.local == LocalAlgo::Bobyqa ? nlopt::LN_BOBYQA : nlopt::LN_SBPLX, left, x, true);
      if (st.stop_reason.empty()) st.stop_reason = res.history.size() >= opt.max_evals || st.stage_full ? "evals" : "converged";
    }
    if (st.stop_reason.empty()) st.stop_reason = res.history.size() >= opt.max_evals ? "evals" : "global done";
  }
  if (!st.error.empty()) throw std::invalid_argument(st.error);
  res.stop_reason = st.stop_reason;
  res.stopped = st.stop_reason == "stopped";

  // The tuned controller; the nominal scenario, the search and the held-out draws for both.
  const Evaluation& best = res.history[res.best];
  sim::SnarcSpec start_spec = single.controllers[0].snarc, tuned_spec = start_spec;
  if (res.best != 0) {
    Evaluation tmp;
    detail::apply(single, res.space, best.values, opt.stability_margin, tuned_spec, tmp);
  }
  res.tuned = s;
  res.tuned.controllers[res.controller_index].snarc = tuned_spec;
  sim::Scenario nominal_start = single, nominal_tuned = single;
  nominal_tuned.controllers[0].snarc = tuned_spec;
  res.start_nominal = sim::simulate(nominal_start, 0);
  res.tuned_nominal = sim::simulate(nominal_tuned, 0);
  res.start_search = draw_stats(run_draws(st.draws, start_spec, st.threads, false));
  res.tuned_search = draw_stats(run_draws(st.draws, tuned_spec, st.threads, false));
  if (opt.holdout > 0) {
    // Held-out draws come from another seed stream: never seen by the search.
    std::vector<sim::Scenario> held;
    const std::uint64_t hseed = opt.seed ^ 0x9E3779B97F4A7C15ull;
    for (std::size_t k = 0; k < opt.holdout; ++k) held.push_back(sim::draw_scenario(single, hseed, k));
    res.start_holdout = draw_stats(run_draws(held, start_spec, st.threads, false));
    res.tuned_holdout = draw_stats(run_draws(held, tuned_spec, st.threads, false));
  }
  res.wall_s = st.elapsed();
  res.cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  return res;
}

}  // namespace snarc::tune
