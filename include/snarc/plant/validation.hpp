// Result of a parameter-struct validate(): ok, or the name of the first offending field.
#pragma once

namespace snarc::plant {

/// Outcome of `Params::validate()`. `field` names the first bad field (static string, never
/// null); it is "" when ok.
struct Validation {
  bool ok = true;
  const char* field = "";
  const char* part = "";  ///< composite params: which part ("motor", "friction", ...), or ""
  int index = -1;         ///< composite params: joint index of the part, or -1

  /// True when the parameters are valid.
  constexpr explicit operator bool() const { return ok; }
};

/// A failed validation naming `field`.
constexpr Validation invalid(const char* field) { return Validation{false, field}; }

}  // namespace snarc::plant
