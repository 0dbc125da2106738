// An output folder that appears whole or not at all: files go to DIR.tmp-XXXXXX beside it,
// which is renamed to DIR at commit(); without commit() the temporary folder is removed.
#pragma once

#include <string>

namespace snarc::app {

class OutputDir {
 public:
  /// Checks that dir can be (re)placed: it must not exist, be empty, or hold an earlier snarc
  /// output (scenario.yaml with indices.json or montecarlo.json). Throws std::runtime_error otherwise.
  static void check_target(const std::string& dir);

  /// Creates the temporary sibling folder. Throws std::runtime_error.
  explicit OutputDir(std::string dir);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// The temporary folder to write into.
  const std::string& path() const { return tmp_; }
  /// tmp/name.
  std::string file(const std::string& name) const { return tmp_ + "/" + name; }
  /// Renames the temporary folder to the target (replacing an earlier output).
  void commit();

 private:
  std::string dir_, tmp_;
  bool done_ = false;
};

}  // namespace snarc::app
