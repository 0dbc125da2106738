// The check every report.html test makes: each element with data-path and data-raw holds the
// value the output's JSON has at that dotted path ("controllers.0.joints.1.e_f").
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <regex>
#include <string>

#include "mini_json.hpp"

namespace snarc::test {

/// The value at a dotted path of a parsed document (array positions as numbers).
inline const Json& at_path(const Json& root, const std::string& path) {
  const Json* v = &root;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (v->kind == Json::Kind::Array)
      v = &(*v)[static_cast<std::size_t>(std::stoul(part))];
    else
      v = &(*v)[part];
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return *v;
}

/// Checks every (data-path, data-raw) of the page against json (gtest failures name the path);
/// returns how many were checked.
inline std::size_t expect_cells_equal_json(const std::string& page, const std::string& json) {
  const Json doc = JsonParser(json).parse();
  const std::regex cell("data-path=\"([^\"]+)\" data-raw=\"([^\"]*)\"");
  std::size_t checked = 0;
  for (auto it = std::sregex_iterator(page.begin(), page.end(), cell); it != std::sregex_iterator(); ++it) {
    const std::string path = (*it)[1], raw = (*it)[2];
    const Json& v = at_path(doc, path);
    if (v.kind == Json::Kind::Bool) {
      EXPECT_EQ(raw, v.b ? "true" : "false") << path;
    } else if (v.kind == Json::Kind::Null) {
      EXPECT_EQ(raw, "null") << path;
    } else {
      EXPECT_EQ(v.kind, Json::Kind::Number) << path;
      EXPECT_EQ(std::stod(raw), v.number) << path;
    }
    ++checked;
  }
  return checked;
}

}  // namespace snarc::test
