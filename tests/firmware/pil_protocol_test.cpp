// The PIL wire protocol (include/snarc/pil/protocol.hpp): CRC, COBS framing, frame round trips,
// and detection of corrupted, dropped and reordered frames by a receiver fed through a proxy.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "snarc/pil/protocol.hpp"

namespace pil = snarc::pil;

namespace {

constexpr bool measurement_round_trip() {
  pil::Measurement m;
  m.seq = 0x01020304u;
  m.time_us = 0;
  m.q[0] = -1.5f;
  m.q[1] = 0.25f;
  m.qdd_d[1] = -3.0e-7f;
  std::uint8_t buf[pil::kMaxEncoded] = {};
  const std::size_t n = pil::encode(m, buf);
  pil::Measurement back;
  return buf[n - 1] == 0 && pil::decode(buf, n - 1, back) == pil::RxError::Ok && back.seq == m.seq &&
         back.q[0] == -1.5f && back.q[1] == 0.25f && back.qdd_d[1] == -3.0e-7f;
}
static_assert(measurement_round_trip(), "the codec works at compile time (as on the MCU)");

// Receiver of a byte stream: framing, decoding and the sequence check, counting each outcome.
struct Receiver {
  pil::FrameReader reader;
  pil::SequenceCheck seq;
  pil::RxStats stats;
  std::vector<pil::Measurement> accepted;
  void feed(const std::vector<std::uint8_t>& bytes) {
    for (std::uint8_t b : bytes) {
      if (!reader.push(b, stats)) continue;
      pil::Measurement m;
      pil::RxError e = pil::decode(reader.frame(), reader.size(), m);
      if (e == pil::RxError::Ok) e = seq.check(m.seq);
      stats.count(e);
      if (e == pil::RxError::Ok || e == pil::RxError::Gap) accepted.push_back(m);
    }
  }
};

std::vector<std::uint8_t> frame_of(std::uint32_t seq) {
  pil::Measurement m;
  m.seq = seq;
  m.time_us = seq * 1000u;
  m.q[0] = static_cast<float>(seq) * 7.0f - 300.0f;
  m.q[1] = -static_cast<float>(seq);
  std::uint8_t buf[pil::kMaxEncoded] = {};
  const std::size_t n = pil::encode(m, buf);
  return {buf, buf + n};
}

}  // namespace

TEST(PilProtocol, Crc16CheckValue) {
  const std::uint8_t s[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(pil::crc16(s, sizeof s), 0x29B1);
}

TEST(PilProtocol, CobsRoundTripAndRejects) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    std::uint8_t in[40], enc[48], dec[40];
    const std::size_t n = 1 + rng() % 40;
    for (std::size_t i = 0; i < n; ++i) in[i] = (rng() % 3 == 0) ? 0 : static_cast<std::uint8_t>(rng());
    const std::size_t m = pil::cobs_encode(in, n, enc);
    ASSERT_EQ(m, n + 2);
    for (std::size_t i = 0; i + 1 < m; ++i) ASSERT_NE(enc[i], 0) << "a zero inside the frame";
    ASSERT_EQ(enc[m - 1], 0);
    ASSERT_EQ(pil::cobs_decode(enc, m - 1, dec, sizeof dec), n);
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(dec[i], in[i]);
    EXPECT_EQ(pil::cobs_decode(enc, m - 1, dec, n - 1 + (n == 1)), n == 1 ? 1u : 0u);  // too small a buffer
  }
  const std::uint8_t bad[] = {5, 1, 2};  // code says 4 more bytes, 2 present
  std::uint8_t out[8];
  EXPECT_EQ(pil::cobs_decode(bad, sizeof bad, out, sizeof out), 0u);
}

TEST(PilProtocol, CommandRoundTrip) {
  pil::Command c;
  c.seq = 77;
  c.duty[0] = -4095;
  c.duty[1] = 12;
  c.u[0] = -23.5f;
  c.u[1] = 1e-3f;
  c.status = pil::kStatusStopped;
  c.step_cycles = 12345;
  c.errors = 2;
  std::uint8_t buf[pil::kMaxEncoded];
  const std::size_t n = pil::encode(c, buf);
  pil::Command d;
  ASSERT_EQ(pil::decode(buf, n - 1, d), pil::RxError::Ok);
  EXPECT_EQ(d.seq, 77u);
  EXPECT_EQ(d.duty[0], -4095);
  EXPECT_EQ(d.duty[1], 12);
  EXPECT_EQ(d.status, pil::kStatusStopped);
  EXPECT_EQ(d.step_cycles, 12345u);
  EXPECT_EQ(d.errors, 2);
  EXPECT_EQ(d.u[0], -23.5f);
  EXPECT_EQ(d.u[1], 1e-3f);
  // A command is not a measurement, nor a stop.
  pil::Measurement m;
  EXPECT_EQ(pil::decode(buf, n - 1, m), pil::RxError::Type);
  pil::Stop st;
  EXPECT_EQ(pil::decode(buf, n - 1, st), pil::RxError::Type);
  EXPECT_EQ(pil::frame_type(buf, n - 1), pil::kTypeCommand);
}

TEST(PilProtocol, StopRoundTripAndDutyRule) {
  pil::Stop s;
  s.seq = 4000;
  std::uint8_t buf[pil::kMaxEncoded];
  const std::size_t n = pil::encode(s, buf);
  EXPECT_EQ(pil::frame_type(buf, n - 1), pil::kTypeStop);
  pil::Stop back;
  ASSERT_EQ(pil::decode(buf, n - 1, back), pil::RxError::Ok);
  EXPECT_EQ(back.seq, 4000u);
  buf[2] = static_cast<std::uint8_t>(buf[2] ^ 4u);
  EXPECT_EQ(pil::frame_type(buf, n - 1), 0) << "a corrupted frame has no type";
  // Volts to duty: 24 V = 4095 counts, halves away from zero, clamped, NaN to 0.
  EXPECT_EQ(pil::duty_of(12.0f, 24.0, 4095), 2048);  // 2047.5 rounds up
  EXPECT_EQ(pil::duty_of(-12.0f, 24.0, 4095), -2048);
  EXPECT_EQ(pil::duty_of(30.0f, 24.0, 4095), 4095);
  EXPECT_EQ(pil::duty_of(-30.0f, 24.0, 4095), -4095);
  EXPECT_EQ(pil::duty_of(std::numeric_limits<float>::quiet_NaN(), 24.0, 4095), 0);
}

TEST(PilProtocol, EverySingleBitErrorIsDetected) {
  const auto f = frame_of(0x12345678u);
  for (std::size_t i = 0; i + 1 < f.size(); ++i) {
    for (int b = 0; b < 8; ++b) {
      auto g = f;
      g[i] = static_cast<std::uint8_t>(g[i] ^ (1u << b));
      pil::Measurement m;
      EXPECT_NE(pil::decode(g.data(), g.size() - 1, m), pil::RxError::Ok) << "byte " << i << " bit " << b;
    }
  }
}

TEST(PilProtocol, WrongVersionIsRefused) {
  std::uint8_t raw[pil::kMeasurementBytes] = {1, pil::kTypeMeasurement};  // version 1: the old layout
  const std::uint16_t crc = pil::crc16(raw, pil::kMeasurementBytes - 2);
  raw[pil::kMeasurementBytes - 2] = static_cast<std::uint8_t>(crc);
  raw[pil::kMeasurementBytes - 1] = static_cast<std::uint8_t>(crc >> 8);
  std::uint8_t enc[pil::kMaxEncoded];
  const std::size_t n = pil::cobs_encode(raw, sizeof raw, enc);
  pil::Measurement m;
  EXPECT_EQ(pil::decode(enc, n - 1, m), pil::RxError::Version);
}

TEST(PilProtocol, SequenceGapsAndReordering) {
  pil::SequenceCheck s;
  EXPECT_EQ(s.check(10), pil::RxError::Ok);
  EXPECT_EQ(s.check(11), pil::RxError::Ok);
  EXPECT_EQ(s.check(13), pil::RxError::Gap);         // 12 lost
  EXPECT_EQ(s.check(12), pil::RxError::OutOfOrder);  // late arrival of 12
  EXPECT_EQ(s.check(13), pil::RxError::OutOfOrder);  // repeat
  EXPECT_EQ(s.check(14), pil::RxError::Ok);
  pil::SequenceCheck w;  // wrap of the 32-bit counter
  EXPECT_EQ(w.check(0xFFFFFFFFu), pil::RxError::Ok);
  EXPECT_EQ(w.check(0), pil::RxError::Ok);
}

// A proxy between sender and receiver, in blocks of 10 frames, does one thing to frame 5 of each
// block, in turn: drops it, flips a byte of it, or swaps it with frame 6 (so no two events touch). The receiver must see each: a dropped frame as a gap at the next one; a corrupted one
// as a framing/CRC error plus a gap; a swap as a gap and an out-of-order frame.
TEST(PilProtocol, ProxyFaultsAreEachDetected) {
  constexpr std::uint32_t kFrames = 2000;
  std::vector<std::uint8_t> stream;
  std::uint32_t drops = 0, corrupts = 0, swaps = 0;
  for (std::uint32_t k = 0; k < kFrames; ++k) {
    auto f = frame_of(k);
    const std::uint32_t event = (k % 10 == 5) ? (k / 10) % 3 : 3;
    if (event == 0) {
      ++drops;
      continue;
    }
    if (event == 1) {
      f[f.size() / 2] = static_cast<std::uint8_t>(f[f.size() / 2] ^ 0x5A);
      ++corrupts;
    }
    if (event == 2) {
      auto g = frame_of(k + 1);
      stream.insert(stream.end(), g.begin(), g.end());
      stream.insert(stream.end(), f.begin(), f.end());
      ++swaps;
      ++k;
      continue;
    }
    stream.insert(stream.end(), f.begin(), f.end());
  }
  // Some line noise between frames: a burst without a delimiter longer than any frame.
  std::vector<std::uint8_t> noise(60, 0xAA);
  stream.insert(stream.begin() + static_cast<std::ptrdiff_t>(stream.size() / 2), noise.begin(), noise.end());
  Receiver r;
  r.feed(stream);
  ASSERT_GT(drops, 60u);
  ASSERT_GT(corrupts, 60u);
  ASSERT_GT(swaps, 60u);
  EXPECT_EQ(r.stats.crc + r.stats.framing, corrupts + 1) << "each corrupted frame, plus the noise burst";
  EXPECT_EQ(r.stats.out_of_order, swaps);
  // The noise lands inside a frame (merging it into a framing error) or between two; either way
  // one frame may be lost to it, seen as one more gap.
  EXPECT_GE(r.stats.gap, drops + corrupts + swaps);
  EXPECT_LE(r.stats.gap, drops + corrupts + swaps + 1);
  for (const auto& m : r.accepted) {
    EXPECT_EQ(m.time_us, m.seq * 1000u);
    EXPECT_EQ(m.q[1], -static_cast<float>(m.seq));
  }
}
