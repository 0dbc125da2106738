// series_csv: header with units, one line per sample, NaN as an empty field; reference_csv:
// the reference columns the controller's series no longer carries.
#include <gtest/gtest.h>

#include <limits>
#include <sstream>
#include <vector>

#include "snarc/report/report.hpp"
#include "synthetic_run.hpp"

namespace {

// Split one CSV line (no quoting is ever needed: names and numbers only).
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::string f;
  std::istringstream in(line);
  while (std::getline(in, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

// Header, row count, values, round-trip precision.
TEST(SeriesCsv, HeaderRowsAndValues) {
  auto r = snarc::test::synthetic_run("x", 25, 2.4, 1.0);
  r.series.q[3] = 0.1 + 0.2;
  const std::vector<std::string> l = lines(snarc::report::series_csv(r));
  ASSERT_EQ(l.size(), 26u);
  EXPECT_EQ(l[0],
            "t[s],q_1[rad],q_2[rad],e_1[rad],e_2[rad],q_meas_1[rad],q_meas_2[rad],"
            "q_hat_1[rad],q_hat_2[rad],q_hat_dot_1[rad/s],q_hat_dot_2[rad/s],u_cmd_1[V],u_cmd_2[V],"
            "u_applied_1[V],u_applied_2[V],w_norm_1[1],w_norm_2[1],alpha[1],x[m],y[m]");
  const std::size_t cols = fields(l[0]).size();
  for (std::size_t k = 1; k < l.size(); ++k) ASSERT_EQ(fields(l[k]).size(), cols) << l[k];
  const std::vector<std::string> row1 = fields(l[2]);  // sample 1
  EXPECT_EQ(std::stod(row1[0]), r.series.t[1]);
  EXPECT_EQ(std::stod(row1[2]), 0.1 + 0.2);  // q_2 at sample 1 is q[1 * 2 + 1]
  EXPECT_EQ(std::stod(row1[3]), r.series.e[2]);
  EXPECT_EQ(std::stod(row1[19]), r.series.p[3]);
  EXPECT_EQ(row1[15], "");  // w_norm_1 is NaN
}

// The reference: t, q_d per joint, x_d, y_d; the same rows as the series.
TEST(SeriesCsv, ReferenceColumns) {
  auto r = snarc::test::synthetic_run("x", 25, 2.4, 1.0);
  const std::vector<std::string> l = lines(snarc::report::reference_csv(r));
  ASSERT_EQ(l.size(), 26u);
  EXPECT_EQ(l[0], "t[s],q_d_1[rad],q_d_2[rad],x_d[m],y_d[m]");
  const std::vector<std::string> row1 = fields(l[2]);
  ASSERT_EQ(row1.size(), 5u);
  EXPECT_EQ(std::stod(row1[0]), r.series.t[1]);
  EXPECT_EQ(std::stod(row1[2]), r.series.q_d[3]);
  EXPECT_EQ(std::stod(row1[4]), r.series.p_d[3]);
  r.series.has_task = false;
  EXPECT_EQ(lines(snarc::report::reference_csv(r))[0], "t[s],q_d_1[rad],q_d_2[rad]");
}

// Without task data the x, y columns are absent; torque plants label u in N m; infinities.
TEST(SeriesCsv, JointOnlyAndUnits) {
  auto r = snarc::test::synthetic_run("x", 3, 1.0, 1.0);
  r.series.has_task = false;
  r.series.alpha[2] = std::numeric_limits<double>::infinity();
  const std::vector<std::string> l = lines(snarc::report::series_csv(r, "N m"));
  ASSERT_EQ(l.size(), 4u);
  EXPECT_NE(l[0].find("u_cmd_1[N m]"), std::string::npos);
  EXPECT_EQ(l[0].find("x[m]"), std::string::npos);
  EXPECT_EQ(fields(l[3]).back(), "inf");
}

// An empty series is the header alone.
TEST(SeriesCsv, Empty) {
  snarc::sim::RunResult r;
  EXPECT_EQ(snarc::report::series_csv(r), "t[s],alpha[1]\n");
}
