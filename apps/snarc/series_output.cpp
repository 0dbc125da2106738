// Series streamed to disk as the run goes (CSV or gzip CSV) plus a bounded decimated copy for
// the figures; see series_output.hpp.
#include "series_output.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <condition_variable>
#include <deque>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "output_dir.hpp"
#include "series_text.hpp"
#include "snarc/report/report.hpp"

namespace snarc::app {

namespace {

constexpr double kAngleResolution = 1e-9;  // rad: angles, positions (m) alike
constexpr int kEstimateDigits = 7;         // w_norm, alpha: float's resolution (the MCU controller's type)
constexpr std::size_t kPiece = 1u << 20;   // bytes handed to the file at a time

// Fewest decimals d (<= 12) with 10^-d <= step / 10: rounding stays below a twentieth of a step.
int decimals_for(double step) {
  if (!(std::isfinite(step) && step > 0)) return 9;
  for (int d = 0; d <= 12; ++d)
    if (std::pow(10.0, -d) <= step / 10.0 * (1 + 1e-12)) return d;
  return 12;
}

// Fewest decimals that write every multiple of ts exactly (ts itself in d decimals), else -1.
int exact_decimals(double ts) {
  for (int d = 0; d <= 12; ++d) {
    const double scaled = ts * std::pow(10.0, d);
    if (std::fabs(scaled - std::round(scaled)) <= 1e-9 * std::max(1.0, scaled)) return d;
  }
  return -1;
}

// The smallest command step of the scenario: the PWM step, else the finest PWM snarc models
// (16 bits), over the joints' limits.
double command_step(const sim::Scenario& s) {
  double step = INFINITY;
  for (const auto& j : s.plant.joints) {
    const double lim = s.plant.motors_enabled ? j.motor.u_max : j.torque_limit;
    if (!(std::isfinite(lim) && lim > 0 && lim < 1e8)) continue;
    const bool pwm = s.plant.motors_enabled && s.pwm_bits > 1;
    const double counts = pwm ? std::ldexp(1.0, s.pwm_bits - 1) - 1 : std::ldexp(1.0, 15) - 1;
    step = std::min(step, lim / counts);
  }
  return std::isfinite(step) ? step : 1e-5;  // no finite limit: 1e-6 V (N m) after /10
}

// A file written through a temporary, checked at every step; gzip or plain. The pieces are
// compressed and written by a thread of its own, so that the simulation goes on meanwhile.
class SeriesFile {
 public:
  SeriesFile(std::string path, bool gz) : path_(std::move(path)), tmp_(path_ + ".tmp." + std::to_string(::getpid())) {
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) fail("cannot create", errno);
    if (gz) {
      gz_ = ::gzdopen(fd_, "wb1");
      if (gz_ == nullptr) fail("cannot start gzip on", errno != 0 ? errno : ENOMEM);
      ::gzbuffer(gz_, 1u << 17);
    }
  }
  ~SeriesFile() {
    stop_worker();
    if (gz_ != nullptr) ::gzclose(gz_);
    else if (fd_ >= 0) ::close(fd_);
    if (!placed_) ::unlink(tmp_.c_str());
  }
  SeriesFile(const SeriesFile&) = delete;
  SeriesFile& operator=(const SeriesFile&) = delete;

  // Hands one piece to the writing thread (at most two wait, so memory stays bounded); a
  // failure of an earlier piece is thrown here.
  void write(std::string&& piece) {
    if (piece.empty()) return;
    std::unique_lock<std::mutex> lock(mu_);
    if (!worker_.joinable()) worker_ = std::thread([this] { work(); });
    room_.wait(lock, [this] { return queue_.size() < 2 || !failure_.empty(); });
    if (!failure_.empty()) throw std::runtime_error(failure_);
    queue_.push_back(std::move(piece));
    ready_.notify_one();
  }

  // Finish, flush to disk, close, rename onto the final name.
  void place() {
    stop_worker();
    if (!failure_.empty()) throw std::runtime_error(failure_);
    finish();
  }

 private:
  // The writing thread: compresses and writes the pieces in order; stops at the first failure.
  void work() {
    std::unique_lock<std::mutex> lock(mu_);
    for (;;) {
      ready_.wait(lock, [this] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;
      std::string piece = std::move(queue_.front());
      queue_.pop_front();
      lock.unlock();
      std::string failed;
      try {
        write_now(piece);
      } catch (const std::exception& e) {
        failed = e.what();
      }
      lock.lock();
      if (!failed.empty()) {
        failure_ = failed;
        queue_.clear();
        closing_ = true;
      }
      room_.notify_one();
    }
  }

  void stop_worker() {
    {
      const std::lock_guard<std::mutex> lock(mu_);
      closing_ = true;
    }
    ready_.notify_one();
    if (worker_.joinable()) worker_.join();
  }

  void write_now(const std::string& text) {
    if (gz_ != nullptr) {
      errno = 0;
      if (::gzwrite(gz_, text.data(), static_cast<unsigned>(text.size())) != static_cast<int>(text.size())) gz_fail("cannot write");
      return;
    }
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) fail("cannot write", n < 0 ? errno : EIO);
      done += static_cast<std::size_t>(n);
    }
  }

  void finish() {
    if (gz_ != nullptr) {
      errno = 0;
      if (::gzflush(gz_, Z_FINISH) != Z_OK) gz_fail("cannot finish");
    }
    if (::fsync(fd_) != 0) fail("cannot flush", errno);
    if (gz_ != nullptr) {
      errno = 0;
      const int rc = ::gzclose(gz_);
      gz_ = nullptr;
      fd_ = -1;
      if (rc != Z_OK) fail("cannot close", errno != 0 ? errno : EIO);
    } else {
      const int rc = ::close(fd_);
      fd_ = -1;
      if (rc != 0) fail("cannot close", errno);
    }
    if (std::rename(tmp_.c_str(), path_.c_str()) != 0) fail("cannot rename the temporary onto", errno);
    placed_ = true;
  }

  [[noreturn]] void fail(const char* what, int err) const {
    throw std::runtime_error(std::string("series: ") + what + " " + path_ + ": " + std::strerror(err));
  }
  [[noreturn]] void gz_fail(const char* what) const {
    int zerr = Z_OK;
    const char* msg = ::gzerror(gz_, &zerr);
    if (zerr == Z_ERRNO || errno != 0) fail(what, errno != 0 ? errno : EIO);
    throw std::runtime_error(std::string("series: ") + what + " " + path_ + ": zlib: " + (msg != nullptr ? msg : "error"));
  }

  std::string path_, tmp_;
  int fd_ = -1;
  gzFile gz_ = nullptr;
  bool placed_ = false;
  // The writing thread and its queue (guarded by mu_).
  std::thread worker_;
  std::mutex mu_;
  std::condition_variable ready_, room_;
  std::deque<std::string> queue_;
  bool closing_ = false;
  std::string failure_;
};

// The kept copy: buckets of samples, each keeping its first sample and the samples where
// e_j, u_cmd,j reach their minimum and maximum and where the path gap is largest.
class Keeper {
 public:
  void begin(const sim::SeriesLayout& lay) {
    n_ = lay.joints;
    task_ = lay.has_task;
    width_ = 2 + 9 * n_ + (task_ ? 4 : 0);
    final_start_ = lay.final_start;
    const std::size_t slots = 2 + 4 * n_;
    const std::size_t buckets = std::max<std::size_t>(1, kKeptRows / 2 / slots);
    len_a_ = std::max<std::size_t>(1, (lay.final_start + buckets - 1) / buckets);
    len_b_ = std::max<std::size_t>(1, (lay.samples - lay.final_start + buckets - 1) / buckets);
    slot_.assign(slots, Slot{});
    for (Slot& s : slot_) s.row.assign(width_, 0.0);
    row_.assign(width_, 0.0);
    kept_ = sim::Series{};
    kept_.joints = n_;
    kept_.has_task = task_;
    bucket_end_ = 0;
  }

  void add(const sim::SampleRow& r) {
    if (r.k >= bucket_end_) {
      flush();
      const std::size_t len = r.k < final_start_ ? len_a_ : len_b_;
      bucket_end_ = r.k + len;
      if (r.k < final_start_) bucket_end_ = std::min(bucket_end_, final_start_);
    }
    flatten(r);
    const bool first = !slot_[0].used;
    offer(0, first ? 1.0 : 0.0, true);
    for (std::size_t j = 0; j < n_; ++j) {
      offer(1 + 4 * j, -r.e[j], false);
      offer(2 + 4 * j, r.e[j], false);
      offer(3 + 4 * j, -r.u_cmd[j], false);
      offer(4 + 4 * j, r.u_cmd[j], false);
    }
    double gap = 0;
    if (task_) gap = std::hypot(r.p[0] - r.p_d[0], r.p[1] - r.p_d[1]);
    else gap = n_ >= 2 ? std::hypot(r.e[0], r.e[1]) : std::fabs(r.e[0]);
    offer(1 + 4 * n_, gap, false);
  }

  sim::Series finish() {
    flush();
    return std::move(kept_);
  }

 private:
  struct Slot {
    bool used = false;
    std::size_t k = 0;
    double score = 0;
    std::vector<double> row;
  };

  void flatten(const sim::SampleRow& r) {
    std::size_t c = 0;
    row_[c++] = r.t;
    row_[c++] = static_cast<double>(r.k);
    for (const double* v : {r.q, r.q_d, r.e, r.q_meas, r.q_hat, r.q_hat_dot, r.u_cmd, r.u_applied, r.w_norm})
      for (std::size_t j = 0; j < n_; ++j) row_[c++] = v[j];
    row_[1] = r.alpha;  // slot 1 holds alpha; k is in Slot::k
    if (task_)
      for (const double* v : {r.p, r.p_d})
        for (std::size_t j = 0; j < 2; ++j) row_[c++] = v[j];
  }

  // The slot keeps the sample with the largest finite score (the first one for `first`).
  void offer(std::size_t i, double score, bool first) {
    Slot& s = slot_[i];
    if (!std::isfinite(score)) return;
    if (first ? s.used : (s.used && !(score > s.score))) return;
    s.used = true;
    s.score = score;
    s.k = current_k_;
    std::copy(row_.begin(), row_.end(), s.row.begin());
  }

  void flush() {
    std::vector<const Slot*> used;
    for (const Slot& s : slot_)
      if (s.used) used.push_back(&s);
    std::sort(used.begin(), used.end(), [](const Slot* a, const Slot* b) { return a->k < b->k; });
    std::size_t last = std::numeric_limits<std::size_t>::max();
    for (const Slot* s : used) {
      if (s->k == last) continue;
      last = s->k;
      append(s->row);
    }
    for (Slot& s : slot_) s.used = false;
  }

  void append(const std::vector<double>& row) {
    std::size_t c = 0;
    kept_.t.push_back(row[c++]);
    kept_.alpha.push_back(row[c++]);
    for (std::vector<double>* v : {&kept_.q, &kept_.q_d, &kept_.e, &kept_.q_meas, &kept_.q_hat, &kept_.q_hat_dot,
                                   &kept_.u_cmd, &kept_.u_applied, &kept_.w_norm})
      for (std::size_t j = 0; j < n_; ++j) v->push_back(row[c++]);
    if (task_)
      for (std::vector<double>* v : {&kept_.p, &kept_.p_d})
        for (std::size_t j = 0; j < 2; ++j) v->push_back(row[c++]);
  }

 public:
  std::size_t current_k_ = 0;

 private:
  std::size_t n_ = 0, width_ = 0, final_start_ = 0, len_a_ = 1, len_b_ = 1, bucket_end_ = 0;
  bool task_ = false;
  std::vector<Slot> slot_;
  std::vector<double> row_;
  sim::Series kept_;
};

// One series file being filled: the piece in hand (buf[0, len) is text, the rest room for one
// row), handed to the file at `piece` bytes.
struct Stream {
  std::unique_ptr<SeriesFile> file;
  std::string path, buf;
  std::size_t len = 0, row_room = 0, piece = kPiece;

  void open(std::string where, bool gz, const std::vector<std::string>& head, std::size_t piece_bytes) {
    path = std::move(where);
    piece = piece_bytes;
    file = std::make_unique<SeriesFile>(path, gz);
    buf.clear();
    for (std::size_t c = 0; c < head.size(); ++c) buf += (c > 0 ? "," : "") + head[c];
    buf += '\n';
    len = buf.size();
    row_room = head.size() * (kMaxFieldChars + 1) + 1;
    buf.resize(std::max(len, piece) + row_room);
  }
  char* at() { return buf.data() + len; }
  // The row written from at() to p is complete.
  void done(char* p) {
    len = static_cast<std::size_t>(p - buf.data());
    if (len < piece) return;
    buf.resize(len);
    file->write(std::move(buf));
    buf = std::string(piece + row_room, '\0');
    len = 0;
  }
  // The last piece, then finished, flushed, closed and renamed onto path.
  void place() {
    buf.resize(len);
    file->write(std::move(buf));
    buf = std::string();
    len = 0;
    file->place();
    file.reset();
  }
};

}  // namespace

SeriesOptions parse_series_options(const std::string& series, const std::string& format, const std::string& precision) {
  SeriesOptions o;
  const auto integer = [](const std::string& v, std::uint64_t lo, std::uint64_t hi, std::uint64_t& out) {
    if (v.empty() || v.size() > 19 || v.find_first_not_of("0123456789") != std::string::npos) return false;
    out = std::stoull(v);
    return out >= lo && out <= hi;
  };
  if (series == "full") {
    o.mode = SeriesOptions::Mode::Full;
  } else if (series == "none") {
    o.mode = SeriesOptions::Mode::None;
  } else if (series.rfind("every=", 0) == 0 && integer(series.substr(6), 1, 1000000000ULL, o.every)) {
    o.mode = SeriesOptions::Mode::Every;
  } else {
    throw std::invalid_argument("--series: found '" + series +
                                "', allowed full, every=K (an integer K in [1, 1e9]: every K-th sample) or none");
  }
  if (format == "csv") o.format = SeriesOptions::Format::Csv;
  else if (format == "csv.gz") o.format = SeriesOptions::Format::CsvGz;
  else throw std::invalid_argument("--series-format: found '" + format + "', allowed csv or csv.gz");
  std::uint64_t d = 0;
  if (precision == "resolution") o.precision = SeriesOptions::Precision::Resolution;
  else if (precision == "exact") o.precision = SeriesOptions::Precision::Exact;
  else if (integer(precision, 1, 17, d)) o.precision = SeriesOptions::Precision::Digits, o.digits = static_cast<int>(d);
  else
    throw std::invalid_argument("--series-precision: found '" + precision +
                                "', allowed resolution, exact or a number of significant digits 1..17");
  return o;
}

std::string series_file_name(const std::string& controller, const SeriesOptions& o) {
  return "series_" + controller + (o.format == SeriesOptions::Format::CsvGz ? ".csv.gz" : ".csv");
}

std::string reference_file_name(const SeriesOptions& o) {
  return o.format == SeriesOptions::Format::CsvGz ? "reference.csv.gz" : "reference.csv";
}

std::vector<ColumnFormat> series_column_formats(const sim::Scenario& s, const SeriesOptions& o) {
  // Column kinds: t, q, q_d, e, q_meas, q_hat, q_hat_dot, u_cmd, u_applied, w_norm, alpha, task.
  if (o.precision == SeriesOptions::Precision::Exact) return std::vector<ColumnFormat>(12, ColumnFormat{});
  // Digits: every value to D significant digits except t, the row key, kept at its sample grid.
  if (o.precision == SeriesOptions::Precision::Digits) {
    std::vector<ColumnFormat> f(12, ColumnFormat{-1, o.digits});
    f[0] = ColumnFormat{exact_decimals(s.sample_period), 0};
    return f;
  }
  const int angle = decimals_for(10 * kAngleResolution);
  // Encoder angles are whole counts: a tenth of the finest count step, unless noise is added.
  double count = INFINITY;
  bool noise = false;
  for (const auto& j : s.plant.joints) {
    count = std::min(count, 6.283185307179586 / j.encoder.counts_per_rev);
    noise = noise || j.encoder.noise_std > 0;
  }
  const int meas = noise || !std::isfinite(count) ? angle : std::min(angle, decimals_for(count));
  const int velocity = decimals_for(10 * kAngleResolution / s.sample_period);
  const int u = decimals_for(command_step(s));
  const ColumnFormat a{angle, 0}, est{-1, kEstimateDigits};
  return {ColumnFormat{exact_decimals(s.sample_period), 0}, a, a, a, ColumnFormat{meas, 0}, a, ColumnFormat{velocity, 0},
          ColumnFormat{u, 0}, ColumnFormat{u, 0}, est, est, a};
}

double estimate_series_bytes(const sim::Scenario& s, const SeriesOptions& o) {
  if (o.mode == SeriesOptions::Mode::None) return 0;
  const double n = static_cast<double>(s.joints());
  // Per controller t, 8 per joint, alpha (x, y); the reference once: t, q_d (x_d, y_d).
  const double task = n == 2 ? 2.0 : 0.0;
  const double fields = (2.0 + 8.0 * n + task) * static_cast<double>(s.controllers.size()) + 1.0 + n + task;
  const double rows = std::ceil(s.duration / s.sample_period / static_cast<double>(o.every));
  // Bytes per field with its comma: shortest round-trip text ~12; at the resolution ~10;
  // gzip: measured 2.5x-3x smaller on the shipped scenarios, estimated at half to stay safe.
  const double per_field = o.precision == SeriesOptions::Precision::Exact
                               ? 12.0
                               : (o.precision == SeriesOptions::Precision::Digits ? o.digits + 5.0 : 10.0);
  const double ratio = o.format == SeriesOptions::Format::CsvGz ? 0.5 : 1.0;
  return rows * fields * per_field * ratio;
}

struct SeriesOutput::Impl {
  const sim::Scenario& scenario;
  SeriesOptions opt;
  std::function<std::string()> folder;
  std::function<void(const sim::RunResult&)> ended;
  std::vector<ColumnFormat> fmt;
  std::string u_unit;
  sim::SeriesLayout lay;
  Stream series;
  // The reference, written once: each sample k from the first run that reaches it (runs that
  // stopped early leave the rest to the next one), placed by finish().
  Stream reference;
  std::size_t ref_next = 0;
  Keeper keeper;
};

SeriesOutput::SeriesOutput(const sim::Scenario& s, const SeriesOptions& o, std::function<std::string()> folder,
                           std::function<void(const sim::RunResult&)> ended)
    : impl_(new Impl{s, o, std::move(folder), std::move(ended), series_column_formats(s, o), s.plant.motors_enabled ? "V" : "N m",
                     {}, {}, {}, 0, {}}) {
  if (o.mode == SeriesOptions::Mode::None) impl_->folder = nullptr;
}

SeriesOutput::~SeriesOutput() = default;

void SeriesOutput::begin(const sim::SeriesLayout& layout) {
  Impl& m = *impl_;
  m.lay = layout;
  m.keeper.begin(layout);
  m.series.file.reset();
  if (!m.folder) return;
  const bool gz = m.opt.format == SeriesOptions::Format::CsvGz;
  const std::vector<std::string> names = report::joint_names(m.scenario);
  const std::string dir = m.folder();
  m.series.open(dir + "/" + series_file_name(layout.controller, m.opt), gz,
                report::series_csv_header(layout.joints, layout.has_task, m.u_unit, names), kPiece);
  // Its rows are about a fifth of a controller's: smaller pieces keep the memory in flight small.
  if (!m.reference.file && m.ref_next == 0)
    m.reference.open(dir + "/" + reference_file_name(m.opt), gz,
                     report::reference_csv_header(layout.joints, layout.has_task, names), kPiece / 4);
}

void SeriesOutput::row(const sim::SampleRow& r) {
  Impl& m = *impl_;
  m.keeper.current_k_ = r.k;
  m.keeper.add(r);
  if (!m.series.file || r.k % m.opt.every != 0) return;
  // Straight into the piece (room for one row is always left), handed on at its size.
  const std::size_t n = m.lay.joints;
  char* p = put_field(m.series.at(), r.t, m.fmt[0]);
  const double* cols[] = {r.q, r.e, r.q_meas, r.q_hat, r.q_hat_dot, r.u_cmd, r.u_applied, r.w_norm};
  const std::size_t kinds[] = {1, 3, 4, 5, 6, 7, 8, 9};  // their formats (series_column_formats order)
  for (std::size_t c = 0; c < 8; ++c)
    for (std::size_t j = 0; j < n; ++j) {
      *p++ = ',';
      p = put_field(p, cols[c][j], m.fmt[kinds[c]]);
    }
  *p++ = ',';
  p = put_field(p, r.alpha, m.fmt[10]);
  if (r.p != nullptr)
    for (std::size_t j = 0; j < 2; ++j) {
      *p++ = ',';
      p = put_field(p, r.p[j], m.fmt[11]);
    }
  *p++ = '\n';
  m.series.done(p);
  if (r.k != m.ref_next || !m.reference.file) return;
  // The reference of a sample no earlier run reached.
  m.ref_next = r.k + m.opt.every;
  char* q = put_field(m.reference.at(), r.t, m.fmt[0]);
  for (std::size_t j = 0; j < n; ++j) {
    *q++ = ',';
    q = put_field(q, r.q_d[j], m.fmt[2]);
  }
  if (r.p_d != nullptr)
    for (std::size_t j = 0; j < 2; ++j) {
      *q++ = ',';
      q = put_field(q, r.p_d[j], m.fmt[11]);
    }
  *q++ = '\n';
  m.reference.done(q);
}

void SeriesOutput::end(sim::RunResult& result) {
  Impl& m = *impl_;
  result.series = m.keeper.finish();
  if (m.ended) m.ended(result);
  if (!m.series.file) return;
  m.series.place();
  files_.push_back(m.series.path);
  test_kill_point();
}

void SeriesOutput::finish() {
  Impl& m = *impl_;
  if (!m.reference.file) return;
  m.reference.place();
  files_.push_back(m.reference.path);
  test_kill_point();
}

}  // namespace snarc::app
