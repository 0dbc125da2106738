// Well-formed UTF-8, for text snarc writes from names it did not choose (a model's joint and
// actuator names are raw bytes): JSON and HTML must stay valid, so a byte that does not start a
// well-formed sequence is written as U+FFFD. Header-only so that snarc::model and
// snarc::report use one rule without linking each other (as input_limit.hpp).
#pragma once

#include <cstddef>
#include <string_view>

namespace snarc::io {

/// Bytes of the well-formed UTF-8 sequence starting at s[i] (1..4), or 0 when it is not one
/// (a stray continuation byte, an overlong form, a surrogate, above U+10FFFF, cut short).
inline std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto b = static_cast<unsigned char>(s[i]);
  const std::size_t n = b < 0x80 ? 1 : (b >= 0xC2 && b < 0xE0) ? 2 : (b >= 0xE0 && b < 0xF0) ? 3 : (b >= 0xF0 && b < 0xF5) ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return 0;
  const auto b1 = n > 1 ? static_cast<unsigned char>(s[i + 1]) : 0u;
  if ((b == 0xE0 && b1 < 0xA0) || (b == 0xED && b1 >= 0xA0) || (b == 0xF0 && b1 < 0x90) || (b == 0xF4 && b1 >= 0x90))
    return 0;  // overlong, surrogate or above U+10FFFF
  return n;
}

/// U+FFFD, the replacement character, in UTF-8.
inline constexpr std::string_view kReplacementUtf8 = "\xEF\xBF\xBD";

}  // namespace snarc::io
