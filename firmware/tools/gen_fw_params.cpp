// gen_fw_params SCENARIO.yaml CONTROLLER OUT.hpp [SOURCE_LABEL]: writes the firmware's scenario
// header (see fw_params_gen.hpp). OUT is rewritten only when its content changes, so the
// firmware is not rebuilt needlessly. Exit status 0 on success, 1 with a message otherwise.
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "fw_params_gen.hpp"
#include "snarc/io/scenario_io.hpp"

int main(int argc, char** argv) {
  if (argc < 4 || argc > 5) {
    std::cerr << "usage: gen_fw_params SCENARIO.yaml CONTROLLER OUT.hpp [SOURCE_LABEL]\n";
    return 1;
  }
  try {
    const std::string label = argc == 5 ? argv[4] : argv[1];
    const std::string text = snarc::fw::gen::scenario_header(snarc::io::load_scenario(argv[1]), argv[2], label);
    std::ifstream in(argv[3], std::ios::binary);
    std::ostringstream old;
    old << in.rdbuf();
    if (in && old.str() == text) return 0;
    std::ofstream out(argv[3], std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) {
      std::cerr << "gen_fw_params: cannot write " << argv[3] << "\n";
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "gen_fw_params: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
