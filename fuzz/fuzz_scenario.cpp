// libFuzzer target for the scenario loader: any bytes as a YAML scenario. Loading either
// succeeds or throws a ScenarioError (a message for the user); anything else — a crash, a
// sanitizer report, another exception type — is a bug.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "snarc/io/scenario_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)snarc::io::load_scenario_text(text, "fuzz.yaml");
  } catch (const snarc::io::ScenarioError&) {
    // Expected for bad input.
  }
  return 0;
}
