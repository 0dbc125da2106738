// Output folders with a manifest: staged writes, a single commit point, roll-forward recovery.
#include "output_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "snarc/report/report.hpp"

namespace snarc::app {

namespace fs = std::filesystem;

namespace {

constexpr const char* kManifest = ".snarc-manifest";
constexpr const char* kStage = ".snarc-staging";
constexpr const char* kMarker = ".snarc-marker";
constexpr const char* kHeader = "snarc-manifest 1";

struct Entry {
  std::uint64_t hash = 0;
  std::uint64_t size = 0;
};
using Manifest = std::map<std::string, Entry>;

// The target without trailing slashes.
std::string clean(std::string d) {
  while (d.size() > 1 && d.back() == '/') d.pop_back();
  return d;
}

// A path snarc can write and name in messages and gnuplot scripts.
void check_path_text(const std::string& dir) {
  if (dir.empty()) throw std::invalid_argument("-o: the folder name is empty");
  for (const char c : dir)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      throw std::invalid_argument("-o: the folder name contains a control character (newline, tab, ...); choose a plain name");
}

// A file name snarc may write into an output folder.
void check_name(const std::string& n) {
  if (n.empty() || n == "." || n == ".." || n.find('/') != std::string::npos || n.rfind(".snarc-", 0) == 0)
    throw std::runtime_error("output file name '" + n + "' is not allowed");
  for (const char c : n)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) throw std::runtime_error("output file name with a control character");
}

// Figures are named by the figure writers: fig_*.png / .svg, overlay.png / .svg, terms.png / .svg, and the
// sweep's heatmap_*.png / .svg.
bool is_figure_name(const std::string& n) {
  const auto ends = [&](const char* s) {
    const std::size_t k = std::strlen(s);
    return n.size() >= k && n.compare(n.size() - k, k, s) == 0;
  };
  if (!ends(".png") && !ends(".svg")) return false;
  return n.rfind("fig_", 0) == 0 || n.rfind("heatmap_", 0) == 0 || n == "overlay.png" || n == "overlay.svg" ||
         n == "terms.png" || n == "terms.svg";
}

std::string hex(std::uint64_t v) {
  std::array<char, 20> b{};
  std::snprintf(b.data(), b.size(), "%016llx", static_cast<unsigned long long>(v));
  return b.data();
}

// Reads a manifest; an absent file is an empty manifest; a malformed one is an error.
bool read_manifest(const std::string& path, Manifest& m) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return false;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line != kHeader) throw std::runtime_error(path + ": not a snarc manifest (first line)");
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream ls(line);
    std::string h;
    unsigned long long size = 0;
    if (!(ls >> h >> size) || h.size() != 16) throw std::runtime_error(path + ": malformed line '" + line + "'");
    std::string name;
    std::getline(ls, name);
    if (name.empty() || name[0] != ' ') throw std::runtime_error(path + ": malformed line '" + line + "'");
    name.erase(0, 1);
    m[name] = Entry{std::strtoull(h.c_str(), nullptr, 16), size};
  }
  return true;
}

std::string manifest_text(const Manifest& m) {
  std::string s = std::string(kHeader) + "\n";
  for (const auto& [name, e] : m) s += hex(e.hash) + " " + std::to_string(e.size) + " " + name + "\n";
  return s;
}

// Is path a regular file whose bytes are those the manifest entry describes?
bool matches(const std::string& path, const Entry& e) {
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(path, ec))) return false;
  if (fs::file_size(path, ec) != e.size || ec) return false;
  return hash_file(path) == e.hash;
}

void sync_dir(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

// Exclusive, non-blocking lock on the folder itself; the descriptor holds it.
int lock_dir(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("-o " + dir + ": cannot open the folder: " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd);
    if (err == EWOULDBLOCK) throw std::runtime_error("-o " + dir + ": another snarc is writing this folder now");
    throw std::runtime_error("-o " + dir + ": cannot lock the folder: " + std::strerror(err));
  }
  return fd;
}

void unlock_dir(int fd) {
  if (fd >= 0) ::close(fd);
}

// Moves the staged output into dir (see output_dir.hpp). Idempotent: a second call after a
// kill completes what the first began. Throws when a file in the way cannot be proved snarc's.
void roll_forward(const std::string& dir, const std::string& stage) {
  Manifest next, prev;
  read_manifest(stage + "/" + kManifest, next);
  read_manifest(dir + "/" + std::string(kManifest), prev);
  std::error_code ec;
  // Nothing moves unless every file in the way is one snarc wrote (or already the new one).
  for (const auto& [name, e] : next) {
    const std::string from = stage + "/" + name, to = dir + "/" + name;
    if (!fs::exists(fs::symlink_status(from, ec))) continue;
    if (!fs::exists(fs::symlink_status(to, ec))) continue;
    const auto old = prev.find(name);
    if ((old != prev.end() && matches(to, old->second)) || matches(to, e)) continue;
    throw std::runtime_error("cannot place the new output: " + to +
                             " is not a file snarc wrote (created or changed by someone else); nothing was replaced, "
                             "the earlier output is unchanged and the new one is complete in " + stage +
                             "; move that file away and run 'snarc recover " + dir + "'");
  }
  for (const auto& [name, e] : next) {
    const std::string from = stage + "/" + name, to = dir + "/" + name;
    if (!fs::exists(fs::symlink_status(from, ec))) continue;
    if (std::rename(from.c_str(), to.c_str()) != 0)
      throw std::runtime_error("cannot move " + from + " to " + to + ": " + std::strerror(errno) +
                               "; the new output is complete in " + stage + " and " + dir + "; run 'snarc recover " + dir + "'");
    test_kill_point();
  }
  // The earlier output's other files go, when they are still what snarc wrote.
  for (const auto& [name, e] : prev) {
    if (next.count(name) > 0) continue;
    const std::string p = dir + "/" + name;
    if (!fs::exists(fs::symlink_status(p, ec))) continue;
    if (matches(p, e)) {
      fs::remove(p, ec);
      test_kill_point();
    } else {
      std::fprintf(stderr, "note: kept %s: changed since snarc wrote it, so it is no longer part of the output\n", p.c_str());
    }
  }
  sync_dir(dir);
  const std::string sm = stage + "/" + kManifest, dm = dir + "/" + kManifest;
  if (std::rename(sm.c_str(), dm.c_str()) != 0)
    throw std::runtime_error("cannot move the manifest into " + dir + ": " + std::strerror(errno) + "; run 'snarc recover " + dir + "'");
  sync_dir(dir);
  test_kill_point();
  fs::remove(stage + "/" + kMarker, ec);
  fs::remove(stage, ec);
}

// Reports leftovers of older snarc versions (whole-folder replacement) beside dir.
std::string legacy_leftovers(const std::string& dir) {
  std::error_code ec;
  const fs::path p = fs::absolute(fs::path(dir), ec);
  const std::string base = p.filename().string();
  std::string found;
  for (const auto& e : fs::directory_iterator(p.parent_path(), ec)) {
    const std::string n = e.path().filename().string();
    for (const char* tag : {".tmp-", ".old-"}) {
      const std::string pre = base + tag;
      if (n.size() == pre.size() + 6 && n.rfind(pre, 0) == 0) found += (found.empty() ? "" : ", ") + e.path().string();
    }
  }
  if (found.empty()) return "";
  return "note: left by an interrupted run of an older snarc, not removed (no manifest proves what they hold): " + found;
}

// The shared part of recover() and the constructor; the caller holds the lock.
RecoverResult recover_locked(const std::string& dir) {
  RecoverResult r;
  std::error_code ec;
  const std::string stage = dir + "/" + kStage;
  if (fs::exists(fs::symlink_status(stage, ec))) {
    if (!fs::is_directory(fs::symlink_status(stage, ec)) || !fs::exists(stage + "/" + kMarker, ec))
      throw std::runtime_error(stage + " exists but was not made by snarc (no marker); not touching it: move it away");
    std::size_t entries = 0;
    for (const auto& e : fs::directory_iterator(stage, ec)) entries += e.path().filename() == kMarker ? 0 : 1;
    if (entries == 0) {
      // Killed after the output was placed, while removing the empty staging folder.
      fs::remove_all(stage, ec);
      r.message = "note: " + dir + ": removed the empty staging folder of an earlier run (the folder holds a complete output)";
    } else if (fs::exists(stage + "/" + kManifest, ec)) {
      roll_forward(dir, stage);
      r.completed_new = true;
      r.message = "note: " + dir + ": an earlier run was interrupted while placing its output; completed it (the folder holds that new output)";
    } else {
      fs::remove_all(stage, ec);
      if (ec) throw std::runtime_error("cannot remove the unfinished " + stage + ": " + ec.message());
      r.discarded_partial = true;
      r.message = "note: " + dir + ": an earlier run was interrupted before its output was complete; removed its partial files (the folder holds the output before it)";
    }
  }
  const std::string legacy = legacy_leftovers(dir);
  if (!legacy.empty()) r.message += (r.message.empty() ? "" : "\n") + legacy;
  return r;
}

}  // namespace

std::uint64_t hash_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  std::uint64_t h = 1469598103934665603ULL;
  std::array<unsigned char, 1 << 16> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0)
    for (std::size_t i = 0; i < n; ++i) h = (h ^ buf[i]) * 1099511628211ULL;
  const bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) throw std::runtime_error("cannot read " + path);
  return h;
}

void test_kill_point() {
  static const long at = [] {
    const char* v = std::getenv("SNARC_TEST_KILL_AT");
    return v == nullptr ? 0L : std::strtol(v, nullptr, 10);
  }();
  static long step = 0;
  if (at > 0 && ++step == at) std::raise(SIGKILL);
}

void OutputDir::check_target(const std::string& dir_in, const std::vector<std::string>& names) {
  check_path_text(dir_in);
  const std::string dir = clean(dir_in);
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    // Parents are created; one that is a file is an error now, not after the run.
    for (fs::path p = fs::absolute(fs::path(dir), ec).parent_path(); !p.empty(); p = p.parent_path()) {
      if (fs::exists(p, ec)) {
        if (!fs::is_directory(p, ec)) throw std::runtime_error("-o " + dir + ": " + p.string() + " is not a folder");
        if (::access(p.c_str(), W_OK | X_OK) != 0)
          throw std::runtime_error("-o " + dir + ": cannot create a folder in " + p.string() + ": " + std::strerror(errno));
        break;
      }
      if (p == p.parent_path()) break;
    }
    return;
  }
  if (!fs::is_directory(dir, ec)) throw std::runtime_error("-o " + dir + ": exists and is not a folder");
  // An interrupted earlier output is completed first (by the writer), then checked again.
  if (fs::exists(fs::symlink_status(dir + "/" + kStage, ec))) return;
  Manifest prev;
  const bool has_manifest = read_manifest(dir + "/" + kManifest, prev);
  const auto wanted = [&](const std::string& n) {
    return is_figure_name(n) || std::find(names.begin(), names.end(), n) != names.end();
  };
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n == kManifest || n == kStage || !wanted(n)) continue;
    const auto it = prev.find(n);
    if (it == prev.end())
      throw std::runtime_error("-o " + dir + ": " + n + " exists and snarc cannot prove it wrote it (" +
                               (has_manifest ? "it is not in .snarc-manifest" : "the folder has no .snarc-manifest") +
                               "); the new output needs that name and snarc never replaces files it did not write: "
                               "move it away or choose another folder");
    if (!matches(e.path().string(), it->second))
      throw std::runtime_error("-o " + dir + ": " + n +
                               " was changed after snarc wrote it (it no longer matches .snarc-manifest); not replacing "
                               "it: move it away or choose another folder");
  }
}

RecoverResult OutputDir::recover(const std::string& dir_in) {
  check_path_text(dir_in);
  const std::string dir = clean(dir_in);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error("recover: " + dir + " is not a folder");
  const int fd = lock_dir(dir);
  try {
    RecoverResult r = recover_locked(dir);
    unlock_dir(fd);
    return r;
  } catch (...) {
    unlock_dir(fd);
    throw;
  }
}

OutputDir::OutputDir(std::string dir, const std::vector<std::string>& names) : dir_(clean(std::move(dir))) {
  check_path_text(dir_);
  std::error_code ec;
  if (!fs::exists(dir_, ec)) {
    check_target(dir_, names);
    // create_directories uses mode 0777, so the umask decides.
    fs::create_directories(dir_, ec);
    if (ec) throw std::runtime_error("-o " + dir_ + ": cannot create the folder: " + ec.message());
    created_dir_ = true;
  }
  lock_fd_ = lock_dir(dir_);
  try {
    const RecoverResult r = recover_locked(dir_);
    if (!r.message.empty()) std::fprintf(stderr, "%s\n", r.message.c_str());
    check_target(dir_, names);  // again: recovery may have placed files
    stage_ = dir_ + "/" + kStage;
    if (::mkdir(stage_.c_str(), 0777) != 0)
      throw std::runtime_error("cannot create " + stage_ + ": " + std::strerror(errno));
    report::write_file_atomic(stage_ + "/" + kMarker, "snarc staging folder: an output being written\n");
  } catch (...) {
    unlock_dir(lock_fd_);
    lock_fd_ = -1;
    throw;
  }
}

OutputDir::~OutputDir() {
  std::error_code ec;
  if (!done_ && !stage_.empty()) {
    // Before the commit point the staging is ours and incomplete; after it, recovery needs it.
    if (!fs::exists(stage_ + "/" + kManifest, ec)) fs::remove_all(stage_, ec);
  }
  if (!done_ && created_dir_ && fs::is_empty(dir_, ec)) fs::remove(dir_, ec);
  unlock_dir(lock_fd_);
}

void OutputDir::write(const std::string& name, const std::string& text) {
  check_name(name);
  const char* at = std::getenv("SNARC_TEST_KILL_AT");
  if (at != nullptr) {
    // Test hook: leave a half-written temporary, as a kill in the middle of a write would.
    std::FILE* f = std::fopen((file(name) + ".tmp." + std::to_string(::getpid())).c_str(), "wb");
    if (f != nullptr) {
      std::fwrite(text.data(), 1, text.size() / 2, f);
      std::fclose(f);
    }
    test_kill_point();
    std::remove((file(name) + ".tmp." + std::to_string(::getpid())).c_str());
  }
  report::write_file_atomic(file(name), text);
  test_kill_point();
}

void OutputDir::write_with(const std::string& name, const std::function<bool(std::FILE*)>& produce) {
  check_name(name);
  test_kill_point();
  report::write_file_atomic_with(file(name), produce);
  test_kill_point();
}

void OutputDir::commit() {
  std::error_code ec;
  // The manifest of everything staged (figures included), hashed as it is on disk.
  Manifest next;
  for (const auto& e : fs::directory_iterator(stage_, ec)) {
    const std::string n = e.path().filename().string();
    if (n == kMarker) continue;
    if (!e.is_regular_file(ec)) throw std::runtime_error("unexpected entry in " + stage_ + ": " + n);
    check_name(n);
    next[n] = Entry{hash_file(e.path().string()), static_cast<std::uint64_t>(fs::file_size(e.path(), ec))};
  }
  if (ec) throw std::runtime_error("cannot list " + stage_ + ": " + ec.message());
  sync_dir(stage_);
  // The commit point: from here the new output is the one that stands.
  report::write_file_atomic(stage_ + "/" + kManifest, manifest_text(next));
  committing_ = true;
  test_kill_point();
  roll_forward(dir_, stage_);
  done_ = true;
}

}  // namespace snarc::app
