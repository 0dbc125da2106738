// Internal: typed, path-tracking access to a YAML tree. Every read names the field path and
// fails with a ScenarioError carrying file, line, what was found and what is allowed.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "snarc/io/scenario_io.hpp"

namespace snarc::io::detail {

/// Where the tree came from: file name, folder for relative paths, applied overrides.
struct Context {
  std::string file;
  std::string base_dir;
  /// (normalized path, original text) of each --set, in order.
  std::vector<std::pair<std::string, std::string>> overrides;
};

/// Allowed interval of a number; `text` says it in words for messages.
struct Range {
  double lo, hi;
  bool lo_open, hi_open;
  bool allow_inf;  ///< +inf accepted (e.g. an unlimited torque)
  std::string text() const;
  bool contains(double x) const;
};
Range any_number();
Range positive();
Range non_negative();
Range closed(double lo, double hi);
Range positive_or_inf();
Range at_least(double lo);
Range greater_than(double lo);
Range open_closed(double lo, double hi);

/// Shortest text that parses back to exactly x (".inf", "-.inf", ".nan" for non-finite).
std::string number_text(double x);

/// One node of the tree with its field path.
class Value {
 public:
  Value(const Context& ctx, YAML::Node node, std::string path)
      : ctx_(&ctx), node_(std::move(node)), path_(std::move(path)) {}

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  const Context& context() const { return *ctx_; }
  bool is_map() const { return node_.IsMap() || node_.IsNull(); }  ///< null = empty mapping
  bool is_seq() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  std::size_t size() const { return node_.IsSequence() ? node_.size() : 0; }

  /// Element i of a sequence ("path[i]").
  Value at(std::size_t i) const;
  /// How the node looks, for "found ...": the scalar text, "a mapping", "a sequence of 3".
  std::string found() const;
  /// True when the node (or the folder it sits in) was written by a --set override.
  bool from_override() const;

  /// Throws ScenarioError at this node.
  [[noreturn]] void fail(const std::string& found, const std::string& allowed) const;
  [[noreturn]] void fail_allowed(const std::string& allowed) const { fail(found(), allowed); }
  [[noreturn]] void fail_detail(const std::string& detail) const;

  double number(const Range& r) const;
  long long integer(long long lo, long long hi) const;
  std::uint64_t uint64() const;
  bool boolean() const;
  std::string string() const;  ///< a non-empty scalar
  /// Index of the scalar among `names` (fails listing them).
  std::size_t choice(std::initializer_list<const char*> names) const;

 private:
  const Context* ctx_;
  YAML::Node node_;
  std::string path_;
};

/// A mapping whose keys are checked against an allowed list at construction (unknown or
/// duplicate keys fail, listing the allowed ones). Missing keys are simply absent.
class Map {
 public:
  Map(const Value& v, std::vector<std::string> allowed);

  const Value& self() const { return self_; }
  bool has(const std::string& key) const;
  /// The value at key (precondition: has(key)); its path is "path.key".
  Value get(const std::string& key) const;
  /// Fails at this mapping when a required key is missing.
  Value require(const std::string& key) const;

  // Overlay readers: assign only when the key is present.
  void number(const std::string& key, double& out, const Range& r) const;
  void boolean(const std::string& key, bool& out) const;
  void integer(const std::string& key, int& out, int lo, int hi) const;
  void uint64(const std::string& key, std::uint64_t& out) const;
  void string(const std::string& key, std::string& out) const;

 private:
  Value self_;
  std::vector<std::string> allowed_;
};

/// "a, b or c".
std::string one_of(const std::vector<std::string>& names);

/// Per-joint values: a number (used for every joint) or a sequence of exactly n numbers.
/// Overlays `out` (resized to n).
void per_joint(const Value& v, std::size_t n, std::vector<double>& out, const Range& r,
               const std::string& what = "numbers (one per joint)");

/// "path.key" / "path[i]" helpers.
std::string child_path(const std::string& path, const std::string& key);

/// Overrides: applies one "key.path=value" and returns the normalized path it set.
std::string apply_override_path(YAML::Node& root, const std::string& text);

/// A YAML input file's text (regular files only, at most max_input_bytes()); `what` names
/// the kind in messages ("scenario", "study"). Throws ScenarioError.
std::string read_input_text(const std::string& path, const std::string& what);

/// Parses one YAML document (nesting depth and a second document refused). Throws ScenarioError.
YAML::Node parse_yaml_text(const std::string& text, const std::string& name, const std::string& what);

}  // namespace snarc::io::detail
