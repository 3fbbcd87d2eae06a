// Clock tree of the STM32F103 to 72 MHz from the 8 MHz HSE crystal (RM0008 section 7.2), and the
// chip traits that follow from it.
#include "firmware/board/cortex-m/mmio.hpp"
#include "firmware/board/stm32-common/chip.hpp"
#include "firmware/board/stm32-common/rcc.hpp"
#include "firmware/board/stm32f103/registers.hpp"

namespace fopid::board {

bool chip::start_clock_tree() {
  using namespace f103;
  constexpr std::uint32_t kPollBudget = 1000000;
  if (!rcc::start_hse(kRccCr, kPollBudget)) return false;
  reg32(kFlashAcr) = kAcrLatency2 | kAcrPrftbe;  // before the faster clock
  reg32(kRccCfgr) = kCfgrPpre1Div2 | kCfgrPllSrcHse | kCfgrPllMul9;
  if (!rcc::start_pll(kRccCr, kPollBudget)) return false;
  return rcc::switch_sysclk_to_pll(kRccCfgr, kPollBudget);
}

const chip::Traits chip::kTraits{f103::kRccCsr, f103::kTim2Hz, f103::kCan500k};

}  // namespace fopid::board
