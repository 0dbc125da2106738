// snarc pil SCENARIO --port PATH: the scenario's plant on the host, its controller on the board.
#include "cmd_pil.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <set>
#include <vector>

#include "commands.hpp"
#include "snarc/pil/host.hpp"

namespace snarc::app {

struct PilCli {
  Options base;
  pil::HostOptions host;
  std::vector<std::uint32_t> corrupt_tx, drop_tx, corrupt_rx;
};

bool PilCommand::parsed() const { return sub != nullptr && sub->parsed(); }

int PilCommand::run() const {
  PilCli& c = *cli;
  c.host.corrupt_tx = {c.corrupt_tx.begin(), c.corrupt_tx.end()};
  c.host.drop_tx = {c.drop_tx.begin(), c.drop_tx.end()};
  c.host.corrupt_rx = {c.corrupt_rx.begin(), c.corrupt_rx.end()};
  const sim::Scenario s = load(c.base);
  pil::HostReport rep;
  try {
    return pil::run_host(s, c.host, rep, std::cout, std::cerr);
  } catch (const std::runtime_error& e) {  // the line: open, connect, read, write
    std::cerr << "error: " << e.what() << "\n";
    return kOther;
  }
}

PilCommand add_pil(CLI::App& app) {
  PilCommand p;
  p.cli = std::make_shared<PilCli>();
  PilCli& c = *p.cli;
  auto* s = app.add_subcommand("pil", "Processor in the loop: the scenario's plant here, its snarc controller on a board "
                                      "(serial device, pty or QEMU's Unix socket); u compared with the host's each sample");
  p.sub = s;
  s->add_option("scenario", c.base.scenario, "Scenario YAML file (default: builtin:paper_scara)");
  s->add_option("--port", c.host.port, "Serial device (/dev/ttyACM0), pty, or Unix socket (QEMU -serial unix:PATH,server=on)")
      ->required();
  s->add_option("--set", c.base.sets, "Override a scenario value before validation (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  s->add_option("--controller", c.host.controller, "The snarc controller (default: the first)");
  s->add_option("--duration", c.host.duration, "Run length, s (default: the scenario's timing.duration)")
      ->check(CLI::Range(0.001, 4000.0));
  s->add_option("--baud", c.host.baud, "Baud rate of a tty (ignored for sockets and ptys)")
      ->capture_default_str()
      ->check(CLI::Range(1200, 4000000));
  s->add_option("--timeout-ms", c.host.timeout_ms, "Wait for each answer, ms (then a retransmission)")
      ->capture_default_str()
      ->check(CLI::Range(1, 600000));
  s->add_option("--retries", c.host.retries, "Retransmissions per sample before the run fails")
      ->capture_default_str()
      ->check(CLI::Range(0, 100));
  s->add_option("--tolerance", c.host.tolerance, "Largest |u_board - u_host| accepted, V")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e3));
  s->add_option("--corrupt-tx", c.corrupt_tx, "Test: change one byte of this sample's first measurement frame (repeatable)");
  s->add_option("--drop-tx", c.drop_tx, "Test: do not send this sample's first measurement frame (repeatable)");
  s->add_option("--corrupt-rx", c.corrupt_rx, "Test: change one byte of this sample's first answer on receipt (repeatable)");
  return p;
}

}  // namespace snarc::app
