// snarc show: the resolved scenario (every default filled in) as YAML on stdout.
#include <iostream>

#include "commands.hpp"
#include "snarc/io/scenario_io.hpp"

namespace snarc::app {

int cmd_show(const Options& o) {
  const sim::Scenario s = load(o);
  std::cout << io::dump_scenario(s);
  return kOk;
}

}  // namespace snarc::app
