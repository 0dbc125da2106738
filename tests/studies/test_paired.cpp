// The paired comparison of a study (include/snarc/studies/paired.hpp): the ratio statistics
// against hand-computed values, and the sink pairing draw k of the reference with draw k of
// the other controller, leaving failed runs out.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "snarc/studies/paired.hpp"

namespace {

namespace st = snarc::studies;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(Paired, StudentQuantileTableAndExpansionAgree) {
  EXPECT_DOUBLE_EQ(st::student_t975(1), 12.7062);
  EXPECT_DOUBLE_EQ(st::student_t975(9), 2.2622);
  // The expansion beyond the table: continuous at 30/31 and known values at 40, 120, large df.
  EXPECT_NEAR(st::student_t975(31), 2.0395, 2e-4);
  EXPECT_NEAR(st::student_t975(40), 2.0211, 2e-4);
  EXPECT_NEAR(st::student_t975(120), 1.9799, 2e-4);
  EXPECT_NEAR(st::student_t975(100000), 1.95998, 1e-4);
  EXPECT_TRUE(std::isnan(st::student_t975(0)));
}

TEST(Paired, GeometricMeanAndCiOfTheLogRatios) {
  // Ratios 2 and 4: log-mean 1.5 ln 2, sd ln2 / sqrt 2, half-width t(1) sd / sqrt 2.
  const st::Ratio q = st::paired_ratio({2, 8}, {1, 2});
  const double m = 1.5 * std::log(2.0), h = 12.7062 * (std::log(2.0) / std::sqrt(2.0)) / std::sqrt(2.0);
  EXPECT_NEAR(q.ratio, std::exp(m), 1e-12);
  EXPECT_NEAR(q.lo, std::exp(m - h), 1e-9);
  EXPECT_NEAR(q.hi, std::exp(m + h), 1e-6);
  EXPECT_EQ(q.pairs, 2u);
  // Paired, not ratio of means: 1/2 and 4/2 give 1 (the means would give 1.25).
  EXPECT_NEAR(st::paired_ratio({1, 4}, {2, 2}).ratio, 1.0, 1e-15);
  // Equal ratios: zero spread, CI collapses onto the ratio.
  const st::Ratio e = st::paired_ratio({1, 2, 4}, {0.5, 1, 2});
  EXPECT_NEAR(e.ratio, 2.0, 1e-15);
  EXPECT_NEAR(e.lo, 2.0, 1e-15);
  EXPECT_NEAR(e.hi, 2.0, 1e-15);
}

TEST(Paired, UndefinedPairsAreLeftOutAndCounted) {
  // NaN, 0 / x and x / 0 are no pair; 0 / 0 is counted apart; one pair has no CI.
  const st::Ratio q = st::paired_ratio({kNaN, 0, 3, 0, 6}, {1, 2, 0, 0, 3});
  EXPECT_EQ(q.pairs, 1u);
  EXPECT_EQ(q.zero_pairs, 1u);
  EXPECT_DOUBLE_EQ(q.ratio, 2.0);
  EXPECT_TRUE(std::isnan(q.lo));
  // Only 0 / 0: equal, ratio 1 with CI [1, 1]; nothing at all: undefined.
  const st::Ratio z = st::paired_ratio({0, 0}, {0, 0});
  EXPECT_EQ(z.ratio, 1.0);
  EXPECT_EQ(z.lo, 1.0);
  EXPECT_EQ(z.zero_pairs, 2u);
  EXPECT_TRUE(std::isnan(st::paired_ratio({0, 1}, {1, 0}).ratio));
  EXPECT_THROW(st::paired_ratio({1}, {1, 2}), std::invalid_argument);
}

TEST(Paired, VerdictAgainstTheTolerance) {
  EXPECT_EQ(st::paired_verdict(0.90, 0.98, 0.01), snarc::sim::kRefLower);
  EXPECT_EQ(st::paired_verdict(0.90, 0.995, 0.01), snarc::sim::kWithin);
  EXPECT_EQ(st::paired_verdict(1.02, 1.10, 0.01), snarc::sim::kRefHigher);
  EXPECT_EQ(st::paired_verdict(kNaN, 1.10, 0.01), snarc::sim::kNotAvailable);
}

// Records of 2 controllers on 1 joint: [status, nonfinite, t_end, 12 indices] each.
std::vector<double> record(double ef_ref, double ef_other, int status_other = 0) {
  const st::RecordLayout L{2, 1};
  std::vector<double> r(L.size(), 0.0);
  r[L.joint_at(0, 0) + st::kEF] = ef_ref;
  r[L.joint_at(1, 0) + st::kEF] = ef_other;
  r[L.at(1)] = status_other;
  for (std::size_t c = 0; c < 2; ++c) r[L.joint_at(c, 0) + st::kRmsU] = 1.0 + static_cast<double>(c);
  return r;
}

struct CountSink : st::Sink {
  std::size_t n = 0;
  void consume(std::size_t, const double*) override { ++n; }
};

TEST(Paired, SinkPairsDrawByDrawPerCellAndSkipsFailedRuns) {
  st::SweepSpec spec;
  snarc::sim::SweepAxis a;
  a.path = "cell_name";
  a.labels = {"first", "second"};
  a.sets = {{}, {"trajectory.omega=2"}};
  a.values = {0, 1};
  spec.axes = {a};
  spec.draws = 3;
  st::PairedSpec p;
  p.reference = 0;
  p.others = {1};
  p.names = {"ref", "other"};
  CountSink inner;
  st::PairedSink sink(inner, spec, st::RecordLayout{2, 1}, p, "V");
  // Cell 0: ratios 2, 2, 2 whatever the level. Cell 1: the third draw's other run diverged.
  const std::vector<std::vector<double>> recs = {record(2, 1), record(8, 4), record(0.2, 0.1),
                                                 record(1, 1), record(3, 1), record(5, 1, 1)};
  for (std::size_t i = 0; i < recs.size(); ++i) sink.consume(i, recs[i].data());
  EXPECT_EQ(inner.n, 6u);
  const snarc::sim::PairedResult& r = sink.result();
  ASSERT_EQ(r.cell_labels, (std::vector<std::string>{"first", "second"}));
  const auto ef = [&](std::size_t cell) {
    for (const auto& x : r.rows)
      if (x.cell == cell && r.indices[x.index] == "e_f") return x;
    return snarc::sim::PairedRatio{};
  };
  EXPECT_NEAR(ef(0).ratio, 2.0, 1e-15);
  EXPECT_NEAR(ef(0).hi, 2.0, 1e-12);
  EXPECT_EQ(ef(0).pairs, 3u);
  EXPECT_EQ(ef(0).verdict, snarc::sim::kRefHigher);
  EXPECT_NEAR(ef(1).ratio, std::sqrt(3.0), 1e-15);  // draws 0 and 1 only
  EXPECT_EQ(ef(1).pairs, 2u);
  EXPECT_NEAR(ef(1).ref_mean, 3.0, 1e-15);          // every finite value of the reference
  EXPECT_NEAR(ef(1).other_mean, 1.0, 1e-15);        // the failed run left out
  // Rows: 2 cells x 1 other x 1 joint x every index; terms: 2 cells x 2 controllers.
  EXPECT_EQ(r.rows.size(), 2 * st::paired_indices().size());
  ASSERT_EQ(r.terms.size(), 4u);
  EXPECT_DOUBLE_EQ(r.terms[1].rms[3], 2.0);  // rms(u) of the other controller
}

}  // namespace
