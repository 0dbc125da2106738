// SAM3X8E clock start-up, before RAM initialisation: watchdog off, 4 flash wait states,
// 12 MHz crystal -> PLLA x14 = 168 MHz -> MCK = PLLA / 2 = 84 MHz.
#include "sam3x8e.hpp"

using namespace snarc::fw::sam3x;

extern "C" void target_early_init() {
  // The watchdog is on after reset; the firmware does not service it.
  wdt_mr() = kWdtDisable;
  // 4 wait states for 84 MHz (FWS field, bits 8..11), both flash banks.
  eefc_fmr(kEefc0) = 4u << 8;
  eefc_fmr(kEefc1) = 4u << 8;
  // Main crystal oscillator on (KEY 0x37, start-up time 8 x 8 slow clocks), then selected.
  constexpr std::uint32_t kKey = 0x37u << 16;
  ckgr_mor() = kKey | (8u << 8) | (1u << 3) | (1u << 0);  // MOSCXTST, MOSCRCEN, MOSCXTEN
  while ((pmc_sr() & kSrMoscxts) == 0u) {
  }
  ckgr_mor() = kKey | (8u << 8) | (1u << 3) | (1u << 0) | (1u << 24);  // MOSCSEL
  while ((pmc_sr() & kSrMoscsels) == 0u) {
  }
  // PLLA = 12 MHz x (13 + 1) / 1 = 168 MHz.
  ckgr_pllar() = (1u << 29) | (13u << 16) | (0x3Fu << 8) | 1u;
  while ((pmc_sr() & kSrLocka) == 0u) {
  }
  // MCK: first the prescaler (/2) on the main clock, then switch to PLLA.
  pmc_mckr() = (pmc_mckr() & ~(7u << 4)) | (1u << 4);
  while ((pmc_sr() & kSrMckrdy) == 0u) {
  }
  pmc_mckr() = (pmc_mckr() & ~3u) | 2u;
  while ((pmc_sr() & kSrMckrdy) == 0u) {
  }
}
