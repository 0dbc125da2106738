// Running gnuplot and feeding it data.
#include "gnuplot.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>

extern char** environ;  // the process environment, for posix_spawn

namespace snarc::report::detail {

namespace fs = std::filesystem;

// Search PATH like a shell would (an empty PATH finds nothing).
std::string find_on_path(std::string_view program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  std::string_view rest(path);
  while (!rest.empty()) {
    const std::size_t colon = rest.find(':');
    std::string entry(rest.substr(0, colon));
    rest = colon == std::string_view::npos ? std::string_view() : rest.substr(colon + 1);
    if (entry.empty()) continue;
    const std::string candidate = entry + "/" + std::string(program);
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

// Single quotes: gnuplot takes the text literally, '' is a quote.
std::string gp_quote(std::string_view s) {
  std::string out = "'";
  for (const char c : s) {
    if (c == '\'') out.push_back('\'');
    if (c != '\n' && c != '\r') out.push_back(c);
  }
  return out + "'";
}

namespace {

// gnuplot <script> with stdout and stderr to the log, stdin from /dev/null; waits for it.
// posix_spawn, not system(): system() ignores SIGINT in the whole process while it waits,
// which would hold off Ctrl-C from a simulation running meanwhile. "" or why it did not start.
std::string spawn_and_wait(const std::string& gnuplot, const std::string& script, const std::string& log_path, int& status) {
  posix_spawn_file_actions_t files;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  posix_spawnattr_init(&attr);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK);
  std::string a0 = gnuplot, a1 = script;
  char* argv[] = {a0.data(), a1.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, gnuplot.c_str(), &files, &attr, argv, environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) return std::string("cannot start gnuplot: ") + std::strerror(rc);
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return std::string("cannot wait for gnuplot: ") + std::strerror(errno);
  return {};
}

// The last part of a text file (gnuplot's messages).
std::string tail_of(const std::string& path, std::size_t max_chars) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  if (s.size() > max_chars) s = "..." + s.substr(s.size() - max_chars);
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

// Does the file end as a whole PNG or SVG ends? (Other files: non-empty.)
bool complete_image(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  const auto size = fs::file_size(path, ec);
  if (ec || size == 0) return false;
  std::ifstream in(path, std::ios::binary);
  const std::size_t tail = static_cast<std::size_t>(std::min<std::uintmax_t>(size, 64));
  in.seekg(static_cast<std::streamoff>(size - tail));
  std::string end(tail, '\0');
  if (!in.read(end.data(), static_cast<std::streamsize>(tail))) return false;
  const std::string stem = path.substr(0, path.rfind(".tmp."));
  const auto has_ext = [&](const char* e) { return stem.size() >= 4 && stem.compare(stem.size() - 4, 4, e) == 0; };
  if (has_ext(".svg")) return end.find("</svg>") != std::string::npos;
  if (has_ext(".png")) return end.size() >= 8 && end.compare(end.size() - 8, 4, "IEND") == 0;
  return true;
}

}  // namespace

// Bounds-checked element access.
double ColumnView::at(std::size_t k) const {
  const std::size_t i = k * stride + index;
  if (v == nullptr || i >= v->size()) return std::numeric_limits<double>::quiet_NaN();
  return (*v)[i];
}

// Every m-th sample, the last one included.
Curve decimate_stride(const ColumnView& x, const ColumnView& y, std::size_t k0, std::size_t k1,
                      std::size_t max_points) {
  Curve c;
  if (k1 <= k0 || max_points < 2) return c;
  const std::size_t n = k1 - k0;
  const std::size_t m = std::max<std::size_t>(1, (n + max_points - 2) / (max_points - 1));
  const auto add = [&](std::size_t k) {
    const double xv = x.at(k), yv = y.at(k);
    if (std::isfinite(xv) && std::isfinite(yv)) {
      c.x.push_back(xv);
      c.y.push_back(yv);
    }
  };
  for (std::size_t k = k0; k < k1; k += m) add(k);
  if ((n - 1) % m != 0) add(k1 - 1);
  return c;
}

// Min and max of each bucket (or max |y|), in time order. The buckets split the time span
// evenly (one per pixel column when max_points is twice the panel's width), so a part of the
// run that was kept densely gets no more points than any other part of the same width.
Curve decimate_envelope(const ColumnView& t, const ColumnView& y, std::size_t k0, std::size_t k1,
                        std::size_t max_points, bool abs_max) {
  Curve c;
  if (k1 <= k0) return c;
  const std::size_t n = k1 - k0;
  const auto value = [&](std::size_t k) { return abs_max ? std::fabs(y.at(k)) : y.at(k); };
  const auto add = [&](std::size_t k) {
    const double tv = t.at(k), yv = value(k);
    if (std::isfinite(tv) && std::isfinite(yv)) {
      c.x.push_back(tv);
      c.y.push_back(yv);
    }
  };
  if (n <= max_points) {
    for (std::size_t k = k0; k < k1; ++k) add(k);
    return c;
  }
  const std::size_t per_bucket = abs_max ? 1 : 2;
  const std::size_t buckets = std::max<std::size_t>(1, max_points / per_bucket);
  const double t0 = t.at(k0), span = t.at(k1 - 1) - t0;
  const bool by_time = std::isfinite(t0) && std::isfinite(span) && span > 0;
  // Bucket of sample k: by its time, else (no usable time) by its index.
  const auto bucket_of = [&](std::size_t k) -> std::size_t {
    const double f = by_time ? (t.at(k) - t0) / span : static_cast<double>(k - k0) / static_cast<double>(n);
    if (!(f > 0)) return 0;
    return std::min(buckets - 1, static_cast<std::size_t>(f * static_cast<double>(buckets)));
  };
  std::size_t kmin = k0, kmax = k0, current = 0;
  bool any = false;
  const auto emit = [&] {
    if (!any) return;
    if (abs_max) {
      add(kmax);
    } else {
      add(std::min(kmin, kmax));
      if (kmin != kmax) add(std::max(kmin, kmax));
    }
    any = false;
  };
  for (std::size_t k = k0; k < k1; ++k) {
    const double v = value(k);
    if (!std::isfinite(v) || !std::isfinite(t.at(k))) continue;
    if (const std::size_t b = bucket_of(k); b != current) {
      emit();
      current = b;
    }
    if (!any || v < value(kmin)) kmin = k;
    if (!any || v > value(kmax)) kmax = k;
    any = true;
  }
  emit();
  return c;
}

bool Box::contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }

// Stretches of samples inside the box (with one neighbour each side), thinned to every m-th.
Curve decimate_in_box(const ColumnView& x, const ColumnView& y, std::size_t k0, std::size_t k1, const Box& box,
                      std::size_t max_points) {
  Curve c;
  if (k1 <= k0 || max_points < 2) return c;
  const auto inside = [&](std::size_t k) { return k >= k0 && k < k1 && box.contains(x.at(k), y.at(k)); };
  const auto drawn = [&](std::size_t k) { return inside(k) || (k > k0 && inside(k - 1)) || inside(k + 1); };
  std::size_t count = 0;
  for (std::size_t k = k0; k < k1; ++k)
    if (drawn(k)) ++count;
  const std::size_t m = std::max<std::size_t>(1, (count + max_points - 1) / max_points);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::size_t i = 0;
  bool in_stretch = false;
  for (std::size_t k = k0; k < k1; ++k) {
    if (!drawn(k)) {
      in_stretch = false;
      continue;
    }
    const bool first = !in_stretch, last = k + 1 >= k1 || !drawn(k + 1);
    if (first && !c.x.empty()) {  // a break in the line
      c.x.push_back(nan);
      c.y.push_back(nan);
    }
    in_stretch = true;
    if ((i++ % m == 0 || first || last) && std::isfinite(x.at(k)) && std::isfinite(y.at(k))) {
      c.x.push_back(x.at(k));
      c.y.push_back(y.at(k));
    }
  }
  return c;
}

// Running extent: lo and hi start as NaN and grow with every finite point.
void y_extent(const Curve& c, double& lo, double& hi) {
  for (const double y : c.y) {
    if (!(y >= lo)) lo = std::isnan(lo) ? y : std::min(lo, y);
    if (!(y <= hi)) hi = std::isnan(hi) ? y : std::max(hi, y);
  }
}

// 5 % margin below, 25 % above (where the key goes).
std::string yrange_with_key_room(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return "set autoscale y\n";
  const double span = hi > lo ? hi - lo : std::max(1.0, std::fabs(hi));
  std::array<char, 96> buf{};
  std::snprintf(buf.data(), buf.size(), "set yrange [%.9g:%.9g]\n", lo - 0.05 * span, hi + 0.25 * span);
  return buf.data();
}

// Inline data: nine significant digits are plenty for a plot.
void append_datablock(std::string& script, std::string_view name, const Curve& c) {
  script += "$";
  script += name;
  script += " << EOD\n";
  std::array<char, 64> buf{};
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    if (std::isnan(c.x[i])) {
      script += '\n';  // a blank line: gnuplot breaks the line here
      continue;
    }
    std::snprintf(buf.data(), buf.size(), "%.9g %.9g\n", c.x[i], c.y[i]);
    script += buf.data();
  }
  script += "EOD\n";
}

// Same drawing for both terminals; noenhanced keeps names with '_' literal.
std::string two_terminal_script(const FigureParts& parts, bool cairo, const std::string& png_path,
                                const std::string& svg_path) {
  const std::string size = std::to_string(parts.width) + "," + std::to_string(parts.height);
  std::string out = "set encoding utf8\n" + parts.data;
  out += cairo ? "set terminal pngcairo noenhanced size " + size + " font 'Sans,11' linewidth 1\n"
               : "set terminal png noenhanced size " + size + "\n";
  out += "set output " + gp_quote(png_path) + "\n" + parts.body;
  out += "set terminal svg noenhanced size " + size + " font 'Sans,11' background '#ffffff'\n";
  out += "set output " + gp_quote(svg_path) + "\n" + parts.body + "unset output\n";
  return out;
}

// Colour-blind-friendly palettes (Okabe-Ito order, the yellow replaced by a wine red that
// reads on white): 8 distinct colours, each paired with its own dash pattern.
const char* joint_color(std::size_t j) {
  static constexpr std::array<const char*, 8> c{"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                "#E69F00", "#56B4E9", "#000000", "#882255"};
  return c[j % c.size()];
}
const char* series_color(std::size_t i) { return joint_color(i); }
const char* line_dash(std::size_t i) {
  static constexpr std::array<const char*, 8> d{"1", "2", "3", "4", "5", "(12,4,2,4,2,4)", "(2,6)", "(16,6)"};
  return d[i % d.size()];
}

// The final T_L of the run.
std::size_t final_window_start(const std::vector<double>& t, double window) {
  if (t.empty()) return 0;
  if (!(window > 0)) return t.size() - std::max<std::size_t>(1, t.size() / 10);
  const double from = t.back() - window;
  const auto it = std::lower_bound(t.begin(), t.end(), from);
  const std::size_t k = static_cast<std::size_t>(it - t.begin());
  return std::min(k, t.size() - 1);
}

// Script to a temporary file, gnuplot's output to a log; outputs renamed when all exist.
std::string run_gnuplot(const std::string& gnuplot, const std::string& dir, const FigureJob& job) {
  // A number per call: figures are drawn by several gnuplot processes at once.
  static std::atomic<unsigned> calls{0};
  const std::string stem =
      (fs::path(dir) / (".snarc_gnuplot." + std::to_string(::getpid()) + "." + std::to_string(calls++))).string();
  const std::string script_path = stem + ".gp", log_path = stem + ".log";
  const auto cleanup = [&] {
    std::error_code ec;
    fs::remove(script_path, ec);
    fs::remove(log_path, ec);
    for (const std::string& t : job.tmp_paths) fs::remove(t, ec);
  };
  {
    std::ofstream out(script_path, std::ios::binary);
    out << job.script;
    if (!out.flush()) {
      cleanup();
      return "cannot write the gnuplot script " + script_path;
    }
  }
  int status = 0;
  std::string message = spawn_and_wait(gnuplot, script_path, log_path, status);
  if (message.empty() && WIFSIGNALED(status)) {
    message = "gnuplot was killed by signal " + std::to_string(WTERMSIG(status));
  } else if (message.empty() && (!WIFEXITED(status) || WEXITSTATUS(status) != 0)) {
    message = "gnuplot failed (exit status " + std::to_string(WEXITSTATUS(status)) + "): " + tail_of(log_path, 600);
  }
  // A zero exit is not enough: gnuplot does not report a short write (full disk), so each file
  // must end as its format ends (SVG: </svg>, PNG: the IEND chunk).
  for (std::size_t i = 0; message.empty() && i < job.tmp_paths.size(); ++i) {
    const std::string name = fs::path(job.final_paths[i]).filename().string();
    if (!complete_image(job.tmp_paths[i]))
      message = "gnuplot wrote no complete " + name + " (missing or truncated; disk full?): " + tail_of(log_path, 600);
  }
  for (std::size_t i = 0; message.empty() && i < job.tmp_paths.size(); ++i) {
    std::error_code ec;
    fs::rename(job.tmp_paths[i], job.final_paths[i], ec);
    if (ec) message = "cannot rename onto " + fs::path(job.final_paths[i]).filename().string() + ": " + ec.message();
  }
  cleanup();
  return message;
}

bool has_pngcairo(const std::string& gnuplot, const std::string& dir) {
  const std::string probe = (fs::path(dir) / (".snarc_gnuplot_probe." + std::to_string(::getpid()))).string();
  FigureJob job;
  job.script = "set terminal pngcairo size 8,8\nset output '" + probe + ".png'\nplot 0 notitle\nunset output\n";
  job.final_paths = {probe + ".png"};
  job.tmp_paths = {probe + ".png"};
  const bool ok = run_gnuplot(gnuplot, dir, job).empty();
  std::error_code ec;
  fs::remove(probe + ".png", ec);
  return ok;
}

}  // namespace snarc::report::detail
