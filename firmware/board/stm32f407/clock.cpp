// Clock tree of the STM32F407 to 168 MHz from the 8 MHz HSE crystal (RM0090 section 7.2), and the
// chip traits that follow from it.
#include "firmware/board/cortex-m/mmio.hpp"
#include "firmware/board/stm32-common/chip.hpp"
#include "firmware/board/stm32-common/rcc.hpp"
#include "firmware/board/stm32f407/registers.hpp"

namespace fopid::board {

bool chip::start_clock_tree() {
  using namespace f407;
  constexpr std::uint32_t kPollBudget = 2000000;  // HSE start-up is specified below 2 ms
  if (!rcc::start_hse(kRccCr, kPollBudget)) return false;  // no crystal: stay on HSI, report

  set_bits(kRccApb1enr, kApb1enrPwr);
  set_bits(kPwrCr, kPwrCrVos);

  // Wait states before the faster clock (RM0090 3.5.1: raise latency first).
  reg32(kFlashAcr) = kAcrLatency5 | kAcrPrften | kAcrIcen | kAcrDcen;
  if ((reg32(kFlashAcr) & 7u) != kAcrLatency5) return false;

  reg32(kRccCfgr) = kCfgrPpre1Div4 | kCfgrPpre2Div2;  // AHB /1, still on HSI
  // PLLP field encodes P = 2, 4, 6, 8 as 0..3.
  reg32(kRccPllcfgr) = kPllM | (kPllN << 6) | (((kPllP / 2) - 1) << 16) | kPllcfgrSrcHse | (kPllQ << 24);
  if (!rcc::start_pll(kRccCr, kPollBudget)) return false;
  return rcc::switch_sysclk_to_pll(kRccCfgr, kPollBudget);
}

const chip::Traits chip::kTraits{f407::kRccCsr, f407::kTim2Hz, f407::kCan500k};

}  // namespace fopid::board
