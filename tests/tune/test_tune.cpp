// snarc::tune on a short paper scenario: improvement from a detuned start, no invalid candidate
// simulated, identical history for any thread count, resume equal to an uninterrupted run,
// bad bounds refused; tied families; the worst-joint objective.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "snarc/io/scenario_io.hpp"
#include "snarc/sim/simulator.hpp"
#include "snarc/tune/tune.hpp"

namespace {

using namespace snarc;

// 3 s of the paper scenario (final window 1 s), eq29 alone, with the paper's printed gains.
sim::Scenario short_paper(std::vector<std::string> extra = {}) {
  const char* src = std::getenv("SNARC_SOURCE_DIR");
  const std::string root = src ? src : ".";
  std::vector<std::string> sets{"timing.duration=3",         "timing.final_window=1",
                                "controllers[eq29].K1=[0.32, 0.15]", "controllers[eq29].Lambda=[46, 42]",
                                "controllers[eq29].kd=18",   "controllers[eq29].Gamma_W=[2, 2]"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  sim::Scenario s = io::load_scenario(root + "/scenarios/paper_scara.yaml", sets);
  s.controllers.resize(1);  // eq29 only: the others are not needed here
  return s;
}

tune::TuneOptions small_opts(std::size_t evals) {
  tune::TuneOptions o;
  o.max_evals = evals;
  o.draws = 1;
  o.holdout = 2;
  o.threads = 1;
  // Four free variables keep the test to seconds.
  o.fixes = {{"gamma_alpha", 0.1}, {"gamma_d", 150}, {"width", 0.5}, {"share_alpha", 0.0625}, {"share_fb", 0.25}};
  return o;
}

double worst_ef(const std::vector<double>& e_f) {
  double m = 0;
  for (double x : e_f) m = std::fmax(m, x);
  return m;
}

TEST(Tune, ImprovesADetunedStart) {
  const sim::Scenario s = short_paper();
  tune::TuneOptions o = small_opts(40);
  const tune::TuneResult r = tune::tune(s, o);
  ASSERT_LE(r.history.size(), 40u);
  ASSERT_GE(r.history.size(), 20u) << r.stop_reason;
  const auto& start = r.history.front();
  const auto& best = r.history[r.best];
  EXPECT_EQ(start.stage, "start");
  EXPECT_LT(best.objective, 0.5 * start.objective);
  EXPECT_LT(worst_ef(best.e_f), 0.5 * worst_ef(start.e_f));
  // The tuned scenario is complete and passes the real checks, certificate included.
  EXPECT_EQ(sim::check_scenario(r.tuned), "");
  EXPECT_TRUE(r.tuned_nominal.certified);
  for (std::size_t j = 0; j < 2; ++j) EXPECT_LE(best.bound[j], 24.0);
  // The held-out draws were run for both.
  EXPECT_EQ(r.tuned_holdout.runs, 2u);
  EXPECT_EQ(r.start_holdout.runs, 2u);
}

TEST(Tune, NoInvalidCandidateIsSimulated) {
  const sim::Scenario s = short_paper();
  tune::TuneOptions o = small_opts(25);
  // Lambda below 0.5 breaks (26) (caught by check_scenario); above 100 breaks the rule at margin 0.1.
  o.bounds = {{"Lambda", 0.2, 400}};
  o.stability_margin = 0.1;
  o.fixes.push_back({"kd", 18});
  std::size_t simulated = 0, bad = 0;
  o.on_simulate = [&](const sim::Scenario& c) {
    ++simulated;
    if (!sim::check_scenario(c).empty()) ++bad;
    const auto& sp = c.controllers[0].snarc;
    for (double l : sp.Lambda)
      if (l * c.sample_period > 0.1 || !(l > 0.5)) ++bad;
  };
  const tune::TuneResult r = tune::tune(s, o);
  EXPECT_EQ(bad, 0u);
  EXPECT_GT(r.rejected, 0u);
  EXPECT_EQ(simulated, r.simulated);
  EXPECT_EQ(r.simulated + r.rejected, r.history.size());
  std::size_t from_rule = 0, from_check = 0;
  for (const auto& e : r.history) {
    if (!e.rejected) continue;
    EXPECT_EQ(e.objective, tune::kRejectedObjective);
    EXPECT_TRUE(e.e_f.empty()) << "a rejected candidate has no indices: it was not simulated";
    if (e.reason.find("sampled-time rule") != std::string::npos) ++from_rule;
    if (e.reason.find("26") != std::string::npos || e.reason.find("controllers[0]") != std::string::npos) ++from_check;
  }
  EXPECT_GT(from_rule + from_check, 0u);
}

TEST(Tune, SameHistoryForAnyThreadCount) {
  const sim::Scenario s = short_paper({"uncertainty.mass=0.2", "uncertainty.friction=0.3"});
  tune::TuneOptions o = small_opts(8);
  o.draws = 2;
  o.holdout = 0;
  o.threads = 1;
  const std::string one = tune::history_csv(tune::tune(s, o), o.fingerprint());
  o.threads = 2;
  const std::string three = tune::history_csv(tune::tune(s, o), o.fingerprint());
  EXPECT_EQ(one, three);
}

TEST(Tune, ResumeGivesTheSameResult) {
  const sim::Scenario s = short_paper();
  tune::TuneOptions o = small_opts(14);
  o.holdout = 0;
  const tune::TuneResult full = tune::tune(s, o);
  const std::string full_csv = tune::history_csv(full, o.fingerprint());

  // Stopped after 12 evaluations (as by Ctrl-C), then resumed from its history text.
  std::atomic<bool> stop{false};
  tune::TuneOptions a = o;
  a.stop = &stop;
  a.progress = [&stop](const tune::Progress& p) {
    if (p.evals >= 6) stop = true;
  };
  const tune::TuneResult part = tune::tune(s, a);
  EXPECT_TRUE(part.stopped);
  EXPECT_EQ(part.history.size(), 6u);
  const std::string part_csv = tune::history_csv(part, o.fingerprint());
  EXPECT_EQ(full_csv.compare(0, part_csv.size(), part_csv), 0) << "the stopped run's history is a prefix";

  tune::TuneOptions b = o;
  std::size_t simulated = 0;
  b.on_simulate = [&simulated](const sim::Scenario&) { ++simulated; };
  b.replay = tune::parse_history_csv(part_csv, o.fingerprint(), 2);
  ASSERT_EQ(b.replay.size(), 6u);
  const tune::TuneResult resumed = tune::tune(s, b);
  EXPECT_EQ(tune::history_csv(resumed, o.fingerprint()), full_csv);
  EXPECT_EQ(resumed.best, full.best);
  EXPECT_EQ(simulated, 1 + (full.simulated - part.simulated)) << "only the start and the new points are simulated";
  // Another fingerprint is refused.
  EXPECT_THROW(tune::parse_history_csv(part_csv, "other", 2), std::invalid_argument);
}

TEST(Tune, TiedFamiliesMoveEveryJointByOneFactor) {
  const sim::Scenario s = short_paper();
  tune::TuneOptions o = small_opts(12);
  o.holdout = 0;
  o.tie = std::vector<std::string>{"K1", "Gamma_W"};
  tune::TuneOptions none = small_opts(12);
  none.tie = std::vector<std::string>{};
  const auto untied = tune::coordinates(tune::make_space(s, 0, none));
  const tune::TuneResult r = tune::tune(s, o);
  const auto coords = tune::coordinates(r.space);
  EXPECT_EQ(coords.size() + 2, untied.size()) << "two families of two joints: two coordinates fewer";
  std::size_t k1 = 0, k2 = 0;
  for (std::size_t k = 0; k < r.space.size(); ++k) {
    if (r.space[k].name == "K1[0]") k1 = k;
    if (r.space[k].name == "K1[1]") k2 = k;
  }
  ASSERT_TRUE(r.space[k1].tied && r.space[k2].tied);
  const double ratio = r.history.front().values[k2] / r.history.front().values[k1];
  bool moved = false;
  for (const auto& e : r.history) {
    EXPECT_EQ(e.u.size(), coords.size());
    EXPECT_NEAR(e.values[k2] / e.values[k1], ratio, 1e-9 * ratio) << "evaluation " << e.index;
    moved = moved || std::fabs(e.values[k1] / r.history.front().values[k1] - 1) > 1e-6;
    for (std::size_t k = 0; k < r.space.size(); ++k)
      if (!r.space[k].fixed) {
        EXPECT_GE(e.values[k], r.space[k].lo * (1 - 1e-12)) << r.space[k].name;
        EXPECT_LE(e.values[k], r.space[k].hi * (1 + 1e-12)) << r.space[k].name;
      }
  }
  EXPECT_TRUE(moved) << "the common factor was searched";
  // A joint with its own bound is searched alone; a scalar family cannot be tied.
  o.bounds = {{"K1[1]", 0.05, 5}};
  const auto space = tune::make_space(s, 0, o);
  for (const auto& v : space) {
    if (v.family == "K1") {
      EXPECT_FALSE(v.tied) << v.name << ": one joint left, nothing to tie";
    }
  }
  o.tie = std::vector<std::string>{"gamma_alpha"};
  EXPECT_NE(o.validate().find("not a per-joint parameter"), std::string::npos);
}

TEST(Tune, ArmsOfThreeOrMoreJointsTieByDefault) {
  const char* src = std::getenv("SNARC_SOURCE_DIR");
  const sim::Scenario s = io::load_scenario(std::string(src ? src : ".") + "/scenarios/ur5e6.yaml", {});
  const std::size_t c = tune::find_controller(s, "");
  tune::TuneOptions o;
  const auto tied = tune::make_space(s, c, o);
  std::size_t n_tied = 0;
  for (const auto& v : tied) n_tied += v.tied ? 1 : 0;
  EXPECT_EQ(n_tied, 5u * 6u) << "K1, Lambda, kd, Gamma_W and share_fb of 6 joints";
  const auto k1 = std::find_if(tied.begin(), tied.end(), [](const tune::Variable& v) { return v.name == "K1[0]"; });
  ASSERT_NE(k1, tied.end());
  EXPECT_LE(k1->lo, k1->value / 10 * (1 + 1e-12)) << "a decade below the start";
  EXPECT_GE(k1->hi, k1->value * 10 * (1 - 1e-12)) << "a decade above the start";
  o.tie = std::vector<std::string>{};
  const auto untied = tune::make_space(s, c, o);
  EXPECT_EQ(tune::coordinates(untied).size(), tune::coordinates(tied).size() + 5u * 5u);
  EXPECT_NE(o.fingerprint(), tune::TuneOptions{}.fingerprint());
}

// kd per joint: tied by default on 2 joints too, with the scalar k_d's own range (one coordinate,
// the search of a scalar kd); untied, each joint's k_d is searched alone.
TEST(Tune, KdTiedByDefaultAndSearchedPerJointWhenUntied) {
  const sim::Scenario s = short_paper();
  tune::TuneOptions o = small_opts(10);
  o.holdout = 0;
  const auto space = tune::make_space(s, 0, o);
  std::vector<const tune::Variable*> kd;
  for (const auto& v : space)
    if (v.family == "kd") kd.push_back(&v);
  ASSERT_EQ(kd.size(), 2u);
  EXPECT_EQ(kd[0]->name, "kd[0]");
  EXPECT_EQ(kd[1]->name, "kd[1]");
  for (const auto* v : kd) {
    EXPECT_TRUE(v->tied);
    EXPECT_EQ(v->lo, 0.5) << "the family's default lower bound, not start x factor";
    EXPECT_EQ(v->hi, o.stability_margin / s.sample_period) << "the sampled-time rule's limit";
  }
  // At k_d = 61 a factor on the start would round the upper bound (61 x (500 / 61) != 500) and a
  // decade's widening would pass the sampled-time rule (610 > 500): neither happens.
  for (const auto& v : tune::make_space(short_paper({"controllers[eq29].kd=61"}), 0, o))
    if (v.family == "kd") {
      EXPECT_TRUE(v.tied);
      EXPECT_EQ(v.lo, 0.5) << v.name;
      EXPECT_EQ(v.hi, o.stability_margin / s.sample_period) << v.name;
    }
  tune::TuneOptions none = o;
  none.tie = std::vector<std::string>{};
  EXPECT_EQ(tune::coordinates(tune::make_space(s, 0, none)).size(), tune::coordinates(space).size() + 1);
  // Untied, kd[0] fixed: kd[1] alone moves.
  none.fixes.push_back({"kd[0]", 18});
  const tune::TuneResult r = tune::tune(s, none);
  const std::string csv = tune::history_csv(r, none.fingerprint());
  EXPECT_NE(csv.find(",kd[0],kd[1],"), std::string::npos);
  std::size_t k0 = 0, k1 = 0;
  for (std::size_t k = 0; k < r.space.size(); ++k) {
    if (r.space[k].name == "kd[0]") k0 = k;
    if (r.space[k].name == "kd[1]") k1 = k;
  }
  ASSERT_TRUE(r.space[k0].fixed && !r.space[k1].fixed && !r.space[k1].tied);
  bool differ = false;
  for (const auto& e : r.history) {
    EXPECT_EQ(e.values[k0], 18.0);
    differ = differ || e.values[k1] != e.values[k0];
  }
  EXPECT_TRUE(differ) << "kd[1] was searched";
  // A bound on one joint unties it from the other: each is then searched alone.
  tune::TuneOptions one = o;
  one.bounds = {{"kd[1]", 5, 60}};
  for (const auto& v : tune::make_space(s, 0, one))
    if (v.family == "kd") {
      EXPECT_FALSE(v.tied) << v.name;
      if (v.name == "kd[1]") {
        EXPECT_EQ(v.hi, 60.0);
      }
    }
}

TEST(Tune, WorstJointObjectiveIsRelativeToTheStartsWorstJoint) {
  const sim::Scenario s = short_paper();
  tune::TuneOptions o = small_opts(8);
  o.holdout = 0;
  o.objective = tune::Objective::WorstFinalError;
  const tune::TuneResult r = tune::tune(s, o);
  const auto& st = r.history.front();
  EXPECT_NEAR(st.objective, 1 + o.weight_rms + o.weight_tv, 1e-12);
  std::size_t checked = 0;
  for (const auto& e : r.history) {
    if (e.rejected || e.diverged) continue;
    double rms = 0, tv = 0;
    for (std::size_t j = 0; j < 2; ++j) {
      rms += e.rms_e[j] / st.rms_e[j] / 2;
      tv += e.tv[j] / st.tv[j] / 2;
    }
    // One draw: the objective is max_j e_f / max_j e_f(start) plus the weighted terms.
    EXPECT_NEAR(e.objective - o.weight_rms * rms - o.weight_tv * tv, worst_ef(e.e_f) / worst_ef(st.e_f), 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 3u);
}

TEST(Tune, BadBoundsAreRefused) {
  const sim::Scenario s = short_paper();
  auto refused = [&s](tune::TuneOptions o, const std::string& needle) {
    try {
      (void)tune::make_space(s, 0, o);
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "accepted: " << needle;
  };
  tune::TuneOptions o;
  o.bounds = {{"Lambda", 100, 5}};
  refused(o, "lower bound above the upper bound");
  o.bounds = {{"K1", std::nan(""), 5}};
  refused(o, "finite");
  o.bounds = {{"share_fb", 0.1, 1.5}};
  refused(o, "outside the valid range");
  o.bounds = {{"kd", 600, 900}};
  refused(o, "sampled-time rule");
  o.bounds = {{"nonsense", 1, 2}};
  refused(o, "unknown parameter");
  o.bounds = {{"K1[5]", 1, 2}};
  refused(o, "joint index");
  o.bounds = {};
  o.fixes = {{"Lambda", 0.3}};
  refused(o, "(26)");
  o.fixes = {{"kd", 2000}};
  refused(o, "sampled-time rule");
  o.fixes = {{"budget", 1.2}};
  refused(o, "outside the valid range");
  o.fixes = {};
  o.draws = 0;
  EXPECT_NE(o.validate(), "");
}

}  // namespace
