// The firmware's tabulated reference (firmware/src/reference_table.hpp) against the double
// reference it replaces (Figure8: the host's InfinityPath), at every sample of two periods and
// at samples far into a long run (no phase drift).
#include "reference_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace fw = snarc::fw;

namespace {

struct Errors {
  double q = 0, qd = 0, qdd = 0;
  double q_max = 0, qd_max = 0, qdd_max = 0;  ///< largest |value| of the double reference
};

template <std::size_t K>
Errors max_errors(const fw::ReferenceTable<K>& table, std::uint64_t k0, std::uint64_t count, std::uint64_t stride) {
  const fw::Figure8 ref{};
  Errors e;
  for (std::uint64_t k = k0; k < k0 + count; k += stride) {
    fw::JointReference x;
    EXPECT_TRUE(ref.eval(static_cast<double>(k) * 1e-3, x));
    fw::ScalarReference y;
    table.at_sample(k, y);
    for (std::size_t i = 0; i < 2; ++i) {
      e.q = std::max(e.q, std::fabs(static_cast<double>(y.q[i]) - x.q[i]));
      e.qd = std::max(e.qd, std::fabs(static_cast<double>(y.qd[i]) - x.qd[i]));
      e.qdd = std::max(e.qdd, std::fabs(static_cast<double>(y.qdd[i]) - x.qdd[i]));
      e.q_max = std::max(e.q_max, std::fabs(x.q[i]));
      e.qd_max = std::max(e.qd_max, std::fabs(x.qd[i]));
      e.qdd_max = std::max(e.qdd_max, std::fabs(x.qdd[i]));
      EXPECT_EQ(y.q_exact[i], static_cast<double>(y.q[i]));
    }
  }
  return e;
}

}  // namespace

// Documented bounds (docs/embedded.md): the controller gets the reference in float anyway
// (1 ulp = 1.2e-7 relative); the table stays within 4 ulps of the largest values along the
// path (|q| < 2.5 rad, |qd| < 2.5 rad/s, |qdd| < 8 rad/s^2).
constexpr double kTableQError = 1e-6;    // rad
constexpr double kTableQdError = 1e-6;   // rad/s
constexpr double kTableQddError = 4e-6;  // rad/s^2

TEST(FirmwareReferenceTable, MatchesTheDoubleReference) {
  static fw::ReferenceTable<256> table;
  ASSERT_TRUE(table.build(fw::Figure8{}, 1e-3));
  const Errors near = max_errors(table, 0, 12600, 1);                // two periods, every sample
  const Errors far = max_errors(table, 1000000000ull, 20000, 7);      // after 11.6 days
  std::printf("K = 256 (%zu B): max error q %.3g rad, qd %.3g rad/s, qdd %.3g rad/s^2; after 1e9 samples %.3g, %.3g, %.3g\n",
              fw::ReferenceTable<256>::table_bytes(), near.q, near.qd, near.qdd, far.q, far.qd, far.qdd);
  // The premise of the bounds: the path's largest values.
  EXPECT_LT(near.q_max, 2.5);
  EXPECT_LT(near.qd_max, 2.5);
  EXPECT_LT(near.qdd_max, 8.0);
  std::printf("largest |q| %.3g rad, |qd| %.3g rad/s, |qdd| %.3g rad/s^2\n", near.q_max, near.qd_max, near.qdd_max);
  std::printf("formats: c0 in Q%d, c1 in Q%d, c2..c5 in Q%d\n", table.frac(0), table.frac(1), table.frac(2));
  for (const Errors& e : {near, far}) {
    EXPECT_LE(e.q, kTableQError);
    EXPECT_LE(e.qd, kTableQdError);
    EXPECT_LE(e.qdd, kTableQddError);
  }
}

// Coarser tables are worse in the way the method says (the test can fail): at K = 16 the
// interpolation error dominates the float rounding.
TEST(FirmwareReferenceTable, CoarseTableShowsTheInterpolationError) {
  static fw::ReferenceTable<16> coarse;
  ASSERT_TRUE(coarse.build(fw::Figure8{}, 1e-3));
  const Errors e = max_errors(coarse, 0, 6300, 1);
  std::printf("K = 16: max error q %.3g rad, qd %.3g rad/s, qdd %.3g rad/s^2\n", e.q, e.qd, e.qdd);
  EXPECT_GT(e.qdd, kTableQddError);
}

// A path with a ramp-in is not periodic from t = 0: refused.
TEST(FirmwareReferenceTable, RefusesANonPeriodicPath) {
  fw::Figure8 ramped{};
  ramped.params.t_ramp = 2.0;
  static fw::ReferenceTable<64> table;
  EXPECT_FALSE(table.build(ramped, 1e-3));
}
