// snarc pil: processor-in-the-loop over a serial line (include/snarc/pil/host.hpp).
#pragma once

#include <memory>

namespace CLI {
class App;
}

namespace snarc::app {

struct PilCli;  // the parsed options (cmd_pil.cpp)

/// The registered subcommand: parsed() after parsing, run() executes it (exit code).
struct PilCommand {
  CLI::App* sub = nullptr;
  std::shared_ptr<PilCli> cli;
  bool parsed() const;
  int run() const;
};

/// Adds `pil` to the application.
PilCommand add_pil(CLI::App& app);

}  // namespace snarc::app
