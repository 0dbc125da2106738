// The text of one series value (docs/outputs.md "Precision"), written straight into a buffer:
// fixed decimals from an integer (trailing zeros dropped), significant digits, or the shortest
// round-trip text; NaN is an empty field, infinities are inf / -inf.
#pragma once

#include <cstddef>

#include "series_output.hpp"

namespace snarc::app {

/// Room one value may take: put_field writes at most this many characters.
inline constexpr std::size_t kMaxFieldChars = 64;

/// Writes v formatted by f at p (room for kMaxFieldChars) and returns the end of the text.
char* put_field(char* p, double v, const ColumnFormat& f);

}  // namespace snarc::app
