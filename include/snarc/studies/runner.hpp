// The studies engine: runs a list of work items (a Monte Carlo draw, a sweep cell x draw, a
// tuner evaluation), each producing a small fixed-size record of doubles, on the threads of
// this process and, when started by mpirun/srun with more than one rank, on every rank.
// Records reach the Sink on the root process strictly in item order (a bounded reorder
// window holds the ones that finish early), so whatever folds them gives the same bytes for
// any number of threads and ranks. With a checkpoint path, every folded record is appended
// (and flushed) to an append-only file; a later run with resume = true replays it into the
// sink and computes only the rest.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace snarc::studies {

/// What a study is: how many items, the record size, and how to compute one item.
struct StudyPlan {
  std::size_t items = 0;        ///< work items 0..items-1
  std::size_t record_size = 0;  ///< doubles per record (>= 1)
  /// Computes item i into out[0..record_size). Called from several threads at once; must
  /// depend only on i (and the plan), never on the order items run in. An exception stops
  /// the study (run() rethrows it as std::runtime_error naming the item).
  std::function<void(std::size_t item, double* out)> compute;
  /// Optional: true when a record counts as failed (diverged, non-finite), for progress.
  std::function<bool(const double* record)> failed;
  /// Text that identifies the study (command, seed, resolved scenario, grids): a checkpoint
  /// written by another study is refused, and every MPI rank must have the same text.
  std::string identity;
};

/// Receives the records in item order (0, 1, 2, ...), from one thread at a time, on the root.
class Sink {
 public:
  virtual ~Sink() = default;
  virtual void consume(std::size_t item, const double* record) = 0;
};

/// What the progress callback sees.
struct Progress {
  std::size_t done = 0;     ///< items folded (including those replayed from a checkpoint)
  std::size_t total = 0;
  std::size_t resumed = 0;  ///< of done, replayed from the checkpoint
  std::size_t failed = 0;   ///< of done, failed (StudyPlan::failed)
  double elapsed_s = 0;     ///< wall time since run() started
};

struct StudyOptions {
  unsigned threads = 1;     ///< compute threads of this process; 0 = all hardware threads
  std::string checkpoint;   ///< append-only checkpoint file; "" = none
  bool resume = false;      ///< continue from `checkpoint` (must exist); else it must not exist
  std::size_t window = 0;   ///< reorder window in items (bounds memory); 0 = 1024
  double progress_interval_s = 0.25;
  /// Called on the root's calling thread about every progress_interval_s, and once at the end.
  std::function<void(const Progress&)> progress;
  /// Set (e.g. by a SIGINT handler) to stop handing out items; folded work stays checkpointed.
  const std::atomic<bool>* stop = nullptr;
};

struct StudyOutcome {
  bool root = true;          ///< false on MPI ranks other than 0 (they fold nothing)
  bool complete = false;     ///< every item folded
  std::size_t done = 0, resumed = 0, failed = 0, total = 0;
  std::size_t ranks = 1;     ///< MPI processes that took part
  unsigned threads = 1;      ///< compute threads of this process (--threads 0 resolved to the cores)
  double elapsed_s = 0;      ///< wall time
  double cpu_s = 0;          ///< CPU time of this process (all threads)
};

/// Runs the study. Throws std::invalid_argument for a bad plan, a missing checkpoint on
/// resume, an existing one otherwise, or one written by another study; std::runtime_error when
/// an item's computation threw or the checkpoint cannot be written.
StudyOutcome run(const StudyPlan& plan, const StudyOptions& opt, Sink& sink);

}  // namespace snarc::studies
