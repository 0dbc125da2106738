// The saturation study as data (scenarios/studies/saturation.yaml, docs/saturation-study.md):
// its quick version runs through `snarc sweep --study --quick`, writes the expected rows, and
// its paired ratio eq29 / tanh equals the one recomputed from `snarc montecarlo` per-run rows
// of the same scenario and draws. Bad study files exit 2 with file, line and field. And the
// load-step scenario of the robust term (scenarios/paper_load_step.yaml).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using snarc::test::run_cli;
using snarc::test::scratch;
using snarc::test::slurp;

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::string cur;
    for (char c : line) {
      if (c == ',') {
        f.push_back(cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    f.push_back(cur);
    rows.push_back(f);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

const std::string kStudy = std::string(SNARC_CLI_SOURCE_DIR) + "/scenarios/studies/saturation.yaml";

}  // namespace

TEST(SaturationStudy, QuickVersionRowsAndPairedRatioFromTheSameDraws) {
  const auto dir = scratch("saturation_quick");
  const auto r = run_cli("sweep --study " + kStudy + " --quick --threads 2 -o out", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"sweep.csv", "sweep.json", "sweep.md", "scenario.yaml", "compare.csv", "compare.md", "terms.csv"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  // The quick cells, the kept controllers: 2 cells x 4 controllers in sweep.csv.
  const auto sweep = csv_rows(slurp(dir / "out" / "sweep.csv"));
  ASSERT_EQ(sweep.size(), 1u + 2 * 4);
  EXPECT_EQ(sweep[0][2], "cell_name");
  EXPECT_EQ(sweep[1][2], "nominal");
  EXPECT_EQ(sweep[5][2], "omega=2");
  // compare.csv: 2 cells x 3 others x 2 joints x 6 indices, each from the 2 draws of its cell.
  const auto cmp = csv_rows(slurp(dir / "out" / "compare.csv"));
  ASSERT_EQ(cmp.size(), 1u + 2 * 3 * 2 * 6);
  const auto& h = cmp[0];
  const std::size_t c_label = column(h, "label"), c_other = column(h, "other"), c_joint = column(h, "joint"),
                    c_index = column(h, "index"), c_ratio = column(h, "ratio"), c_pairs = column(h, "pairs"),
                    c_lo = column(h, "lo"), c_hi = column(h, "hi");
  std::map<std::string, double> ef_tanh;  // "label j" -> ratio
  for (std::size_t i = 1; i < cmp.size(); ++i) {
    const auto& row = cmp[i];
    if (row[c_index] != "e_f" && row[c_index] != "rms_u") continue;
    // Every e_f / rms_u ratio is defined, from both draws, with its CI around it.
    EXPECT_EQ(row[c_pairs], "2") << i;
    const double q = std::stod(row[c_ratio]), lo = std::stod(row[c_lo]), hi = std::stod(row[c_hi]);
    EXPECT_TRUE(std::isfinite(q) && q > 0) << i;
    EXPECT_LE(lo, q);
    EXPECT_GE(hi, q);
    if (row[c_other] == "tanh" && row[c_index] == "e_f") ef_tanh[row[c_label] + " " + row[c_joint]] = q;
  }
  ASSERT_EQ(ef_tanh.size(), 4u);
  // The same ratio from montecarlo's per-run rows: the nominal cell is the written base
  // scenario, and montecarlo's draw k is the sweep's draw k of that cell.
  const auto mc = run_cli("montecarlo out/scenario.yaml --runs 2 --threads 1 -o mc", dir);
  ASSERT_EQ(mc.code, 0) << mc.err;
  const auto runs = csv_rows(slurp(dir / "mc" / "montecarlo.csv"));
  ASSERT_GT(runs.size(), 1u);
  const std::size_t m_run = column(runs[0], "run"), m_ctrl = column(runs[0], "controller"),
                    m_joint = column(runs[0], "joint"), m_ef = column(runs[0], "e_f[rad]");
  std::map<std::string, double> ef;  // "controller run joint"
  for (std::size_t i = 1; i < runs.size(); ++i)
    if (runs[i].size() > m_ef) ef[runs[i][m_ctrl] + " " + runs[i][m_run] + " " + runs[i][m_joint]] = std::stod(runs[i][m_ef]);
  for (const char* j : {"1", "2"}) {
    const std::string k = std::string(" ") + j;
    const double g = std::sqrt(ef.at("eq29 0" + k) / ef.at("tanh 0" + k) * (ef.at("eq29 1" + k) / ef.at("tanh 1" + k)));
    EXPECT_NEAR(ef_tanh.at(std::string("nominal ") + j), g, 1e-12 * g) << "joint " << j;
  }
  // The report shows the terms of (10) for the three snarc controllers, not for PD.
  const std::string terms = slurp(dir / "out" / "terms.csv");
  EXPECT_NE(terms.find("\n0,nominal,eq29,1,"), std::string::npos) << terms;
  EXPECT_NE(terms.find("\n1,omega=2,pd,2,,,,"), std::string::npos) << terms;
}

TEST(SaturationStudy, BadStudyFilesExit2WithFileLineAndField) {
  const auto dir = scratch("saturation_bad");
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return name;
  };
  struct Case {
    std::string file, text, args, fragment;
  };
  const std::vector<Case> cases = {
      {"unknown.yaml", "scenario: builtin:paper_scara\ncells: [{name: a}]\ndraw: 2\n", "", "unknown.yaml:3"},
      {"twice.yaml", "scenario: builtin:paper_scara\ncells: [{name: a}, {name: a}]\n", "", "cells[1].name"},
      {"noset.yaml", "scenario: builtin:paper_scara\ncells: [{name: a, set: [omega]}]\n", "", "cells[0].set[0]"},
      {"empty.yaml", "scenario: builtin:paper_scara\n", "", "a study with `cells`, `grid` or both"},
      {"ref.yaml", "scenario: builtin:paper_scara\ncontrollers: [eq29, pd]\ncells: [{name: a}]\ncompare: {reference: eq29, others: [tanh]}\n",
       "", "compare.others[0]"},
      {"quickcell.yaml", "scenario: builtin:paper_scara\ncells: [{name: a}]\nquick: {cells: [b]}\n", "", "quick.cells[0]"},
      {"badvalue.yaml", "scenario: builtin:paper_scara\ncells: [{name: a, set: [trajectory.omega=-1]}]\n", "",
       "cell_name 'a'"},
      {"noctrl.yaml", "scenario: builtin:paper_scara\ncontrollers: [eq30]\ncells: [{name: a}]\n", "", "controller 'eq30'"},
      {"noquick.yaml", "scenario: builtin:paper_scara\ncells: [{name: a}]\n", " --quick", "has no `quick` section"},
      {"twoscen.yaml", "scenario: builtin:paper_scara\ncells: [{name: a}]\n", " builtin:paper_scara", "names its scenario"},
  };
  for (const Case& c : cases) {
    write(c.file, c.text);
    const auto r = run_cli("sweep --study " + c.file + c.args + " -o out", dir);
    EXPECT_EQ(r.code, 2) << c.file << ": " << r.err;
    EXPECT_NE(r.err.find(c.fragment), std::string::npos) << c.file << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << c.file;
  }
  const auto q = run_cli("sweep --quick --grid trajectory.omega=[1] -o out", dir);
  EXPECT_EQ(q.code, 2);
  EXPECT_NE(q.err.find("--quick: only with --study"), std::string::npos) << q.err;
}

// scenarios/paper_load_step.yaml: with the shipped gamma_d the robust term of (10) stays below
// 1e-4 V; with gamma_d, gamma_alpha from the stated rule it works (> 0.1 V rms) and the peak
// error after the 3 N m step at 10 s drops by more than a fifth on both joints (measured over
// 20 s: 8.725 / 7.380 -> 5.854 / 4.045 mrad, docs/reproduction.md; 13 s here to stay fast).
TEST(LoadStep, ScaledRobustTermWorksAndLowersThePeakAfterTheStep) {
  const auto dir = scratch("load_step");
  const auto r = run_cli("montecarlo builtin:paper_load_step --runs 1 --threads 1 --set timing.duration=13 "
                         "--set timing.final_window=2 -o mc", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = csv_rows(slurp(dir / "mc" / "montecarlo.csv"));
  ASSERT_EQ(rows.size(), 1u + 3 * 2);
  const auto& h = rows[0];
  const std::size_t c_ctrl = column(h, "controller"), c_joint = column(h, "joint"),
                    c_settled = column(h, "e_M_settled[rad]"), c_robust = column(h, "rms_u_robust[V]");
  std::map<std::string, std::vector<std::string>> by;  // "controller joint"
  for (std::size_t i = 1; i < rows.size(); ++i) by[rows[i][c_ctrl] + " " + rows[i][c_joint]] = rows[i];
  for (const char* j : {"1", "2"}) {
    const auto& shipped = by.at(std::string("eq29 ") + j);
    const auto& scaled = by.at(std::string("eq29_robust ") + j);
    EXPECT_LT(std::stod(shipped[c_robust]), 1e-4) << j;
    EXPECT_GT(std::stod(scaled[c_robust]), 0.1) << j;
    EXPECT_LT(std::stod(scaled[c_settled]), 0.8 * std::stod(shipped[c_settled])) << j;
  }
}
