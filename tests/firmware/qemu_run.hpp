// Running a firmware image under qemu-system-arm and reading its "key: value" lines.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace snarc::fw::test {

/// Exit status and stdout of one emulator run.
struct QemuResult {
  int exit_code = -1;  ///< emulator exit status (the firmware's semihosting exit code)
  std::string output;  ///< everything the firmware printed
};

/// Runs `image` on mps2-an385 with semihosting and `icount` (e.g. "shift=10"), under
/// `timeout 120`, and captures its output.
QemuResult run_qemu(const std::string& qemu, const std::string& image, const std::string& icount);

/// The lines "key: rest" of `output`, by key.
std::map<std::string, std::string> parse_lines(const std::string& output);

/// The numbers in `text`, in order (e.g. "mean 1172.9 max 1239" -> {1172.9, 1239}).
std::vector<double> numbers(const std::string& text);

}  // namespace snarc::fw::test
