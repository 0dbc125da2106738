// snarc processor-in-the-loop wire protocol, version 2: one header shared by the firmware and
// the host. Header-only, no heap, no exceptions, no I/O; fixed sizes.
//
// Framing: each frame is COBS-encoded (consistent overhead byte stuffing) and ends with one
// 0x00 byte, so a receiver resynchronises at the next zero after any corruption. Decoded frame
// (little endian):
//   byte 0      version (kVersion = 1)
//   byte 1      type (Measurement = 1: host -> MCU; Command = 2: MCU -> host; Stop = 3: host -> MCU)
//   bytes 2..5  sequence number (uint32): the host numbers samples 0, 1, 2, ...; the MCU's
//               answer repeats the number of the sample it answers
//   payload     type-specific, below
//   last 2      CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF) of everything before it
// Measurement payload: time_us (uint32); q[2], q_d[2], qd_d[2], qdd_d[2] (IEEE float, rad,
//                  rad/s, rad/s^2): the measured joint angles and the reference of this sample.
// Command payload: duty[2] (int16), u[2] (float, V: the controller's output before the duty
//                  rounding), status (uint16, bit field kStatus*), step_cycles (uint32: the
//                  controller step's cost, DWT cycles on the Due, instructions under QEMU
//                  -icount), errors (uint16: bad frames seen by the MCU so far).
// Stop payload: none. The MCU zeroes its outputs, answers with a command frame carrying
//                  kStatusStopped and ends the run.
// Errors the receiver tells apart (and counts): a frame that does not decode (COBS or length),
// a CRC mismatch, a wrong version or type, a sequence number that is not the next one (gap:
// lost frames; lower or equal: out of order or repeated), and a frame later than its deadline
// (the receiver's clock, see RxStats::late).
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace snarc::pil {

inline constexpr std::uint8_t kVersion = 2;
inline constexpr std::uint8_t kTypeMeasurement = 1;
inline constexpr std::uint8_t kTypeCommand = 2;
inline constexpr std::uint8_t kTypeStop = 3;

/// Status bits of a command frame.
inline constexpr std::uint16_t kStatusOk = 0;
inline constexpr std::uint16_t kStatusRejected = 1u << 0;   // controller rejected the sample
inline constexpr std::uint16_t kStatusStopped = 1u << 1;    // outputs zeroed, loop stopped
inline constexpr std::uint16_t kStatusBadFrame = 1u << 2;   // the frame was refused (bad): not used
inline constexpr std::uint16_t kStatusCostInstructions = 1u << 3;  // step_cycles counts instructions (QEMU)
/// Bad frames (any error class) after which the MCU zeroes its outputs and stops.
inline constexpr std::uint16_t kStopAfterBadFrames = 3;

struct Measurement {
  std::uint32_t seq = 0;
  std::uint32_t time_us = 0;
  float q[2] = {0, 0};      ///< measured joint angles, rad
  float q_d[2] = {0, 0};    ///< reference, rad
  float qd_d[2] = {0, 0};   ///< its velocity, rad/s
  float qdd_d[2] = {0, 0};  ///< its acceleration, rad/s^2
};

struct Command {
  std::uint32_t seq = 0;
  std::int16_t duty[2] = {0, 0};
  float u[2] = {0, 0};  ///< controller output, V (duty = round(u max_count / u_max), clamped)
  std::uint16_t status = kStatusOk;
  std::uint32_t step_cycles = 0;
  std::uint16_t errors = 0;
};

inline constexpr std::size_t kHeaderBytes = 6, kCrcBytes = 2;
inline constexpr std::size_t kMeasurementBytes = kHeaderBytes + 36 + kCrcBytes;  // 44
inline constexpr std::size_t kCommandBytes = kHeaderBytes + 20 + kCrcBytes;      // 28
inline constexpr std::size_t kStopBytes = kHeaderBytes + kCrcBytes;              // 8
/// Longest decoded frame.
inline constexpr std::size_t kMaxDecoded = kMeasurementBytes;
/// Largest encoded frame: COBS adds one byte per 254 plus the leading one, and the 0x00.
inline constexpr std::size_t kMaxEncoded = kMaxDecoded + 2 + 1;

/// Time of a sample in s, as both ends compute it from time_us (the same float on both).
constexpr float seconds(std::uint32_t time_us) { return static_cast<float>(static_cast<double>(time_us) * 1e-6); }

/// The signed duty of output u (V) for a PWM whose full duty `max_count` gives `u_max` V:
/// rounded half away from zero, clamped to +/-max_count (the firmware's and the host's rule).
inline std::int16_t duty_of(float u, double u_max, std::int16_t max_count) {
  const double d = std::round(static_cast<double>(u) * (static_cast<double>(max_count) / u_max));
  const double m = static_cast<double>(max_count);
  return static_cast<std::int16_t>(d > m ? m : (d < -m ? -m : (d == d ? d : 0.0)));
}

/// CRC-16/CCITT-FALSE of `n` bytes (check value of "123456789": 0x29B1).
constexpr std::uint16_t crc16(const std::uint8_t* p, std::size_t n) {
  std::uint16_t crc = 0xFFFF;
  for (std::size_t i = 0; i < n; ++i) {
    crc = static_cast<std::uint16_t>(crc ^ (static_cast<std::uint16_t>(p[i]) << 8));
    for (int b = 0; b < 8; ++b)
      crc = static_cast<std::uint16_t>((crc & 0x8000u) ? ((crc << 1) ^ 0x1021u) : (crc << 1));
  }
  return crc;
}

/// COBS-encodes `n` bytes (n < 254) into `out` followed by the 0x00 delimiter; returns the
/// bytes written (n + 2).
constexpr std::size_t cobs_encode(const std::uint8_t* in, std::size_t n, std::uint8_t* out) {
  std::size_t code_at = 0, o = 1;
  std::uint8_t code = 1;
  for (std::size_t i = 0; i < n; ++i) {
    if (in[i] == 0) {
      out[code_at] = code;
      code_at = o++;
      code = 1;
    } else {
      out[o++] = in[i];
      ++code;
    }
  }
  out[code_at] = code;
  out[o++] = 0;
  return o;
}

/// Decodes one COBS frame of `n` bytes (without the 0x00) into `out` (capacity `cap`);
/// returns the decoded length, or 0 when it is not valid COBS or does not fit.
constexpr std::size_t cobs_decode(const std::uint8_t* in, std::size_t n, std::uint8_t* out, std::size_t cap) {
  std::size_t i = 0, o = 0;
  while (i < n) {
    const std::uint8_t code = in[i++];
    if (code == 0 || i + code - 1 > n) return 0;
    for (std::uint8_t k = 1; k < code; ++k) {
      if (o >= cap || in[i] == 0) return 0;
      out[o++] = in[i++];
    }
    if (code != 0xFF && i < n) {
      if (o >= cap) return 0;
      out[o++] = 0;
    }
  }
  return o;
}

namespace detail {
constexpr void put16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
constexpr void put32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
constexpr std::uint16_t get16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
constexpr std::uint32_t get32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
constexpr void putf(std::uint8_t* p, float v) { put32(p, std::bit_cast<std::uint32_t>(v)); }
constexpr float getf(const std::uint8_t* p) { return std::bit_cast<float>(get32(p)); }
constexpr std::size_t finish(std::uint8_t* raw, std::size_t n, std::uint8_t* out) {
  put16(raw + n, crc16(raw, n));
  return cobs_encode(raw, n + kCrcBytes, out);
}
}  // namespace detail

/// Encodes a measurement frame into `out` (>= kMaxEncoded bytes); returns its length.
constexpr std::size_t encode(const Measurement& m, std::uint8_t* out) {
  std::uint8_t raw[kMeasurementBytes] = {};
  raw[0] = kVersion;
  raw[1] = kTypeMeasurement;
  detail::put32(raw + 2, m.seq);
  detail::put32(raw + 6, m.time_us);
  for (std::size_t i = 0; i < 2; ++i) {
    detail::putf(raw + 10 + 4 * i, m.q[i]);
    detail::putf(raw + 18 + 4 * i, m.q_d[i]);
    detail::putf(raw + 26 + 4 * i, m.qd_d[i]);
    detail::putf(raw + 34 + 4 * i, m.qdd_d[i]);
  }
  return detail::finish(raw, kMeasurementBytes - kCrcBytes, out);
}

/// Encodes a command frame into `out` (>= kMaxEncoded bytes); returns its length.
constexpr std::size_t encode(const Command& c, std::uint8_t* out) {
  std::uint8_t raw[kCommandBytes] = {};
  raw[0] = kVersion;
  raw[1] = kTypeCommand;
  detail::put32(raw + 2, c.seq);
  detail::put16(raw + 6, static_cast<std::uint16_t>(c.duty[0]));
  detail::put16(raw + 8, static_cast<std::uint16_t>(c.duty[1]));
  detail::putf(raw + 10, c.u[0]);
  detail::putf(raw + 14, c.u[1]);
  detail::put16(raw + 18, c.status);
  detail::put32(raw + 20, c.step_cycles);
  detail::put16(raw + 24, c.errors);
  return detail::finish(raw, kCommandBytes - kCrcBytes, out);
}

/// The end-of-run request (no payload).
struct Stop {
  std::uint32_t seq = 0;
};

/// Encodes a stop frame into `out` (>= kMaxEncoded bytes); returns its length.
constexpr std::size_t encode(const Stop& s, std::uint8_t* out) {
  std::uint8_t raw[kStopBytes] = {};
  raw[0] = kVersion;
  raw[1] = kTypeStop;
  detail::put32(raw + 2, s.seq);
  return detail::finish(raw, kStopBytes - kCrcBytes, out);
}

/// Why a received frame was refused (Ok: accepted).
enum class RxError : std::uint8_t { Ok, Framing, Crc, Version, Type, Gap, OutOfOrder, Late };

/// Counts of every outcome, by class.
struct RxStats {
  std::uint32_t ok = 0, framing = 0, crc = 0, version = 0, type = 0, gap = 0, out_of_order = 0, late = 0;
  std::uint32_t bad() const { return framing + crc + version + type + gap + out_of_order + late; }
  void count(RxError e) {
    switch (e) {
      case RxError::Ok: ++ok; break;
      case RxError::Framing: ++framing; break;
      case RxError::Crc: ++crc; break;
      case RxError::Version: ++version; break;
      case RxError::Type: ++type; break;
      case RxError::Gap: ++gap; break;
      case RxError::OutOfOrder: ++out_of_order; break;
      case RxError::Late: ++late; break;
    }
  }
};

namespace detail {
// Decodes and checks version, type, length and CRC; the raw frame in `raw`.
constexpr RxError open_frame(const std::uint8_t* in, std::size_t n, std::uint8_t type, std::size_t want,
                             std::uint8_t* raw) {
  const std::size_t len = cobs_decode(in, n, raw, kMaxDecoded);
  if (len < kHeaderBytes + kCrcBytes) return RxError::Framing;
  if (get16(raw + len - kCrcBytes) != crc16(raw, len - kCrcBytes)) return RxError::Crc;
  if (raw[0] != kVersion) return RxError::Version;
  if (raw[1] != type || len != want) return RxError::Type;
  return RxError::Ok;
}
}  // namespace detail

/// Decodes a measurement frame (COBS bytes without the 0x00).
constexpr RxError decode(const std::uint8_t* in, std::size_t n, Measurement& m) {
  std::uint8_t raw[kMaxDecoded] = {};  // room for the longest frame: another type is a Type error
  if (RxError e = detail::open_frame(in, n, kTypeMeasurement, kMeasurementBytes, raw); e != RxError::Ok) return e;
  m.seq = detail::get32(raw + 2);
  m.time_us = detail::get32(raw + 6);
  for (std::size_t i = 0; i < 2; ++i) {
    m.q[i] = detail::getf(raw + 10 + 4 * i);
    m.q_d[i] = detail::getf(raw + 18 + 4 * i);
    m.qd_d[i] = detail::getf(raw + 26 + 4 * i);
    m.qdd_d[i] = detail::getf(raw + 34 + 4 * i);
  }
  return RxError::Ok;
}

/// Decodes a command frame (COBS bytes without the 0x00).
constexpr RxError decode(const std::uint8_t* in, std::size_t n, Command& c) {
  std::uint8_t raw[kMaxDecoded] = {};
  if (RxError e = detail::open_frame(in, n, kTypeCommand, kCommandBytes, raw); e != RxError::Ok) return e;
  c.seq = detail::get32(raw + 2);
  c.duty[0] = static_cast<std::int16_t>(detail::get16(raw + 6));
  c.duty[1] = static_cast<std::int16_t>(detail::get16(raw + 8));
  c.u[0] = detail::getf(raw + 10);
  c.u[1] = detail::getf(raw + 14);
  c.status = detail::get16(raw + 18);
  c.step_cycles = detail::get32(raw + 20);
  c.errors = detail::get16(raw + 24);
  return RxError::Ok;
}

/// Decodes a stop frame (COBS bytes without the 0x00).
constexpr RxError decode(const std::uint8_t* in, std::size_t n, Stop& s) {
  std::uint8_t raw[kMaxDecoded] = {};
  if (RxError e = detail::open_frame(in, n, kTypeStop, kStopBytes, raw); e != RxError::Ok) return e;
  s.seq = detail::get32(raw + 2);
  return RxError::Ok;
}

/// Type byte of a frame that decodes and passes its CRC and version check, else 0.
constexpr std::uint8_t frame_type(const std::uint8_t* in, std::size_t n) {
  std::uint8_t raw[kMaxDecoded] = {};
  const std::size_t len = cobs_decode(in, n, raw, kMaxDecoded);
  if (len < kHeaderBytes + kCrcBytes || detail::get16(raw + len - kCrcBytes) != crc16(raw, len - kCrcBytes)) return 0;
  return raw[0] == kVersion ? raw[1] : 0;
}

/// Sequence check of a stream: the first accepted frame sets the start; then each frame must
/// carry the next number. A higher one is a gap (frames lost; accepted, the stream resumes from
/// it); a lower or equal one is out of order (refused).
struct SequenceCheck {
  bool started = false;
  std::uint32_t next = 0;
  constexpr RxError check(std::uint32_t seq) {
    if (!started) {
      started = true;
      next = seq + 1;
      return RxError::Ok;
    }
    if (seq == next) {
      ++next;
      return RxError::Ok;
    }
    if (static_cast<std::int32_t>(seq - next) > 0) {
      next = seq + 1;
      return RxError::Gap;
    }
    return RxError::OutOfOrder;
  }
};

/// Byte-stream splitter: feed received bytes; at each 0x00 a complete COBS frame is in
/// frame()/size(). Overlong input (no 0x00 within kMaxEncoded bytes) is dropped as Framing.
struct FrameReader {
  std::uint8_t buf[kMaxEncoded] = {};
  std::size_t n = 0;
  bool overflow = false;
  /// True when `byte` completed a frame (then frame()/size() hold it until the next push).
  constexpr bool push(std::uint8_t byte, RxStats& stats) {
    if (byte == 0) {
      const bool had = n > 0 && !overflow;
      if (overflow) stats.count(RxError::Framing);
      overflow = false;
      last = n;
      n = 0;
      return had;
    }
    if (n >= kMaxEncoded) {
      overflow = true;
      return false;
    }
    buf[n++] = byte;
    return false;
  }
  constexpr const std::uint8_t* frame() const { return buf; }
  constexpr std::size_t size() const { return last; }

 private:
  std::size_t last = 0;
};

}  // namespace snarc::pil
