// Study files (include/snarc/io/study_io.hpp): strict reading with located errors.
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "snarc/io/study_io.hpp"
#include "yaml_reader.hpp"

namespace snarc::io {

namespace {

using detail::Context;
using detail::Map;
using detail::Value;

constexpr long long kMaxDraws = 100000000LL;

int line_of(const Value& v) { return v.node().Mark().is_null() ? 0 : v.node().Mark().line + 1; }

// A list of non-empty strings (null = empty); `check` validates each item.
template <class F>
std::vector<std::string> strings(const Value& v, const char* allowed, F check) {
  std::vector<std::string> out;
  if (v.node().IsNull()) return out;
  if (!v.is_seq()) v.fail_allowed(allowed);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Value e = v.at(i);
    if (!e.is_scalar() || e.node().Scalar().empty()) e.fail_allowed(allowed);
    check(e);
    out.push_back(e.node().Scalar());
  }
  return out;
}

// "path=value" with a non-empty path.
void check_set(const Value& e) {
  const std::string& t = e.node().Scalar();
  const auto eq = t.find('=');
  if (eq == std::string::npos || eq == 0 || t.find_first_not_of(" \t") == eq)
    e.fail_allowed("an override path=value, e.g. trajectory.omega=2");
}

std::vector<std::string> sets(const Value& v) {
  return strings(v, "a list of overrides path=value", check_set);
}

bool name_ok(const std::string& n) {
  if (n.empty()) return false;
  for (char c : n) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
                    c == '=' || c == '+' || c == '-';
    if (!ok) return false;
  }
  return true;
}

const char* kNameAllowed = "a name of letters, digits and _ . = + -";

std::vector<std::string> names(const Value& v) {
  std::vector<std::string> out = strings(v, "a list of names", [](const Value& e) {
    if (!name_ok(e.node().Scalar())) e.fail_allowed(kNameAllowed);
  });
  std::set<std::string> seen;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!seen.insert(out[i]).second) v.at(i).fail(out[i], "a name not given twice in this list");
  return out;
}

}  // namespace

StudyFile load_study(const std::string& path) {
  namespace fs = std::filesystem;
  const std::string text = detail::read_input_text(path, "study");
  YAML::Node root = detail::parse_yaml_text(text, path, "study");
  Context ctx;
  ctx.file = path;
  if (!root.IsDefined() || root.IsNull() || !root.IsMap())
    throw ScenarioError(path, 1, 1, "", "a document that is not a mapping",
                        "a mapping with keys name, scenario, set, controllers, cells, grid, draws, seed, compare, quick");
  const Value top(ctx, root, "");
  const Map m(top, {"name", "scenario", "set", "controllers", "cells", "grid", "draws", "seed", "compare", "quick"});
  StudyFile f;
  f.file = path;
  f.name = fs::path(path).stem().string();
  m.string("name", f.name);
  // The scenario: builtin:<name> as it is, a file relative to the study's folder.
  const std::string sc = m.require("scenario").string();
  std::error_code ec;
  f.scenario = sc.rfind("builtin:", 0) == 0 || fs::path(sc).is_absolute()
                   ? sc
                   : (fs::absolute(fs::path(path), ec).parent_path() / sc).lexically_normal().string();
  if (m.has("set")) f.sets = sets(m.get("set"));
  if (m.has("controllers")) f.controllers = names(m.get("controllers"));
  if (m.has("cells")) {
    const Value cs = m.get("cells");
    if (!cs.is_seq() || cs.size() == 0) cs.fail_allowed("a non-empty list of cells {name, set}");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const Map c(cs.at(i), {"name", "set"});
      StudyFile::Cell cell;
      const Value n = c.require("name");
      cell.name = n.string();
      if (!name_ok(cell.name)) n.fail_allowed(kNameAllowed);
      if (!seen.insert(cell.name).second) n.fail(cell.name, "a cell name not used by an earlier cell");
      if (c.has("set")) cell.sets = sets(c.get("set"));
      f.cells.push_back(std::move(cell));
    }
  }
  if (m.has("grid")) {
    const Value g = m.get("grid");
    for (std::size_t i = 0; i < strings(g, "a list of grid specs path=lo:hi:count or path=[v1,...]", check_set).size(); ++i)
      f.grids.push_back({g.at(i).node().Scalar(), line_of(g.at(i))});
  }
  if (f.cells.empty() && f.grids.empty()) m.self().fail("no cells and no grid", "a study with `cells`, `grid` or both");
  if (m.has("draws")) f.draws = static_cast<std::size_t>(m.get("draws").integer(0, kMaxDraws));
  m.uint64("seed", f.seed);
  if (m.has("compare")) {
    const Map c(m.get("compare"), {"reference", "others", "tolerance"});
    const Value ref = c.require("reference");
    f.reference = ref.string();
    const Value o = c.require("others");
    f.others = names(o);
    if (f.others.empty()) o.fail_allowed("at least one controller to compare with");
    for (std::size_t i = 0; i < f.others.size(); ++i)
      if (f.others[i] == f.reference) o.at(i).fail(f.others[i], "a controller other than the reference");
    c.number("tolerance", f.tolerance, detail::Range{0, 1, true, true, false});
    // Named controllers must be kept.
    if (!f.controllers.empty()) {
      const auto kept = [&](const std::string& n) {
        for (const auto& k : f.controllers)
          if (k == n) return true;
        return false;
      };
      if (!kept(f.reference)) ref.fail(f.reference, "one of the study's controllers (" + detail::one_of(f.controllers) + ")");
      for (std::size_t i = 0; i < f.others.size(); ++i)
        if (!kept(f.others[i])) o.at(i).fail(f.others[i], "one of the study's controllers (" + detail::one_of(f.controllers) + ")");
    }
  }
  if (m.has("quick")) {
    f.has_quick = true;
    const Map q(m.get("quick"), {"cells", "draws", "set"});
    if (q.has("cells")) {
      const Value qc = q.get("cells");
      f.quick_cells = names(qc);
      for (std::size_t i = 0; i < f.quick_cells.size(); ++i) {
        bool found = false;
        std::vector<std::string> all;
        for (const auto& c : f.cells) {
          found = found || c.name == f.quick_cells[i];
          all.push_back(c.name);
        }
        if (!found) qc.at(i).fail(f.quick_cells[i], all.empty() ? "no names (the study has no cells)" : "a cell of the study (" + detail::one_of(all) + ")");
      }
    }
    f.quick_draws = f.draws;
    if (q.has("draws")) f.quick_draws = static_cast<std::size_t>(q.get("draws").integer(0, kMaxDraws));
    if (q.has("set")) f.quick_sets = sets(q.get("set"));
  }
  return f;
}

}  // namespace snarc::io
