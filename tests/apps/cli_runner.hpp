// Runs the snarc binary as a child process and captures exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace snarc::test {

struct CliResult {
  int code = -1;
  std::string out, err;
};

/// A fresh, empty scratch folder for one test.
inline std::filesystem::path scratch(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("snarc_cli_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `snarc <args>` in folder cwd (args are passed through the shell: no quotes needed here).
inline CliResult run_cli(const std::string& args, const std::filesystem::path& cwd) {
  // Captures go to this process's own scratch root, never into cwd (may be the source tree).
  const auto root = std::filesystem::temp_directory_path() / ("snarc_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(root);
  const auto o = root / ".stdout", e = root / ".stderr";
  const std::string cmd = "cd '" + cwd.string() + "' && '" + std::string(SNARC_CLI) + "' " + args + " > '" +
                          o.string() + "' 2> '" + e.string() + "' < /dev/null";
  const int st = std::system(cmd.c_str());
  CliResult r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(o);
  r.err = slurp(e);
  std::filesystem::remove(o);
  std::filesystem::remove(e);
  return r;
}

}  // namespace snarc::test
