// The sample handler's integer unit conversions (firmware/src/loop_convert.hpp) against the
// double formulas they replace: the duty equal for every float tested (dense bit patterns,
// every rounding boundary and its neighbours, inf, NaN), the angle within 1 float ulp.
#include "loop_convert.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

namespace fw = snarc::fw;

namespace {

constexpr double kDutyPerVolt = 4095.0 / 24.0;
constexpr int kShift = fw::dyadic_shift(kDutyPerVolt);
constexpr auto kNum = static_cast<std::int64_t>(kDutyPerVolt * (1 << kShift));

// The former handler code: double product, std::round, clamp.
std::int16_t duty_double(float u) {
  const double d = std::round(static_cast<double>(u) * kDutyPerVolt);
  return static_cast<std::int16_t>(d > 4095 ? 4095 : (d < -4095 ? -4095 : d));
}

std::int16_t duty_int(float u) { return fw::duty_of_volts<4095, kShift, kNum>(u); }

}  // namespace

TEST(FirmwareLoopConvert, DutyPerVoltIsDyadic) {
  EXPECT_EQ(kShift, 3);
  EXPECT_EQ(kNum, 1365);
}

TEST(FirmwareLoopConvert, DutyEqualsTheDoubleFormula) {
  long n = 0;
  // Every 13th float bit pattern from 0 up to 32 V, both signs.
  for (std::uint32_t b = 0; b <= std::bit_cast<std::uint32_t>(32.0f); b += 13)
    for (float u : {std::bit_cast<float>(b), -std::bit_cast<float>(b)}) {
      ASSERT_EQ(duty_int(u), duty_double(u)) << u;
      ++n;
    }
  // Each rounding boundary (k + 1/2) / duty_per_volt and its float neighbours.
  for (int k = -4100; k <= 4100; ++k) {
    const auto c = static_cast<float>((k + 0.5) / kDutyPerVolt);
    float u = c;
    for (int j = 0; j < 4; ++j) u = std::nextafter(u, -1e9f);
    for (int j = 0; j < 9; ++j, u = std::nextafter(u, 1e9f)) {
      ASSERT_EQ(duty_int(u), duty_double(u)) << u;
      ++n;
    }
  }
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(duty_int(inf), 4095);
  EXPECT_EQ(duty_int(-inf), -4095);
  EXPECT_EQ(duty_int(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(duty_int(1e30f), 4095);
  std::printf("duty: %ld floats, all equal to the double formula\n", n);
}

TEST(FirmwareLoopConvert, AngleWithinOneUlpOfTheDoubleFormula) {
  const double rad_per_count = 6.283185307179586476925286766559 / 200000.0;
  const fw::CountsToRad to_rad{rad_per_count};
  long differ = 0, n = 0;
  for (std::int64_t c = -(1 << 21); c <= (1 << 21); ++c, ++n) {
    const float a = to_rad(c);
    const auto d = static_cast<float>(static_cast<double>(c) * rad_per_count);
    if (a != d) {
      ++differ;
      ASSERT_EQ(std::fabs(std::nextafter(d, a) - a), 0.0f) << c;  // one ulp apart
    }
  }
  // A difference needs the exact product within 2^-31 relative of a float rounding boundary.
  EXPECT_LT(differ, n / 64);
  std::printf("angle: %ld counts, %ld differ from the double formula by 1 ulp\n", n, differ);
}
