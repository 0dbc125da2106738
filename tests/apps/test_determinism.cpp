// Determinism of the whole tool: the same scenario and seed give byte-identical outputs
// (indices, table, time series) across two runs, with sensor noise and a random disturbance.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_runner.hpp"

namespace fs = std::filesystem;

TEST(Determinism, TwoRunsWriteIdenticalBytes) {
  const fs::path d = snarc::test::scratch("determinism");
  const std::string args =
      "compare --set timing.duration=3 --set timing.final_window=1 "
      "--set plant.joints[0].encoder.noise_std=2e-5 --set plant.joints[1].disturbance.rand_std=0.3 -o ";
  const auto a = snarc::test::run_cli(args + "a", d);
  const auto b = snarc::test::run_cli(args + "b", d);
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  int compared = 0;
  for (const auto& f : fs::directory_iterator(d / "a")) {
    const std::string name = f.path().filename().string();
    if (f.path().extension() != ".json" && f.path().extension() != ".csv" && f.path().extension() != ".gz" &&
        f.path().extension() != ".md")
      continue;
    EXPECT_EQ(snarc::test::slurp(f.path()), snarc::test::slurp(d / "b" / name)) << name;
    ++compared;
  }
  EXPECT_GE(compared, 8);  // indices.json, table.md and one series (csv.gz) per controller
}
