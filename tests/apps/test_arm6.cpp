// scenarios/arm6_puma.yaml through the real binary: the 6-DOF PUMA 560 on the MuJoCo plant.
// `snarc compare` must succeed, report 6 joints per controller, keep the paper's controller
// (eq. (29) saturation) certified without a single clamp, and end with a final error below
// that of the same controller without learning (Gamma_W = 0) on every joint.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using snarc::test::run_cli;
using snarc::test::scratch;
using snarc::test::slurp;

// A minimal JSON reader, enough for indices.json (objects, arrays, strings without escapes
// beyond \" and \\, numbers, true/false/null).
struct Json {
  enum Kind { Null, Bool, Number, String, Array, Object } kind = Null;
  bool b = false;
  double num = 0;
  std::string str;
  std::vector<Json> arr;
  std::map<std::string, Json> obj;

  const Json& operator[](const std::string& k) const {
    static const Json none;
    const auto it = obj.find(k);
    return it == obj.end() ? none : it->second;
  }
};

class JsonParser {
 public:
  explicit JsonParser(const std::string& s) : s_(s) {}
  bool parse(Json& out) {
    if (!value(out)) return false;
    ws();
    return i_ == s_.size();
  }

 private:
  void ws() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool lit(const char* w) {
    const std::string t(w);
    if (s_.compare(i_, t.size(), t) != 0) return false;
    i_ += t.size();
    return true;
  }
  bool string(std::string& out) {
    if (i_ >= s_.size() || s_[i_] != '"') return false;
    for (++i_; i_ < s_.size(); ++i_) {
      if (s_[i_] == '"') {
        ++i_;
        return true;
      }
      if (s_[i_] == '\\' && i_ + 1 < s_.size()) ++i_;
      out.push_back(s_[i_]);
    }
    return false;
  }
  bool value(Json& v) {
    ws();
    if (i_ >= s_.size()) return false;
    const char c = s_[i_];
    if (c == '{') {
      v.kind = Json::Object;
      ++i_;
      ws();
      if (i_ < s_.size() && s_[i_] == '}') return ++i_, true;
      for (;;) {
        ws();
        std::string k;
        if (!string(k)) return false;
        ws();
        if (i_ >= s_.size() || s_[i_++] != ':') return false;
        if (!value(v.obj[k])) return false;
        ws();
        if (i_ < s_.size() && s_[i_] == ',') {
          ++i_;
          continue;
        }
        return i_ < s_.size() && s_[i_++] == '}';
      }
    }
    if (c == '[') {
      v.kind = Json::Array;
      ++i_;
      ws();
      if (i_ < s_.size() && s_[i_] == ']') return ++i_, true;
      for (;;) {
        v.arr.emplace_back();
        if (!value(v.arr.back())) return false;
        ws();
        if (i_ < s_.size() && s_[i_] == ',') {
          ++i_;
          continue;
        }
        return i_ < s_.size() && s_[i_++] == ']';
      }
    }
    if (c == '"') {
      v.kind = Json::String;
      return string(v.str);
    }
    if (lit("true")) return v.kind = Json::Bool, v.b = true, true;
    if (lit("false")) return v.kind = Json::Bool, v.b = false, true;
    if (lit("null")) return v.kind = Json::Null, true;
    const char* begin = s_.c_str() + i_;
    char* end = nullptr;
    v.num = std::strtod(begin, &end);
    if (end == begin) return false;
    v.kind = Json::Number;
    i_ += static_cast<std::size_t>(end - begin);
    return true;
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

const std::string kArm6 = std::string(SNARC_CLI_SOURCE_DIR) + "/scenarios/arm6_puma.yaml";

TEST(CliArm6, CompareCertifiedAndLearns) {
  const auto dir = scratch("arm6");
  const auto r = run_cli("compare " + kArm6 + " -o out", dir);
  if (r.code == 2 && r.err.find("no MuJoCo backend") != std::string::npos)
    GTEST_SKIP() << "this build has no MuJoCo backend";
  ASSERT_EQ(r.code, 0) << r.err;

  Json doc;
  ASSERT_TRUE(JsonParser(slurp(dir / "out" / "indices.json")).parse(doc)) << "indices.json does not parse";
  ASSERT_EQ(doc["controllers"].kind, Json::Array);
  std::map<std::string, const Json*> by_name;
  for (const Json& c : doc["controllers"].arr) {
    by_name[c["name"].str] = &c;
    EXPECT_EQ(c["joints"].arr.size(), 6u) << c["name"].str;
    EXPECT_TRUE(c["completed"].b) << c["name"].str << ": " << c["error"].str;
  }
  for (const char* n : {"eq29", "eq29_no_network", "tanh", "unsaturated", "pd", "computed_torque"})
    ASSERT_TRUE(by_name.count(n)) << "controller " << n << " missing";

  const Json& eq29 = *by_name["eq29"];
  const Json& frozen = *by_name["eq29_no_network"];
  EXPECT_TRUE(eq29["certified"].b);
  EXPECT_EQ(eq29["clamp_count"].num, 0.0);
  EXPECT_TRUE(by_name["tanh"]->operator[]("certified").b);
  EXPECT_FALSE(by_name["unsaturated"]->operator[]("certified").b);
  ASSERT_EQ(eq29["certified_bound"].arr.size(), 6u);
  for (std::size_t j = 0; j < 6; ++j) {
    const Json& a = eq29["joints"].arr.at(j);
    const Json& b = frozen["joints"].arr.at(j);
    // The certificate holds in the run: the command never exceeds the a priori bound.
    EXPECT_LE(a["u_peak"].num, eq29["certified_bound"].arr[j].num) << "joint " << j + 1;
    EXPECT_EQ(a["frac_at_limit"].num, 0.0) << "joint " << j + 1;
    // Learning: the final error is clearly below the no-learning variant (documented: about
    // 10x or more on every joint; asserted with a margin: at least 3x).
    EXPECT_LT(3.0 * a["e_f"].num, b["e_f"].num) << "joint " << j + 1 << ": e_f " << a["e_f"].num << " vs "
                                                 << b["e_f"].num << " without learning";
  }
}

}  // namespace
