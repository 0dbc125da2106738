// Study command-line glue: folders, signals, progress, summary.
#include "study_cli.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "guard.hpp"
#include "output_dir.hpp"
#include "snarc/studies/mpi.hpp"

namespace snarc::app {

namespace fs = std::filesystem;

namespace {

std::string clean(std::string d) {
  while (d.size() > 1 && d.back() == '/') d.pop_back();
  return d;
}

std::string duration_text(double s) {
  char buf[64];
  if (s < 60) std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600), static_cast<int>(s / 60) % 60);
  return buf;
}

}  // namespace

StudyFolders study_folders(const std::string& out_dir, const std::string& resume_dir,
                           const std::vector<std::string>& names) {
  StudyFolders f;
  if (!resume_dir.empty() && !out_dir.empty() && clean(out_dir) != clean(resume_dir))
    throw std::invalid_argument("--resume " + resume_dir + " and -o " + out_dir + " name different folders");
  f.resume = !resume_dir.empty();
  f.out = clean(f.resume ? resume_dir : out_dir);
  if (f.out.empty()) return f;
  f.partial = f.out + ".partial";
  f.checkpoint = f.partial + "/checkpoint.bin";
  if (!studies::mpi::is_root()) return f;
  OutputDir::check_target(f.out, names);  // an unusable folder: std::runtime_error, exit 1
  std::error_code ec;
  if (f.resume) {
    if (!fs::is_regular_file(f.checkpoint, ec))
      throw std::invalid_argument("--resume " + f.out + ": no unfinished study there (" + f.checkpoint + " not found)");
  } else {
    if (fs::exists(f.partial, ec))
      throw std::invalid_argument("-o " + f.out + ": an unfinished study is in " + f.partial +
                                  "; continue it with --resume " + f.out + " (same options), or remove that folder");
    if (!fs::create_directory(f.partial, ec) || ec)
      throw std::runtime_error("cannot create " + f.partial + ": " + ec.message());
  }
  return f;
}

namespace {

void set_progress(studies::StudyOptions& opt, const std::string& verb, const std::string& unit) {
  if (isatty(2) == 0 || !studies::mpi::is_root()) return;
  opt.progress = [verb, unit](const studies::Progress& p) {
    const double fresh = static_cast<double>(p.done - p.resumed);
    const double rate = p.elapsed_s > 0 ? fresh / p.elapsed_s : 0.0;
    const double eta = rate > 0 ? static_cast<double>(p.total - p.done) / rate : 0.0;
    std::fprintf(stderr, "\r%s %zu/%zu %s (%.1f%%), %.2f/s, ETA %s, %zu failed   ", verb.c_str(), p.done, p.total,
                 unit.c_str(), 100.0 * static_cast<double>(p.done) / static_cast<double>(p.total), rate,
                 rate > 0 ? duration_text(eta).c_str() : "?", p.failed);
  };
}

void print_summary(const std::string& verb, const std::string& unit, const studies::StudyOutcome& r) {
  const unsigned threads = r.threads;
  if (isatty(2) != 0) std::fprintf(stderr, "\r%100s\r", "");
  std::fprintf(stderr, "%s: %zu of %zu %s in %.1f s (CPU %.1f s on rank 0; %zu rank%s x %u thread%s)%s, %zu failed\n",
               verb.c_str(), r.done, r.total, unit.c_str(), r.elapsed_s, r.cpu_s, r.ranks, r.ranks == 1 ? "" : "s",
               threads, threads == 1 ? "" : "s",
               r.resumed > 0 ? (", " + std::to_string(r.resumed) + " from the checkpoint").c_str() : "", r.failed);
}

}  // namespace

studies::StudyOutcome run_study(const std::string& verb, const studies::StudyPlan& plan, const StudyFolders& f,
                                int threads, studies::Sink& sink) {
  studies::StudyOptions opt;
  opt.threads = static_cast<unsigned>(threads);
  opt.checkpoint = f.checkpoint;
  opt.resume = f.resume;
  opt.stop = &stop_flag();
  set_progress(opt, verb, "runs");
  // While the study runs, what a second signal keeps is the checkpoint.
  const std::string note = interrupt_note();
  if (!f.out.empty())
    set_interrupt_note("the runs folded so far are kept in " + f.checkpoint +
                       "; continue with the same command and --resume " + f.out);
  studies::StudyOutcome r;
  {
    const SignalDefer defer(SecondSignal::Exit);
    r = studies::run(plan, opt, sink);
  }
  set_interrupt_note(note);
  if (r.root) print_summary(verb, "runs", r);
  return r;
}

int report_interrupted(const std::string& verb, const StudyFolders& f, const studies::StudyOutcome& r) {
  if (f.out.empty()) {
    std::fprintf(stderr, "%s: interrupted after %zu of %zu items (no -o: nothing kept)\n", verb.c_str(), r.done, r.total);
  } else {
    std::fprintf(stderr,
                 "%s: interrupted after %zu of %zu items; they are kept in %s.\n"
                 "continue with the same command and --resume %s (instead of -o)\n",
                 verb.c_str(), r.done, r.total, f.checkpoint.c_str(), f.out.c_str());
  }
  return stop_exit_code();
}

void remove_partial(const StudyFolders& f) {
  if (f.partial.empty()) return;
  std::error_code ec;
  fs::remove(f.checkpoint, ec);
  fs::remove(f.partial, ec);  // only when empty: nothing we did not write goes
}

StreamFile::StreamFile(const std::string& path) : path_(path) {
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
}

StreamFile::~StreamFile() {
  if (f_) std::fclose(f_);
}

void StreamFile::write(const std::string& text) {
  if (f_ && std::fwrite(text.data(), 1, text.size(), f_) != text.size())
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
}

void StreamFile::close() {
  if (!f_) return;
  const bool ok = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!ok) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
}

}  // namespace snarc::app
