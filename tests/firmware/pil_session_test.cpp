// The MCU side of the PIL protocol (firmware/src/pil_session.hpp) on the host, with a stand-in
// controller: the answer to each frame, retransmissions, refusal of bad frames, the stop after
// the 3rd and the stop frame.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "pil_session.hpp"

namespace pil = snarc::pil;
namespace core = snarc::core;

namespace {

// u_i = 10 q_i + t; counts its steps and resets.
struct FakeController {
  int steps = 0, resets = 0;
  void reset(const core::Vec<float, 2>&) { ++resets; }
  core::Status step(float t, float, const core::Vec<float, 2>& q, const core::Vec<float, 2>&, const core::Vec<float, 2>&,
                    const core::Vec<float, 2>&, core::Vec<float, 2>& u) {
    ++steps;
    for (std::size_t i = 0; i < 2; ++i) u[i] = 10.0f * q[i] + t;
    return core::Status::Ok;
  }
};
struct FixedCost {
  template <class F>
  std::uint32_t operator()(F& f) const {
    f();
    return 1234;
  }
};
using Session = snarc::fw::PilSession<FakeController, FixedCost>;

std::vector<std::uint8_t> measurement(std::uint32_t seq, float q0) {
  pil::Measurement m;
  m.seq = seq;
  m.time_us = seq * 1000u;
  m.q[0] = q0;
  std::uint8_t buf[pil::kMaxEncoded];
  const std::size_t n = pil::encode(m, buf);
  return {buf, buf + n - 1};  // without the delimiter, as the reader hands it over
}

pil::Command answer(Session& s, const std::vector<std::uint8_t>& f) {
  std::uint8_t out[pil::kMaxEncoded];
  const std::size_t n = s.on_frame(f.data(), f.size(), out);
  pil::Command c;
  EXPECT_EQ(pil::decode(out, n - 1, c), pil::RxError::Ok);
  return c;
}

}  // namespace

TEST(PilSession, StepsOncePerSampleAndResendsOnRepeat) {
  FakeController ctrl;
  Session s(ctrl, FixedCost{}, 24.0, 4095, pil::kStatusCostInstructions);
  pil::Command c = answer(s, measurement(0, 1.2f));
  EXPECT_EQ(c.seq, 0u);
  EXPECT_EQ(c.u[0], 12.0f);
  EXPECT_EQ(c.duty[0], 2048);
  EXPECT_EQ(c.step_cycles, 1234u);
  EXPECT_EQ(c.status, pil::kStatusCostInstructions);
  EXPECT_EQ(ctrl.resets, 1);
  c = answer(s, measurement(0, 9.0f));  // a retransmission: same answer, no second step
  EXPECT_EQ(c.u[0], 12.0f);
  EXPECT_EQ(ctrl.steps, 1);
  EXPECT_EQ(s.resent(), 1u);
  c = answer(s, measurement(1, 0.5f));
  EXPECT_EQ(c.seq, 1u);
  EXPECT_EQ(c.u[0], 5.001f);
  EXPECT_EQ(ctrl.steps, 2);
  EXPECT_EQ(ctrl.resets, 1);
}

TEST(PilSession, RefusesBadFramesAndStopsAtTheThird) {
  FakeController ctrl;
  Session s(ctrl, FixedCost{}, 24.0, 4095, 0);
  ASSERT_EQ(answer(s, measurement(0, 0.1f)).status, pil::kStatusOk);
  auto f = measurement(1, 0.2f);
  f[5] = static_cast<std::uint8_t>(f[5] ^ 0x10u);  // CRC error
  pil::Command c = answer(s, f);
  EXPECT_EQ(c.status, pil::kStatusBadFrame);
  EXPECT_EQ(c.seq, 1u) << "the number expected";
  EXPECT_EQ(c.errors, 1);
  c = answer(s, measurement(3, 0.2f));  // a gap: refused, not used
  EXPECT_EQ(c.status, pil::kStatusBadFrame);
  EXPECT_EQ(ctrl.steps, 1);
  EXPECT_EQ(s.stats().crc, 1u);
  EXPECT_EQ(s.stats().gap, 1u);
  c = answer(s, measurement(1, 0.2f));  // the right one is still accepted
  EXPECT_EQ(c.status, pil::kStatusOk);
  EXPECT_NE(c.duty[0], 0);
  c = answer(s, measurement(0, 0.2f));  // out of order: the 3rd bad frame
  EXPECT_EQ(c.status, pil::kStatusBadFrame | pil::kStatusStopped);
  EXPECT_EQ(c.duty[0], 0);
  EXPECT_TRUE(s.stopped());
  c = answer(s, measurement(2, 0.2f));  // stopped for good
  EXPECT_EQ(c.status, pil::kStatusStopped);
  EXPECT_EQ(c.duty[0], 0);
  EXPECT_EQ(c.u[0], 0.0f);
  EXPECT_EQ(ctrl.steps, 2);
  EXPECT_FALSE(s.finished());
}

TEST(PilSession, StopFrameEndsTheRun) {
  FakeController ctrl;
  Session s(ctrl, FixedCost{}, 24.0, 4095, 0);
  ASSERT_EQ(answer(s, measurement(0, 1.0f)).duty[0], 1706);  // 10 V
  pil::Stop st;
  st.seq = 1;
  std::uint8_t buf[pil::kMaxEncoded];
  const std::size_t n = pil::encode(st, buf);
  const pil::Command c = answer(s, {buf, buf + n - 1});
  EXPECT_EQ(c.status, pil::kStatusStopped);
  EXPECT_EQ(c.seq, 1u);
  EXPECT_EQ(c.duty[0], 0);
  EXPECT_TRUE(s.finished());
  EXPECT_EQ(s.duty()[0], 0);
}
