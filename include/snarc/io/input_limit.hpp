// The input size limit shared by every file snarc reads (scenarios, trajectory tables, model
// files, their includes and meshes): 16 MiB, or the SNARC_MAX_INPUT_BYTES environment variable.
// Header-only so that snarc::io and snarc::model use one rule without linking each other.
#pragma once

#include <cstdint>
#include <cstdlib>

namespace snarc::io {

/// Bytes: SNARC_MAX_INPUT_BYTES when it is a positive integer, else 16 MiB.
inline std::uintmax_t input_limit_from_env() {
  if (const char* v = std::getenv("SNARC_MAX_INPUT_BYTES")) {
    char* end = nullptr;
    const unsigned long long n = std::strtoull(v, &end, 10);
    if (end != v && *end == '\0' && n > 0) return n;
  }
  return std::uintmax_t{16} << 20;
}

}  // namespace snarc::io
