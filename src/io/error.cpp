// ScenarioError: the location and the reason, formatted as one line.
#include <string>
#include <utility>

#include "snarc/io/scenario_io.hpp"

namespace snarc::io {

namespace {

// "<file>:<line>: <field>: found <x>, allowed <y>" with the empty parts left out.
std::string format(const std::string& file, int line, const std::string& field,
                   const std::string& found, const std::string& allowed, const std::string& detail) {
  std::string m = file.empty() ? std::string("<scenario>") : file;
  // A scenario built from --model FILE has no file of its own: its line is one of `show --model`.
  if (line > 0 && file.rfind("--model ", 0) == 0) {
    m += " (scenario line " + std::to_string(line) + ", as `snarc show " + file + "` prints it)";
  } else if (line > 0) {
    m += ':';
    m += std::to_string(line);
  }
  m += ": ";
  if (!field.empty()) m += field + ": ";
  if (!detail.empty()) return m + detail;
  return m + "found " + found + ", allowed " + allowed;
}

}  // namespace

ScenarioError::ScenarioError(std::string file, int line, int column, std::string field,
                             std::string found, std::string allowed, std::string detail)
    : std::runtime_error(format(file, line, field, found, allowed, detail)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      field_(std::move(field)),
      found_(std::move(found)),
      allowed_(std::move(allowed)),
      detail_(std::move(detail)) {}

}  // namespace snarc::io
