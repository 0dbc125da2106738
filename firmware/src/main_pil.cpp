// Processor-in-the-loop image: the controller (fast variant, N = 2, ell = SNARC_FW_ELL, the
// scenario's parameters from generated/fw_scenario.hpp) runs on the MCU; the plant runs on the
// host (`snarc pil`). Each sample the host sends the measured angles and the reference over the
// serial line; the MCU steps the controller once and answers with u, the duty and the step's
// cost (pil_session.hpp, include/snarc/pil/protocol.hpp). A stop frame ends the run: the image
// prints its counts (QEMU: semihosting) and exits 0.
#include "control_loop.hpp"  // CountStats, the controller type and parameters
#include "hw_config.hpp"
#include "instr_count.hpp"
#include "line.hpp"
#include "pil_session.hpp"
#include "pil_uart.hpp"
#include "platform.hpp"

#ifndef SNARC_FW_ELL
#define SNARC_FW_ELL 32
#endif

namespace {

using namespace snarc::fw;

FwController<SNARC_FW_ELL> g_ctrl{};

// The step's cost: instructions under QEMU -icount, DWT cycles on the Due (instr_count.hpp).
struct StepTimer {
  template <class F>
  std::uint32_t operator()(F& f) const {
    return icount::measure_instructions(f);
  }
};

constexpr std::uint16_t kCostStatus = SNARC_FW_QEMU ? snarc::pil::kStatusCostInstructions : 0;

}  // namespace

extern "C" int app_main() {
  const bool console = SNARC_FW_QEMU != 0;  // the Due's console is the PIL line itself: silent
  if (console)
    Line{}.str("snarc-fw pil: ").str(SNARC_FW_FAST ? "fast" : "exact").str(" ell=").num(SNARC_FW_ELL)
        .str(" scenario ").str(scenario::kName).str(" ").str(scenario::kController).emit();
  icount::start_free_running();
  icount::calibrate();
  {
    snarc::core::ControllerParams<Scalar, kN, SNARC_FW_ELL> params{};
    if (const auto s = make_params<SNARC_FW_ELL>(Figure8{}, params); !snarc::core::ok(s) || !snarc::core::ok(g_ctrl.configure(params))) {
      if (console) Line{}.str("snarc-fw pil: controller configuration failed").emit();
      return 2;
    }
  }
  static_assert(PilSession<FwController<SNARC_FW_ELL>, StepTimer>::kTs == static_cast<float>(hw::kSamplePeriod));
  static PilSession<FwController<SNARC_FW_ELL>, StepTimer> session(g_ctrl, StepTimer{}, hw::kSupplyVolts,
                                                                   board::kDutyMax, kCostStatus);
  pil_uart::init();
  snarc::pil::FrameReader reader;
  snarc::pil::RxStats framing;  // frames too long for the reader (noise without a delimiter)
  std::uint8_t out[snarc::pil::kMaxEncoded];
  CountStats cost;
  while (!session.finished()) {
    std::uint8_t b = 0;
#if !SNARC_FW_QEMU
    // The Due's watchdog runs from reset (about 16 s); this image never starts the sample loop
    // (the plant is on the host, no PWM is driven), so the polling loop feeds it.
    board::safe_idle();
#endif
    if (!pil_uart::read(b)) continue;
    if (!reader.push(b, framing)) continue;
    const std::uint32_t ok_before = session.stats().ok;
    const std::size_t n = session.on_frame(reader.frame(), reader.size(), out);
    if (session.stats().ok != ok_before && !session.finished() && !session.stopped()) cost.add(session.last_cost());
    pil_uart::write(out, n);
  }
  if (console) {
    const auto& st = session.stats();
    Line{}.str("pil.frames_ok: ").num(st.ok).emit();
    Line{}.str("pil.bad_frames: ").num(session.bad_frames()).str(" framing ").num(st.framing + framing.framing)
        .str(" crc ").num(st.crc).str(" version ").num(st.version).str(" type ").num(st.type).str(" gap ")
        .num(st.gap).str(" out_of_order ").num(st.out_of_order).emit();
    Line{}.str("pil.resent: ").num(session.resent()).emit();
    Line{}.str("pil.rejected: ").num(session.rejected()).emit();
    Line{}.str("pil.stopped_by_errors: ").num(session.bad_frames() >= snarc::pil::kStopAfterBadFrames ? 1 : 0).emit();
    Line{}.str("pil.step_").str(SNARC_FW_QEMU ? "instructions" : "cycles").str(": mean ").fixed(cost.mean(), 1)
        .str(" max ").num(cost.max).str(" samples ").num(cost.n).emit();
    Line{}.str("snarc-fw pil: done").emit();
  }
  return 0;
}
