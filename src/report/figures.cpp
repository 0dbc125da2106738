// make_figures and FigureDrawer: one figure per controller, the overlay and the terms figure,
// drawn by gnuplot when it is on PATH (skipped with a message otherwise). Each figure is
// written as PNG and SVG by one gnuplot process; the processes run on threads of the drawer's
// own, so that a run's figure is drawn while the next controller simulates.
#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <cstdlib>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "figure_parts.hpp"
#include "figure_terms.hpp"
#include "format.hpp"
#include "gnuplot.hpp"
#include "snarc/report/report.hpp"

namespace snarc::report {

namespace fs = std::filesystem;

namespace {

// One figure to draw into <dir>/<stem>.png and .svg, and how it went.
struct Pending {
  std::string stem;
  detail::FigureJob job;
  std::string error;
};

// Threads while the simulation goes on: one core is left to it.
std::size_t background_threads() {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  return cores > 1 ? cores - 1 : 1;
}

}  // namespace

struct FigureDrawer::Impl {
  std::string dir;
  const sim::Scenario& scenario;
  std::string gnuplot;
  bool usable = false, cairo = false;
  FigureResult result;
  std::set<std::string> stems;
  std::size_t drawable = 0;
  // The jobs (a deque: stable addresses) and the threads that run them (guarded by mu).
  std::deque<Pending> jobs;
  std::size_t next = 0, running = 0;
  bool closing = false;
  std::vector<std::thread> threads;
  std::mutex mu;
  std::condition_variable work, done;

  Impl(std::string d, const sim::Scenario& s) : dir(std::move(d)), scenario(s) {
    gnuplot = detail::find_on_path("gnuplot");
    std::error_code ec;
    if (gnuplot.empty()) {
      result.message = "figures skipped: gnuplot not found (install gnuplot-nox)";
    } else if (!fs::is_directory(dir, ec)) {
      result.message = "figures skipped: output folder '" + dir + "' does not exist";
    } else {
      usable = true;
      result.made = true;
    }
  }

  // Queues a figure; keeps `threads_wanted` threads running them.
  void submit(const std::string& stem, const detail::FigureParts& parts, std::size_t threads_wanted) {
    Pending p{stem, {}, {}};
    const std::string suffix = ".tmp." + std::to_string(::getpid());
    for (const char* ext : {".png", ".svg"}) {
      p.job.final_paths.push_back((fs::path(dir) / (stem + ext)).string());
      p.job.tmp_paths.push_back(p.job.final_paths.back() + suffix);
    }
    p.job.script = detail::two_terminal_script(parts, cairo, p.job.tmp_paths[0], p.job.tmp_paths[1]);
    const std::lock_guard<std::mutex> lock(mu);
    jobs.push_back(std::move(p));
    while (threads.size() < threads_wanted) threads.emplace_back([this] { worker(); });
    work.notify_one();
  }

  void worker() {
    std::unique_lock<std::mutex> lock(mu);
    for (;;) {
      work.wait(lock, [this] { return next < jobs.size() || closing; });
      if (next >= jobs.size()) return;
      Pending& p = jobs[next++];
      ++running;
      lock.unlock();
      try {
        p.error = detail::run_gnuplot(gnuplot, dir, p.job);
      } catch (const std::exception& e) {
        p.error = std::string("cannot draw: ") + e.what();
      }
      lock.lock();
      --running;
      done.notify_all();
    }
  }

  // Waits for every queued figure (or, with drop, only for those already started).
  void stop(bool drop) {
    {
      std::unique_lock<std::mutex> lock(mu);
      if (drop) jobs.erase(jobs.begin() + static_cast<std::ptrdiff_t>(next), jobs.end());
      done.wait(lock, [this] { return next >= jobs.size() && running == 0; });
      closing = true;
    }
    work.notify_all();
    for (std::thread& t : threads) t.join();
    threads.clear();
  }
};

FigureDrawer::FigureDrawer(std::string dir, const sim::Scenario& s) : impl_(new Impl(std::move(dir), s)) {}

FigureDrawer::~FigureDrawer() { impl_->stop(true); }

void FigureDrawer::add(const sim::RunResult& r) {
  Impl& m = *impl_;
  if (!m.usable) return;
  if (r.series.t.size() < 2 || r.series.joints == 0) {
    m.result.message += (m.result.message.empty() ? "" : "; ") + r.controller + ": no series, no figure";
    return;
  }
  if (m.drawable++ == 0) m.cairo = detail::has_pngcairo(m.gnuplot, m.dir);
  // Unique file names even when sanitised names collide.
  std::string stem = "fig_" + detail::file_safe(r.controller);
  for (int k = 2; m.stems.count(stem) > 0; ++k) stem = "fig_" + detail::file_safe(r.controller) + "_" + std::to_string(k);
  m.stems.insert(stem);
  m.submit(stem, detail::run_figure(m.scenario, r), background_threads());
}

FigureResult FigureDrawer::finish(const std::vector<sim::RunResult>& runs) {
  Impl& m = *impl_;
  if (!m.usable) return m.result;
  if (m.drawable == 0) {
    m.result.made = false;
    m.result.message += (m.result.message.empty() ? "" : "; ") + std::string("no run has a series to plot");
    return m.result;
  }
  std::vector<const sim::RunResult*> drawable;
  for (const sim::RunResult& r : runs)
    if (r.series.t.size() >= 2 && r.series.joints > 0) drawable.push_back(&r);
  // Now every core: nothing else runs.
  const std::size_t all = std::max(1u, std::thread::hardware_concurrency());
  m.submit("overlay", detail::overlay_figure(m.scenario, drawable), all);
  // The terms of (10), when a controller has them (docs/outputs.md).
  if (const auto with_terms = detail::runs_with_terms(runs); !with_terms.empty())
    m.submit("terms", detail::terms_figure(m.scenario, with_terms), all);
  m.stop(false);
  FigureResult& result = m.result;
  for (const Pending& p : m.jobs) {
    if (p.error.empty()) {
      result.files.insert(result.files.end(), p.job.final_paths.begin(), p.job.final_paths.end());
      continue;
    }
    result.made = false;
    result.failed = true;
    const std::string killed = "gnuplot was killed by signal ";
    if (p.error.rfind(killed, 0) == 0) result.signal = std::atoi(p.error.c_str() + killed.size());
    result.message += (result.message.empty() ? "" : "; ") + p.stem + ": " + p.error;
  }
  if (result.made && result.message.empty())
    result.message = "wrote " + std::to_string(result.files.size()) + " figure files" + (m.cairo ? "" : " (png terminal, no cairo)");
  return result;
}

// Check the tool and the folder, then draw every run with data and the overlay.
FigureResult make_figures(const std::string& dir, const sim::Scenario& s, const std::vector<sim::RunResult>& runs) {
  FigureDrawer drawer(dir, s);
  for (const sim::RunResult& r : runs) drawer.add(r);
  return drawer.finish(runs);
}

}  // namespace snarc::report
