// What montecarlo and sweep share on the command line: the working folder beside -o that
// holds the checkpoint while a study runs (DIR.partial), progress on a terminal, Ctrl-C,
// the final summary line and the exit code for failed runs.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "snarc/studies/runner.hpp"

namespace snarc::app {

/// The study's folders: out ("" = no files), its working folder, the checkpoint in it.
struct StudyFolders {
  std::string out, partial, checkpoint;
  bool resume = false;
};

/// Resolves -o / --resume (only one, or both equal); on the root checks the target and creates
/// (or, resuming, finds) DIR.partial. Throws std::invalid_argument (exit 2).
/// `names` are the output's file names (checked against the folder's files as OutputDir does).
StudyFolders study_folders(const std::string& out_dir, const std::string& resume_dir,
                           const std::vector<std::string>& names);

/// Runs the study on `threads` threads (0 = all cores) with the folders' checkpoint, as
/// montecarlo and sweep do: SIGINT/SIGTERM stop it at an item boundary (guard.hpp; a second
/// one exits at once, saying where the folded items are kept), progress on a terminal stderr
/// (done/total, rate, ETA, failed), and on the root the one summary line.
studies::StudyOutcome run_study(const std::string& verb, const studies::StudyPlan& plan, const StudyFolders& f,
                                int threads, studies::Sink& sink);

/// After a stop: message naming the checkpoint and the resume command; the exit code (130
/// after SIGINT, 143 after SIGTERM).
int report_interrupted(const std::string& verb, const StudyFolders& f, const studies::StudyOutcome& r);

/// Removes the checkpoint and the working folder once the output is committed.
void remove_partial(const StudyFolders& f);

/// A file in DIR.partial streamed by the study (rewritten from the start on resume).
class StreamFile {
 public:
  StreamFile() = default;
  explicit StreamFile(const std::string& path);
  ~StreamFile();
  StreamFile(const StreamFile&) = delete;
  StreamFile& operator=(const StreamFile&) = delete;
  bool open() const { return f_ != nullptr; }
  void write(const std::string& text);
  void close();  ///< flushes; throws std::runtime_error on a write error
  const std::string& path() const { return path_; }

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
};

}  // namespace snarc::app
