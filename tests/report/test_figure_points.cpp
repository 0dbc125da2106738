// The figures carry no more points than their panels can show (docs/outputs.md "Figures"):
// a minimum and a maximum per pixel column of time, peaks kept, buckets by time (not by
// sample, so a densely kept final window gets no more than its width), and a magnified panel
// draws only the samples inside it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "figure_parts.hpp"
#include "gnuplot.hpp"
#include "synthetic_run.hpp"

namespace {

namespace d = snarc::report::detail;

// Points per datablock of a script ("$name << EOD" ... "EOD"; blank lines are breaks).
std::vector<std::pair<std::string, std::size_t>> blocks(const std::string& data) {
  std::vector<std::pair<std::string, std::size_t>> out;
  std::istringstream in(data);
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() > 7 && line.compare(line.size() - 7, 7, " << EOD") == 0) {
      out.push_back({line.substr(0, line.size() - 7), 0});
    } else if (line != "EOD" && !line.empty() && !out.empty()) {
      ++out.back().second;
    }
  }
  return out;
}

}  // namespace

// 100,000 samples, half of them in the last 5 s of 60 (as the kept copy holds them): at most
// one minimum and one maximum per column, both spikes kept, points spread evenly in time.
TEST(FigurePoints, EnvelopeOfPixelColumnsKeepsThePeaks) {
  std::vector<double> t, y;
  for (std::size_t k = 0; k < 100000; ++k) {
    t.push_back(k < 50000 ? 55.0 * static_cast<double>(k) / 50000 : 55.0 + 5.0 * static_cast<double>(k - 50000) / 50000);
    y.push_back(std::sin(t.back()) + (k == 12345 ? 5.0 : 0.0) + (k == 70001 ? -7.0 : 0.0));
  }
  const d::Curve c = d::decimate_envelope({&t, 1, 0}, {&y, 1, 0}, 0, t.size(), d::kMaxPoints);
  ASSERT_LE(c.x.size(), d::kMaxPoints);
  EXPECT_GT(c.x.size(), d::kMaxPoints * 9 / 10);
  EXPECT_EQ(*std::max_element(c.y.begin(), c.y.end()), y[12345]);
  EXPECT_EQ(*std::min_element(c.y.begin(), c.y.end()), y[70001]);
  EXPECT_TRUE(std::is_sorted(c.x.begin(), c.x.end()));
  // Half of the time span holds half of the points (by sample it would be 27 %).
  const auto first_half = static_cast<double>(std::count_if(c.x.begin(), c.x.end(), [](double x) { return x < 30.0; }));
  EXPECT_NEAR(first_half / static_cast<double>(c.x.size()), 0.5, 0.01);
  // Log-scale envelopes: one maximum of |y| per column.
  const d::Curve a = d::decimate_envelope({&t, 1, 0}, {&y, 1, 0}, 0, t.size(), d::kPanelPixels, true);
  ASSERT_LE(a.x.size(), d::kPanelPixels);
  EXPECT_EQ(*std::max_element(a.y.begin(), a.y.end()), 7.0 - std::sin(t[70001]));
  // Short curves are drawn whole.
  EXPECT_EQ(d::decimate_envelope({&t, 1, 0}, {&y, 1, 0}, 0, 1000, d::kMaxPoints).x.size(), 1000u);
}

// A figure of a 20,001-sample run and the overlay: no curve above the per-panel bound.
TEST(FigurePoints, FiguresHoldAtMostTwoPointsPerPixelColumn) {
  const auto s = snarc::test::synthetic_scenario();
  const auto a = snarc::test::synthetic_run("a", 20001, 20.0, 1.0), b = snarc::test::synthetic_run("b", 20001, 20.0, 2.0);
  const d::FigureParts fig = d::run_figure(s, a), overlay = d::overlay_figure(s, {&a, &b});
  std::size_t curves = 0;
  for (const d::FigureParts* f : {&fig, &overlay}) {
    const std::size_t panel_px = static_cast<std::size_t>(f->width) / 2;  // two panels side by side
    for (const auto& [name, points] : blocks(f->data)) {
      EXPECT_LE(points, 2 * panel_px) << name;
      EXPECT_GT(points, 0u) << name;
      ++curves;
    }
  }
  EXPECT_GE(curves, 10u + 8u);
}

// The magnified panel: only samples inside the box and their neighbours, a break between
// stretches, every stretch's ends kept.
TEST(FigurePoints, MagnifiedPanelDrawsOnlyItsBox) {
  std::vector<double> p;  // (x, y) on the unit circle, three turns
  for (std::size_t k = 0; k < 30000; ++k) {
    const double a = 6 * M_PI * static_cast<double>(k) / 30000;
    p.insert(p.end(), {std::cos(a), std::sin(a)});
  }
  const d::Box box{0.9, 1.1, -0.2, 0.2};
  const d::Curve c = d::decimate_in_box({&p, 2, 0}, {&p, 2, 1}, 0, 30000, box, d::kMaxPoints);
  std::size_t breaks = 0, outside = 0;
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    if (std::isnan(c.x[i])) {
      ++breaks;
      continue;
    }
    outside += box.contains(c.x[i], c.y[i]) ? 0 : 1;
  }
  EXPECT_EQ(breaks, 3u);      // four stretches: the start, two passes, the end
  EXPECT_LE(outside, 2u * 4u);  // one neighbour at each end of a stretch
  EXPECT_LE(c.x.size(), d::kMaxPoints + 3u * 4u);
  EXPECT_GT(c.x.size(), 100u);
  // A box the path never enters draws nothing.
  EXPECT_TRUE(d::decimate_in_box({&p, 2, 0}, {&p, 2, 1}, 0, 30000, {5, 6, 5, 6}, d::kMaxPoints).x.empty());
}
