// A minimal JSON writer (internal to snarc::report). Written by hand because the reports need
// only objects, arrays, strings, numbers and booleans, and no JSON library is a dependency of
// the project (nlohmann-json is not installed on the build hosts); escaping is the only
// subtle part and is tested.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace snarc::report::detail {

/// JSON string literal of s, quotes included: ", \ and control characters escaped; other
/// bytes (UTF-8) pass through.
std::string json_quote(std::string_view s);

/// Builds an indented JSON text. Call key() before each member of an object.
class JsonWriter {
 public:
  void begin_object();
  void end_object();
  void begin_array();
  void end_array();
  void key(std::string_view k);
  void value(std::string_view s);
  void value(const char* s) { value(std::string_view(s)); }
  void value(double v);  ///< NaN and infinities become null
  void value(bool b);
  void value(std::uint64_t v);
  void null();
  /// key(k) then value(v).
  template <class T>
  void member(std::string_view k, const T& v) {
    key(k);
    value(v);
  }
  /// A one-line array of numbers.
  void number_array(const std::vector<double>& v);

  const std::string& text() const { return out_; }

 private:
  void before_value();
  void newline();

  std::string out_;
  std::vector<bool> first_;  ///< per open container: no member written yet
  bool after_key_ = false;
};

}  // namespace snarc::report::detail
