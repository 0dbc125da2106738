// popen-based emulator run; the exit status comes from pclose().
#include "qemu_run.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace snarc::fw::test {

QemuResult run_qemu(const std::string& qemu, const std::string& image, const std::string& icount) {
  const std::string cmd = "timeout 120 '" + qemu + "' -M mps2-an385 -nographic -monitor none -serial none"
                          " -semihosting-config enable=on,target=native -icount " + icount +
                          " -kernel '" + image + "' 2>&1";
  QemuResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) r.output += buf;
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::map<std::string, std::string> parse_lines(const std::string& output) {
  std::map<std::string, std::string> kv;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(": ");
    if (colon != std::string::npos && line.find(' ') > colon) kv[line.substr(0, colon)] = line.substr(colon + 2);
  }
  return kv;
}

std::vector<double> numbers(const std::string& text) {
  std::vector<double> v;
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    char* end = nullptr;
    const double x = std::strtod(word.c_str(), &end);
    if (end != word.c_str() && *end == '\0') v.push_back(x);
  }
  return v;
}

}  // namespace snarc::fw::test
