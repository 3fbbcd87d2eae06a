#pragma once
// The steps of the STM32 clock start-up that the F1 and F4 lines share. The RCC sits at another
// address and its registers at other offsets on each line, but the bits used here are in the same
// places: CR HSEON/HSERDY/PLLON/PLLRDY (RM0008 7.3.1, RM0090 7.3.1), CFGR SW/SWS (RM0008 7.3.2,
// RM0090 7.3.3), CSR RMVF/IWDGRSTF (RM0008 7.3.10, RM0090 7.3.21). Each chip passes its addresses.
#include <cstdint>

#include "firmware/board/cortex-m/mmio.hpp"

namespace fopid::board::rcc {

inline constexpr std::uint32_t kCrHseOn = 1u << 16;
inline constexpr std::uint32_t kCrHseRdy = 1u << 17;
inline constexpr std::uint32_t kCrPllOn = 1u << 24;
inline constexpr std::uint32_t kCrPllRdy = 1u << 25;
inline constexpr std::uint32_t kCfgrSwMask = 3u << 0;
inline constexpr std::uint32_t kCfgrSwPll = 2u << 0;
inline constexpr std::uint32_t kCfgrSwsMask = 3u << 2;
inline constexpr std::uint32_t kCfgrSwsPll = 2u << 2;
inline constexpr std::uint32_t kCsrRmvf = 1u << 24;
inline constexpr std::uint32_t kCsrIwdgRstf = 1u << 29;

// Reads address until every bit of mask is set; false after poll_budget reads (a crystal or PLL
// that never becomes ready must not hang the boot: the board reports it instead).
inline bool wait_set(std::uintptr_t address, std::uint32_t mask, std::uint32_t poll_budget) {
  for (std::uint32_t i = 0; i < poll_budget; ++i) {
    if ((reg32(address) & mask) == mask) return true;
  }
  return false;
}

inline bool start_hse(std::uintptr_t cr, std::uint32_t poll_budget) {
  set_bits(cr, kCrHseOn);
  return wait_set(cr, kCrHseRdy, poll_budget);
}

// The PLL must already be configured (source, factors) while it is still off.
inline bool start_pll(std::uintptr_t cr, std::uint32_t poll_budget) {
  set_bits(cr, kCrPllOn);
  return wait_set(cr, kCrPllRdy, poll_budget);
}

// SYSCLK from the PLL; true once SWS shows the switch. Flash wait states and bus prescalers must
// already suit the faster clock.
inline bool switch_sysclk_to_pll(std::uintptr_t cfgr, std::uint32_t poll_budget) {
  write_field(cfgr, kCfgrSwMask, kCfgrSwPll);
  for (std::uint32_t i = 0; i < poll_budget; ++i) {
    if ((reg32(cfgr) & kCfgrSwsMask) == kCfgrSwsPll) return true;
  }
  return false;
}

// Whether the last reset came from the independent watchdog; clears the reset flags so that the
// next boot sees only its own cause.
inline bool take_watchdog_reset_flag(std::uintptr_t csr) {
  const bool iwdg = (reg32(csr) & kCsrIwdgRstf) != 0;
  set_bits(csr, kCsrRmvf);
  return iwdg;
}

}  // namespace fopid::board::rcc
