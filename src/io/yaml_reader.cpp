// Typed access to YAML nodes with field paths and located, explained errors.
#include "yaml_reader.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <system_error>

namespace snarc::io::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Path a is p or below p: "p", "p.x", "p[3]".
bool at_or_below(const std::string& a, const std::string& p) {
  if (a.size() < p.size() || a.compare(0, p.size(), p) != 0) return false;
  return a.size() == p.size() || a[p.size()] == '.' || a[p.size()] == '[';
}

// Parse a YAML float scalar exactly (from_chars) incl. .inf/.nan; false if not a number.
bool parse_double(const std::string& text, double& out) {
  std::string t = text;
  bool neg = false;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) {
    neg = t[0] == '-';
    t.erase(0, 1);
  }
  if (t == ".inf" || t == ".Inf" || t == ".INF") {
    out = neg ? -kInf : kInf;
    return true;
  }
  if (t == ".nan" || t == ".NaN" || t == ".NAN") {
    out = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (t.empty() || t[0] == '+' || t[0] == '-') return false;
  double x = 0.0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), x, std::chars_format::general);
  if (r.ec != std::errc() || r.ptr != t.data() + t.size()) return false;
  out = neg ? -x : x;
  return true;
}

}  // namespace

// Range texts and membership.
std::string Range::text() const {
  std::string s = allow_inf ? "a number" : "a finite number";
  const bool has_lo = lo > -kInf, has_hi = hi < kInf;
  if (has_lo && has_hi) {
    s += std::string(" in ") + (lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) +
         (hi_open ? ")" : "]");
  } else if (has_lo) {
    s += std::string(lo_open ? " > " : " >= ") + number_text(lo);
  } else if (has_hi) {
    s += std::string(hi_open ? " < " : " <= ") + number_text(hi);
  }
  if (allow_inf) s += " (or .inf)";
  return s;
}

bool Range::contains(double x) const {
  if (std::isnan(x)) return false;
  if (std::isinf(x)) return allow_inf && x > 0 && hi == kInf;
  if (lo_open ? !(x > lo) : !(x >= lo)) return false;
  if (hi_open ? !(x < hi) : !(x <= hi)) return false;
  return true;
}

Range any_number() { return {-kInf, kInf, false, false, false}; }
Range positive() { return {0.0, kInf, true, false, false}; }
Range non_negative() { return {0.0, kInf, false, false, false}; }
Range closed(double lo, double hi) { return {lo, hi, false, false, false}; }
Range positive_or_inf() { return {0.0, kInf, true, false, true}; }
Range at_least(double lo) { return {lo, kInf, false, false, false}; }
Range greater_than(double lo) { return {lo, kInf, true, false, false}; }
Range open_closed(double lo, double hi) { return {lo, hi, true, false, false}; }

// Shortest round-trip text.
std::string number_text(double x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  // Shortest form; plain decimals when they are barely longer (0.0001 rather than 1e-04).
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string shortest(buf, r.ptr);
  const double ax = std::fabs(x);
  if (ax >= 1e-6 && ax < 1e15) {
    char fb[64];
    const auto f = std::to_chars(fb, fb + sizeof fb, x, std::chars_format::fixed);
    if (f.ec == std::errc() && static_cast<std::size_t>(f.ptr - fb) <= shortest.size() + 3) return std::string(fb, f.ptr);
  }
  return shortest;
}

std::string one_of(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) s += i + 1 == names.size() ? " or " : ", ";
    s += names[i];
  }
  return s;
}

std::string child_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// ---- Value ----

Value Value::at(std::size_t i) const {
  return Value(*ctx_, node_[i], path_ + "[" + std::to_string(i) + "]");
}

std::string Value::found() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing";
  if (node_.IsMap()) return "a mapping";
  if (node_.IsSequence())
    return "a sequence of " + std::to_string(node_.size()) + (node_.size() == 1 ? " item" : " items");
  std::string t = node_.Scalar();
  if (t.size() > 48) t = t.substr(0, 45) + "...";
  if (t.empty()) return "an empty string";
  double x = 0.0;
  if (parse_double(t, x)) return t;
  return "'" + t + "'";
}

bool Value::from_override() const {
  for (const auto& o : ctx_->overrides) {
    if (at_or_below(path_, o.first)) return true;
    // A mapping created on the way to an override has no position in the file.
    if (at_or_below(o.first, path_) && node_.Mark().is_null()) return true;
  }
  return false;
}

void Value::fail(const std::string& found_text, const std::string& allowed) const {
  // Attribute to the --set that wrote the node, else to the file position.
  for (const auto& o : ctx_->overrides) {
    if (at_or_below(path_, o.first) || (at_or_below(o.first, path_) && node_.Mark().is_null()))
      throw ScenarioError("--set " + o.second, 0, 0, path_, found_text, allowed);
  }
  const YAML::Mark m = node_.Mark();
  const bool known = !m.is_null();
  throw ScenarioError(ctx_->file, known ? m.line + 1 : 0, known ? m.column + 1 : 0, path_, found_text,
                      allowed);
}

void Value::fail_detail(const std::string& detail) const {
  for (const auto& o : ctx_->overrides) {
    if (at_or_below(path_, o.first))
      throw ScenarioError("--set " + o.second, 0, 0, path_, "", "", detail);
  }
  const YAML::Mark m = node_.Mark();
  const bool known = !m.is_null();
  throw ScenarioError(ctx_->file, known ? m.line + 1 : 0, known ? m.column + 1 : 0, path_, "", "",
                      detail);
}

double Value::number(const Range& r) const {
  double x = 0.0;
  if (!node_.IsScalar() || !parse_double(node_.Scalar(), x)) fail_allowed(r.text());
  if (!r.contains(x)) fail_allowed(r.text());
  return x;
}

long long Value::integer(long long lo, long long hi) const {
  const std::string allowed = "an integer in " + std::to_string(lo) + ".." + std::to_string(hi);
  if (!node_.IsScalar()) fail_allowed(allowed);
  const std::string& t = node_.Scalar();
  long long x = 0;
  const char* b = t.data();
  if (!t.empty() && t[0] == '+') ++b;
  const auto r = std::from_chars(b, t.data() + t.size(), x);
  if (r.ec != std::errc() || r.ptr != t.data() + t.size() || x < lo || x > hi) fail_allowed(allowed);
  return x;
}

std::uint64_t Value::uint64() const {
  const std::string allowed = "an integer in 0..18446744073709551615";
  if (!node_.IsScalar()) fail_allowed(allowed);
  const std::string& t = node_.Scalar();
  std::uint64_t x = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), x);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size()) fail_allowed(allowed);
  return x;
}

bool Value::boolean() const {
  if (node_.IsScalar()) {
    const std::string& t = node_.Scalar();
    if (t == "true" || t == "True" || t == "yes") return true;
    if (t == "false" || t == "False" || t == "no") return false;
  }
  fail_allowed("true or false");
}

std::string Value::string() const {
  if (!node_.IsScalar() || node_.Scalar().empty()) fail_allowed("a non-empty string");
  return node_.Scalar();
}

std::size_t Value::choice(std::initializer_list<const char*> names) const {
  std::vector<std::string> all(names.begin(), names.end());
  if (node_.IsScalar()) {
    for (std::size_t i = 0; i < all.size(); ++i)
      if (node_.Scalar() == all[i]) return i;
  }
  fail_allowed(one_of(all));
}

// ---- Map ----

Map::Map(const Value& v, std::vector<std::string> allowed) : self_(v), allowed_(std::move(allowed)) {
  if (!v.is_map()) v.fail_allowed("a mapping with keys " + one_of(allowed_));
  if (v.node().IsNull()) return;
  // Every key must be a known, unique scalar.
  std::set<std::string> seen;
  for (auto it = v.node().begin(); it != v.node().end(); ++it) {
    const YAML::Node k = it->first;
    Value key(v.context(), k, v.path());
    if (!k.IsScalar()) key.fail("a non-scalar key", "one of the keys " + one_of(allowed_));
    const std::string name = k.Scalar();
    Value named(v.context(), k, child_path(v.path(), name));
    bool known = false;
    for (const auto& a : allowed_) known = known || a == name;
    if (!known) named.fail("unknown key '" + name + "'", "one of the keys " + one_of(allowed_));
    if (!seen.insert(name).second) named.fail("key '" + name + "' a second time", "each key once");
  }
}

bool Map::has(const std::string& key) const {
  if (self_.node().IsNull()) return false;
  return static_cast<bool>(self_.node()[key]);
}

Value Map::get(const std::string& key) const {
  return Value(self_.context(), self_.node()[key], child_path(self_.path(), key));
}

Value Map::require(const std::string& key) const {
  if (!has(key)) self_.fail("no key '" + key + "'", "a mapping with the required key '" + key + "'");
  return get(key);
}

void Map::number(const std::string& key, double& out, const Range& r) const {
  if (has(key)) out = get(key).number(r);
}
void Map::boolean(const std::string& key, bool& out) const {
  if (has(key)) out = get(key).boolean();
}
void Map::integer(const std::string& key, int& out, int lo, int hi) const {
  if (has(key)) out = static_cast<int>(get(key).integer(lo, hi));
}
void Map::uint64(const std::string& key, std::uint64_t& out) const {
  if (has(key)) out = get(key).uint64();
}
void Map::string(const std::string& key, std::string& out) const {
  if (has(key)) out = get(key).string();
}

// Broadcast a number or take exactly n.
void per_joint(const Value& v, std::size_t n, std::vector<double>& out, const Range& r,
               const std::string& what) {
  out.resize(n);
  if (v.is_scalar()) {
    const double x = v.number(r);
    for (auto& e : out) e = x;
    return;
  }
  const std::string allowed = "a number or a sequence of " + std::to_string(n) + " " + what +
                              ", each " + r.text();
  if (!v.is_seq() || v.size() != n) v.fail_allowed(allowed);
  for (std::size_t i = 0; i < n; ++i) out[i] = v.at(i).number(r);
}

}  // namespace snarc::io::detail
