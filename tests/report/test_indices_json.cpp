// indices_json: valid JSON with the documented structure, NaN/inf as null, exact numbers,
// escaped strings.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mini_json.hpp"
#include "snarc/report/report.hpp"
#include "synthetic_run.hpp"

using snarc::test::Json;
using snarc::test::parse_json;

namespace {

// Two synthetic runs, the second one failed and carries awkward values.
std::vector<snarc::sim::RunResult> two_runs() {
  auto a = snarc::test::synthetic_run("snarc_eq29", 50, 5.0, 1.0);
  auto b = snarc::test::synthetic_run("pd \"baseline\"\n\\tab\t", 50, 5.0, 2.0);
  b.type = "pd";
  b.certified = false;
  b.certified_bound.clear();
  b.has_task = false;
  b.completed = false;
  b.error = "diverged at t = 1.5 s, joint 2";
  b.joints[0].rms_e = std::numeric_limits<double>::quiet_NaN();
  b.joints[1].tv_per_s = -std::numeric_limits<double>::infinity();
  b.joints[1].e_f = 0.1 + 0.2;  // needs 17 digits to read back exactly
  return {a, b};
}

}  // namespace

// The whole text parses and has every documented key.
TEST(IndicesJson, StructureAndKeys) {
  const std::string text = snarc::report::indices_json(snarc::test::synthetic_scenario(), two_runs());
  Json doc;
  ASSERT_NO_THROW(doc = parse_json(text)) << text;
  EXPECT_EQ(doc["scenario"].str, "synthetic");
  EXPECT_EQ(doc["units"]["e"].str, "rad");
  EXPECT_EQ(doc["units"]["u"].str, "V");
  EXPECT_EQ(doc["units"]["task"].str, "mm");
  ASSERT_EQ(doc["controllers"].items.size(), 2u);
  const Json& c = doc["controllers"][0];
  for (const char* k : {"name", "type", "certified", "certified_bound", "clamp_count", "rejected_samples", "completed",
                        "error", "joints", "task"})
    EXPECT_TRUE(c.has(k)) << k;
  EXPECT_EQ(c["name"].str, "snarc_eq29");
  EXPECT_TRUE(c["certified"].b);
  EXPECT_EQ(c["clamp_count"].number, 3.0);
  EXPECT_EQ(c["rejected_samples"].number, 1.0);
  ASSERT_EQ(c["joints"].items.size(), 2u);
  for (const char* k : {"rms_e", "rms_u", "e_M", "e_f", "u_peak", "u_peak_applied", "frac_at_limit", "tv_per_s"})
    EXPECT_EQ(c["joints"][0][k].kind, Json::Kind::Number) << k;
  EXPECT_EQ(c["joints"][0]["rms_e"].number, 0.0211701);
  EXPECT_EQ(c["joints"][1]["u_peak"].number, 12.25);
  EXPECT_EQ(c["task"]["rms_mm"].number, 3.25);
  EXPECT_EQ(c["task"]["max_mm"].number, 41.5);
  EXPECT_EQ(c["task"]["final_max_mm"].number, 0.75);
  // The infinite certified bound of joint 2 is null.
  ASSERT_EQ(c["certified_bound"].items.size(), 2u);
  EXPECT_EQ(c["certified_bound"][0].number, 23.0);
  EXPECT_EQ(c["certified_bound"][1].kind, Json::Kind::Null);
  EXPECT_EQ(doc["settle_time_s"].number, 1.0);
  EXPECT_EQ(c["joints"][0]["e_M_settled"].kind, Json::Kind::Number);
  EXPECT_FALSE(c["joints"][0].has("terms"));  // the synthetic run has no terms of (10)
}

// The terms of (10) appear when the run has them.
TEST(IndicesJson, TermsOfTheControlLaw) {
  auto runs = two_runs();
  runs[0].joints[1].e_M_settled = 0.004;
  runs[0].joints[1].rms_u_feedback = 0.5;
  runs[0].joints[1].rms_u_network = 6.0;
  runs[0].joints[1].rms_u_robust = 1e-5;
  runs[0].joints[1].peak_u_robust = 3e-5;
  const Json doc = parse_json(snarc::report::indices_json(snarc::test::synthetic_scenario(), runs));
  const Json& j = doc["controllers"][0]["joints"][1];
  EXPECT_EQ(j["e_M_settled"].number, 0.004);
  EXPECT_EQ(j["terms"]["rms_feedback"].number, 0.5);
  EXPECT_EQ(j["terms"]["rms_network"].number, 6.0);
  EXPECT_EQ(j["terms"]["rms_robust"].number, 1e-5);
  EXPECT_EQ(j["terms"]["peak_robust"].number, 3e-5);
}

// Failed run: no task block, NaN and -inf are null, strings round-trip through escaping.
TEST(IndicesJson, NonFiniteEscapesAndPrecision) {
  const std::string text = snarc::report::indices_json(snarc::test::synthetic_scenario(), two_runs());
  EXPECT_EQ(text.find("nan"), std::string::npos);
  EXPECT_EQ(text.find("inf"), std::string::npos);
  const Json doc = parse_json(text);
  const Json& c = doc["controllers"][1];
  EXPECT_EQ(c["name"].str, "pd \"baseline\"\n\\tab\t");
  EXPECT_FALSE(c.has("task"));
  EXPECT_FALSE(c["completed"].b);
  EXPECT_EQ(c["error"].str, "diverged at t = 1.5 s, joint 2");
  EXPECT_EQ(c["certified_bound"].items.size(), 0u);
  EXPECT_EQ(c["joints"][0]["rms_e"].kind, Json::Kind::Null);
  EXPECT_EQ(c["joints"][1]["tv_per_s"].kind, Json::Kind::Null);
  EXPECT_EQ(c["joints"][1]["e_f"].number, 0.1 + 0.2);
}

// Torque-commanded plants label u in N m; an empty comparison is still valid JSON.
TEST(IndicesJson, UnitsAndEmpty) {
  auto s = snarc::test::synthetic_scenario();
  s.plant.motors_enabled = false;
  s.name = "tab\there";
  const Json doc = parse_json(snarc::report::indices_json(s, {}));
  EXPECT_EQ(doc["units"]["u"].str, "N m");
  EXPECT_EQ(doc["scenario"].str, "tab\there");
  EXPECT_EQ(doc["controllers"].kind, Json::Kind::Array);
  EXPECT_TRUE(doc["controllers"].items.empty());
}

// Control characters are \u-escaped.
TEST(IndicesJson, ControlCharacters) {
  auto s = snarc::test::synthetic_scenario();
  s.name = std::string("a\x01z", 3);
  const std::string text = snarc::report::indices_json(s, {});
  EXPECT_NE(text.find("a\\u0001z"), std::string::npos);
  EXPECT_EQ(parse_json(text)["scenario"].str, s.name);
}

// Names are raw bytes (a model's joint names): UTF-8 passes through, other bytes become U+FFFD,
// so the document stays valid JSON in UTF-8.
TEST(IndicesJson, BytesThatAreNotUtf8) {
  auto s = snarc::test::synthetic_scenario();
  s.name = "caf\xC3\xA9 j\xE9 \xF0\x9F\x99\x82 \xC0\xAF \xED\xA0\x80 end\xE2\x82";
  const std::string text = snarc::report::indices_json(s, {});
  EXPECT_NE(text.find("caf\xC3\xA9 j\\ufffd \xF0\x9F\x99\x82 \\ufffd\\ufffd \\ufffd\\ufffd\\ufffd end\\ufffd\\ufffd"),
            std::string::npos)
      << text.substr(0, 200);
}
