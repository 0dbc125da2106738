// A fixed-size text line for the console: strings, integers and fixed-point numbers, no
// printf (keeps newlib's formatter and its heap out of the image).
#pragma once

#include <cstddef>
#include <cstdint>

namespace snarc::fw {

class Line {
 public:
  /// Appends text, an integer, or `value` with `decimals` digits after the point.
  Line& str(const char* text);
  Line& num(std::int64_t value);
  Line& fixed(double value, int decimals);

  /// Writes the line and a newline to the console, then clears it.
  void emit();

 private:
  void put(char c);
  static constexpr std::size_t kCapacity = 160;
  char buf_[kCapacity + 2] = {};
  std::size_t len_ = 0;
};

}  // namespace snarc::fw
