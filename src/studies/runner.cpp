// The runner: a dispenser that hands out item indices no further than `window` ahead of the
// folded prefix, compute threads, a reorder ring that folds records in item order into the
// sink and the checkpoint, and (with MPI) a root thread that serves the other ranks' threads.
#include "snarc/studies/runner.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "checkpoint.hpp"
#include "snarc/studies/mpi.hpp"

#if SNARC_HAS_MPI
#include <mpi.h>
#endif

namespace snarc::studies {

namespace {

constexpr std::size_t kEnd = std::numeric_limits<std::size_t>::max();  // no more items
constexpr std::size_t kWait = kEnd - 1;                                 // window full: ask again

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// The root's shared state: what is handed out, what is folded, the reorder ring.
class Coordinator {
 public:
  Coordinator(const StudyPlan& p, Sink& sink, detail::Checkpoint& ck, std::size_t window, std::size_t start)
      : plan_(p), sink_(sink), ck_(ck), w_(window), next_(start), folded_(start),
        ring_(window * p.record_size), ready_(window, 0) {}

  // Next item to compute; kEnd when there is none left (or stopping); kWait when the window
  // is full and block is false.
  std::size_t take(bool block) {
    std::unique_lock<std::mutex> lk(m_);
    for (;;) {
      if (stopping_ || next_ >= plan_.items) return kEnd;
      if (next_ < folded_ + w_) return next_++;
      if (!block) return kWait;
      cv_.wait(lk);
    }
  }

  // A computed record: into the ring, then fold the ready prefix.
  void deliver(std::size_t item, const double* rec) {
    std::lock_guard<std::mutex> lk(m_);
    const std::size_t L = plan_.record_size;
    std::memcpy(&ring_[(item % w_) * L], rec, L * sizeof(double));
    ready_[item % w_] = 1;
    bool advanced = false;
    while (error_.empty() && ready_[folded_ % w_]) {
      const double* r = &ring_[(folded_ % w_) * L];
      try {
        if (ck_.open()) ck_.append(folded_, r);
        sink_.consume(folded_, r);
      } catch (const std::exception& e) {
        fail_locked(e.what());
        break;
      }
      if (plan_.failed && plan_.failed(r)) ++failed_;
      ready_[folded_ % w_] = 0;
      ++folded_;
      advanced = true;
    }
    if (advanced) cv_.notify_all();
  }

  void stop() {
    std::lock_guard<std::mutex> lk(m_);
    stopping_ = true;
    cv_.notify_all();
  }

  void fail(const std::string& why) {
    std::lock_guard<std::mutex> lk(m_);
    fail_locked(why);
  }

  std::size_t folded() {
    std::lock_guard<std::mutex> lk(m_);
    return folded_;
  }
  std::size_t failed() {
    std::lock_guard<std::mutex> lk(m_);
    return failed_;
  }
  std::string error() {
    std::lock_guard<std::mutex> lk(m_);
    return error_;
  }
  void add_failed(std::size_t n) { failed_ += n; }

 private:
  void fail_locked(const std::string& why) {
    if (error_.empty()) error_ = why;
    stopping_ = true;
    cv_.notify_all();
  }

  const StudyPlan& plan_;
  Sink& sink_;
  detail::Checkpoint& ck_;
  const std::size_t w_;
  std::mutex m_;
  std::condition_variable cv_;
  std::size_t next_, folded_;
  std::size_t failed_ = 0;
  bool stopping_ = false;
  std::string error_;
  std::vector<double> ring_;
  std::vector<char> ready_;
};

// Computes one item, turning an exception into a message naming the item.
bool compute_item(const StudyPlan& plan, std::size_t item, double* out, std::string& err) {
  try {
    plan.compute(item, out);
    return true;
  } catch (const std::exception& e) {
    err = "item " + std::to_string(item) + ": " + e.what();
  }
  return false;
}

#if SNARC_HAS_MPI
// Messages: a request from a rank's thread carries [slot, item done or kEnd, identity hash,
// record]; the reply (tag kAssign + slot) carries the next item or kEnd; kDone ends a rank.
constexpr int kRequest = 1, kDone = 2, kAssign = 16;

// The root thread that serves the other ranks until each has reported it is done.
void serve_ranks(const StudyPlan& plan, Coordinator& co, std::uint64_t hash) {
  const std::size_t L = plan.record_size;
  std::vector<std::uint64_t> buf(3 + L);
  std::deque<std::pair<int, std::uint64_t>> pending;  // (rank, slot) waiting for an item
  int remaining = mpi::size() - 1;
  while (remaining > 0) {
    bool busy = false;
    int flag = 0;
    MPI_Status st{};
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      busy = true;
      int bytes = 0;
      MPI_Get_count(&st, MPI_BYTE, &bytes);
      if (st.MPI_TAG == kDone) {
        std::uint64_t failed_there = 0;
        MPI_Recv(&failed_there, 1, MPI_UINT64_T, st.MPI_SOURCE, kDone, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        --remaining;
      } else {
        if (static_cast<std::size_t>(bytes) != 8 * buf.size()) {
          std::fprintf(stderr, "error: rank %d sent a record of %d bytes, expected %zu: it runs a different study\n",
                       st.MPI_SOURCE, bytes, 8 * buf.size());
          mpi::abort_all(1);
        }
        MPI_Recv(buf.data(), bytes, MPI_BYTE, st.MPI_SOURCE, kRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (buf[2] != hash) {
          std::fprintf(stderr,
                       "error: rank %d runs a different study (scenario, options or grids differ from rank 0's; "
                       "is the scenario file the same on every machine?)\n",
                       st.MPI_SOURCE);
          mpi::abort_all(1);
        }
        if (buf[1] != kEnd) co.deliver(buf[1], reinterpret_cast<const double*>(&buf[3]));
        pending.emplace_back(st.MPI_SOURCE, buf[0]);
      }
    }
    // Hand out items to the waiting threads (all of them get kEnd at the end).
    while (!pending.empty()) {
      const std::size_t item = co.take(false);
      if (item == kWait) break;
      std::uint64_t v = item;
      MPI_Send(&v, 1, MPI_UINT64_T, pending.front().first, kAssign + static_cast<int>(pending.front().second),
               MPI_COMM_WORLD);
      pending.pop_front();
      busy = true;
    }
    if (!busy) std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

// A thread of a non-root rank: ask for an item, compute it, send it back with the next request.
void remote_worker(const StudyPlan& plan, unsigned slot, std::uint64_t hash) {
  const std::size_t L = plan.record_size;
  std::vector<std::uint64_t> buf(3 + L, 0);
  buf[0] = slot;
  buf[1] = kEnd;
  buf[2] = hash;
  std::vector<double> rec(L);
  for (;;) {
    MPI_Send(buf.data(), static_cast<int>(8 * buf.size()), MPI_BYTE, 0, kRequest, MPI_COMM_WORLD);
    std::uint64_t item = 0;
    MPI_Recv(&item, 1, MPI_UINT64_T, 0, kAssign + static_cast<int>(slot), MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (item == kEnd) return;
    std::string err;
    if (!compute_item(plan, item, rec.data(), err)) {
      std::fprintf(stderr, "error: rank %d: %s\n", mpi::rank(), err.c_str());
      mpi::abort_all(1);
    }
    buf[1] = item;
    std::memcpy(&buf[3], rec.data(), 8 * L);
  }
}
#endif

unsigned thread_count(const StudyOptions& opt) {
  const unsigned t = opt.threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : opt.threads;
  return std::min(t, 1024u);
}

}  // namespace

StudyOutcome run(const StudyPlan& plan, const StudyOptions& opt, Sink& sink) {
  if (plan.items == 0) throw std::invalid_argument("study: no work items");
  if (plan.record_size == 0 || !plan.compute) throw std::invalid_argument("study: record size 0 or no compute function");
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const double cpu0 = cpu_seconds();
  StudyOutcome out;
  out.total = plan.items;
  out.ranks = static_cast<std::size_t>(mpi::size());
  const std::uint64_t hash = detail::fnv1a(plan.identity.data(), plan.identity.size());
  const unsigned threads = static_cast<unsigned>(std::min<std::size_t>(thread_count(opt), plan.items));
  out.threads = threads;

#if SNARC_HAS_MPI
  if (mpi::active() && !mpi::is_root()) {
    // A worker rank: its threads serve the root until it says there is nothing left.
    std::vector<std::thread> pool;
    for (unsigned i = 0; i < threads; ++i) pool.emplace_back(remote_worker, std::cref(plan), i, hash);
    for (auto& t : pool) t.join();
    std::uint64_t zero = 0;
    MPI_Send(&zero, 1, MPI_UINT64_T, 0, kDone, MPI_COMM_WORLD);
    out.root = false;
    out.complete = true;
    out.elapsed_s = elapsed();
    out.cpu_s = cpu_seconds() - cpu0;
    return out;
  }
#endif

  // The checkpoint first: a resumed study replays what it holds into the sink.
  detail::Checkpoint ck;
  std::size_t start = 0, replay_failed = 0;
  if (!opt.checkpoint.empty()) {
    if (opt.resume) {
      ck = detail::Checkpoint::resume(opt.checkpoint, plan.identity, plan.items, plan.record_size,
                                      [&](std::size_t i, const double* r) {
                                        sink.consume(i, r);
                                        if (plan.failed && plan.failed(r)) ++replay_failed;
                                      },
                                      start);
    } else {
      ck = detail::Checkpoint::create(opt.checkpoint, plan.identity, plan.items, plan.record_size);
    }
  } else if (opt.resume) {
    throw std::invalid_argument("study: resume without a checkpoint path");
  }
  out.resumed = start;

  const std::size_t window = opt.window == 0 ? 1024 : opt.window;
  Coordinator co(plan, sink, ck, window, start);
  co.add_failed(replay_failed);
  std::atomic<unsigned> running{0};
  std::mutex wake_m;
  std::condition_variable wake;
  const auto finished = [&] {
    std::lock_guard<std::mutex> lk(wake_m);
    --running;
    wake.notify_all();
  };
  auto local = [&] {
    std::vector<double> rec(plan.record_size);
    for (std::size_t item = co.take(true); item != kEnd; item = co.take(true)) {
      std::string err;
      if (!compute_item(plan, item, rec.data(), err)) {
        co.fail(err);
        break;
      }
      co.deliver(item, rec.data());
    }
    finished();
  };
  std::vector<std::thread> pool;
  running = threads;
  for (unsigned i = 0; i < threads; ++i) pool.emplace_back(local);
#if SNARC_HAS_MPI
  if (mpi::active()) {
    ++running;
    pool.emplace_back([&] {
      serve_ranks(plan, co, hash);
      finished();
    });
  }
#endif
  // The calling thread watches: stop flag, progress.
  const auto report = [&] {
    if (!opt.progress) return;
    Progress p;
    p.done = co.folded();
    p.total = plan.items;
    p.resumed = start;
    p.failed = co.failed();
    p.elapsed_s = elapsed();
    opt.progress(p);
  };
  {
    std::unique_lock<std::mutex> lk(wake_m);
    while (running > 0) {
      wake.wait_for(lk, std::chrono::duration<double>(opt.progress_interval_s));
      if (opt.stop && opt.stop->load()) co.stop();
      lk.unlock();
      report();
      lk.lock();
    }
  }
  for (auto& t : pool) t.join();
  report();
  if (const std::string e = co.error(); !e.empty()) throw std::runtime_error(e);
  out.done = co.folded();
  out.failed = co.failed();
  out.complete = out.done == plan.items;
  out.elapsed_s = elapsed();
  out.cpu_s = cpu_seconds() - cpu0;
  return out;
}

}  // namespace snarc::studies
