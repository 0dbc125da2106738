// Gaussian RBF layer (3)-(4): values, centre placement and the sup-norm estimate.
#include "snarc/core/rbf.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_config.hpp"

using snarc::core::RbfNetwork;
using snarc::core::Status;
using snarc::core::Vec;
using snarc::test::uniform;

using Net = RbfNetwork<double, 2, 16>;

TEST(Rbf, ValuesAreInUnitIntervalAndOneAtTheCentre) {
  Net net;
  std::mt19937_64 g(snarc::test::config().seed);
  for (auto& c : net.centre)
    for (auto& v : c) v = uniform(g, -1, 1);
  for (auto& w : net.width) w = uniform(g, 0.5, 2.0);  // exp() stays above underflow
  ASSERT_EQ(net.validate(), Status::Ok);
  Vec<double, 16> s{};
  for (int k = 0; k < 2000; ++k) {
    Vec<double, 6> x{};
    for (auto& v : x) v = uniform(g, -1.5, 1.5);
    net.evaluate(x, s);
    for (double v : s) {
      EXPECT_GT(v, 0.0);
      EXPECT_LE(v, 1.0);
    }
  }
  net.evaluate(net.centre[3], s);
  EXPECT_DOUBLE_EQ(s[3], 1.0);
  // Closed form exp(-d^2 / lambda^2) for one centre.
  Vec<double, 6> x = net.centre[5];
  x[2] += 0.3;
  net.evaluate(x, s);
  EXPECT_NEAR(s[5], std::exp(-0.09 / (net.width[5] * net.width[5])), 1e-15);
}

TEST(Rbf, InputScalingAndInactiveCentres) {
  Net net;
  net.count = 4;
  net.gain = {2, 2, 1, 1, 0.5, 0.5};
  net.offset = {1, 1, 0, 0, 0, 0};
  net.set_width(1.0);
  const Vec<double, 6> x = Net::input({1.5, 1.0}, {0.0, 0.0}, {0.0, 0.0});
  EXPECT_EQ(x[0], 1.5);
  const auto xs = net.scale(x);
  EXPECT_DOUBLE_EQ(xs[0], 1.0);  // (1.5 - 1) * 2
  Vec<double, 16> s{};
  net.evaluate(x, s);
  EXPECT_NEAR(s[0], std::exp(-1.0), 1e-15);  // all centres at the origin of scaled space
  for (std::size_t k = 4; k < 16; ++k) EXPECT_EQ(s[k], 0.0);
}

TEST(Rbf, GridPlacement) {
  Net net;
  const Vec<double, 6> lo{-1, -2, 0, 0, 0, 0}, hi{1, 2, 0, 0, 0, 0};
  ASSERT_EQ(net.place_on_grid(lo, hi, {3, 5, 1, 1, 1, 1}), Status::Ok);
  EXPECT_EQ(net.count, 15u);
  EXPECT_DOUBLE_EQ(net.centre[0][0], -1.0);
  EXPECT_DOUBLE_EQ(net.centre[2][0], 1.0);
  EXPECT_DOUBLE_EQ(net.centre[14][1], 2.0);
  EXPECT_DOUBLE_EQ(net.centre[7][1], 0.0);
  EXPECT_EQ(net.place_on_grid(lo, hi, {3, 6, 1, 1, 1, 1}), Status::InvalidNetwork);  // 18 > 16
  EXPECT_EQ(net.place_on_grid(lo, hi, {3, 0, 1, 1, 1, 1}), Status::InvalidNetwork);
}

TEST(Rbf, PlacementAlongATrajectoryAndSupEstimate) {
  Net net;
  auto xd = [](double t) {
    return Net::input({std::sin(t), std::cos(t)}, {std::cos(t), -std::sin(t)}, {-std::sin(t), -std::cos(t)});
  };
  ASSERT_EQ(net.place_along(xd, 0.0, 2 * M_PI, 12), Status::Ok);
  EXPECT_EQ(net.count, 12u);
  net.set_width(0.8);
  ASSERT_EQ(net.validate(), Status::Ok);
  // The estimate from a coarse sampling bounds the maximum found by a fine one.
  const double est = snarc::core::sigma_norm_sup(net, xd, 0.0, 2 * M_PI, 0.05);
  double fine = 0;
  Vec<double, 16> s{};
  for (double t = 0; t < 2 * M_PI; t += 1e-4) {
    net.evaluate(xd(t), s);
    double n2 = 0;
    for (double v : s) n2 += v * v;
    fine = std::max(fine, std::sqrt(n2));
  }
  EXPECT_GE(est, fine);
  EXPECT_LE(est, std::sqrt(12.0));
  EXPECT_LT(est, 1.25 * fine);  // and it is not uselessly loose
  EXPECT_EQ(net.place_along(xd, 0.0, 1.0, 17), Status::InvalidNetwork);
}

TEST(Rbf, ValidateRejectsBadNetworks) {
  Net net;
  EXPECT_EQ(net.validate(), Status::Ok);
  net.width[3] = 0;
  EXPECT_EQ(net.validate(), Status::InvalidNetwork);
  net.width[3] = 1;
  net.gain[1] = -1;
  EXPECT_EQ(net.validate(), Status::InvalidNetwork);
  net.gain[1] = 1;
  net.count = 0;
  EXPECT_EQ(net.validate(), Status::InvalidNetwork);
  net.count = 17;
  EXPECT_EQ(net.validate(), Status::InvalidNetwork);
  net.count = 16;
  net.centre[2][2] = NAN;
  EXPECT_EQ(net.validate(), Status::InvalidNetwork);
}
