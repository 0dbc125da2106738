// Scenarios embedded in the binary at build time (scenarios/*.yaml), so that `snarc compare`
// works from any folder.
#pragma once

#include <string>
#include <vector>

namespace snarc::app {

struct Builtin {
  const char* name;  ///< e.g. "paper_scara"
  const char* text;  ///< the YAML file as it was at build time
};

/// All embedded scenarios; the first is the default of `snarc compare`.
const std::vector<Builtin>& builtin_scenarios();

}  // namespace snarc::app
