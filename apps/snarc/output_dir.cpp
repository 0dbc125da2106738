// Atomic output folder: mkdtemp beside the target, rename into place.
#include "output_dir.hpp"

#include <stdlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace snarc::app {

namespace fs = std::filesystem;

namespace {

// A unique new folder "<base>XXXXXX" (mkdtemp).
std::string make_temp_dir(const std::string& base) {
  std::vector<char> name(base.begin(), base.end());
  for (int i = 0; i < 6; ++i) name.push_back('X');
  name.push_back('\0');
  if (!mkdtemp(name.data()))
    throw std::runtime_error("cannot create a folder beside '" + base + "': " + std::strerror(errno));
  return std::string(name.data());
}

// The target without trailing slashes.
std::string clean(std::string d) {
  while (d.size() > 1 && d.back() == '/') d.pop_back();
  return d;
}

}  // namespace

void OutputDir::check_target(const std::string& dir_in) {
  const std::string dir = clean(dir_in);
  std::error_code ec;
  if (dir.empty()) throw std::runtime_error("-o: empty folder name");
  const fs::path parent = fs::absolute(fs::path(dir), ec).parent_path();
  if (!fs::is_directory(parent, ec)) throw std::runtime_error("-o " + dir + ": the folder " + parent.string() + " does not exist");
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error("-o " + dir + ": exists and is not a folder");
  if (fs::is_empty(dir, ec)) return;
  // An earlier run/compare (indices.json) or montecarlo (montecarlo.json) output.
  const fs::path d(dir);
  if (fs::exists(d / "scenario.yaml", ec) && (fs::exists(d / "indices.json", ec) || fs::exists(d / "montecarlo.json", ec))) return;
  throw std::runtime_error("-o " + dir + ": exists and is not an earlier snarc output (no scenario.yaml with indices.json or montecarlo.json); not replacing it");
}

OutputDir::OutputDir(std::string dir) : dir_(clean(std::move(dir))) {
  check_target(dir_);
  tmp_ = make_temp_dir(dir_ + ".tmp-");
}

OutputDir::~OutputDir() {
  if (done_) return;
  std::error_code ec;
  fs::remove_all(tmp_, ec);
}

void OutputDir::commit() {
  std::error_code ec;
  // An earlier output moves aside first (rename onto an empty folder replaces it).
  std::string old;
  if (fs::exists(dir_, ec) && !fs::is_empty(dir_, ec)) {
    old = make_temp_dir(dir_ + ".old-");
    if (std::rename(dir_.c_str(), old.c_str()) != 0)
      throw std::runtime_error("cannot move the earlier output " + dir_ + " aside: " + std::strerror(errno));
  }
  if (std::rename(tmp_.c_str(), dir_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    if (!old.empty()) std::rename(old.c_str(), dir_.c_str());
    throw std::runtime_error("cannot rename " + tmp_ + " to " + dir_ + ": " + why);
  }
  done_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace snarc::app
