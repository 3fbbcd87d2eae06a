#pragma once
// Interrupt layout of the STM32 boards. The F1 and F4 lines place CAN1 and TIM2 at the same
// positions (RM0008 section 10.1.2 table 63, where position 20 is shared with USB_LP; RM0090
// section 12.2 table 61); only the number of interrupts differs, so each chip instantiates the
// one table below with its own count.
#include <cstdint>

#include "firmware/board/cortex-m/startup.hpp"
#include "firmware/board/cortex-m/system_vectors.hpp"

extern "C" {
// Defined by the STM32 board runtime (board_runtime.cpp).
void TIM2_IRQHandler();
void CAN1_RX0_IRQHandler();
void CAN1_SCE_IRQHandler();
}

namespace fopid::board::stm32 {

inline constexpr unsigned kIrqCan1Rx0 = 20;
inline constexpr unsigned kIrqCan1Sce = 22;
inline constexpr unsigned kIrqTim2 = 28;

using fopid::board::Vector;

// The layout the core reads at reset (ARMv7-M ARM B1.5.3): initial SP, 15 system exceptions,
// then the external interrupts.
template <unsigned kIrqCount>
struct VectorTable {
  std::uint32_t* initial_sp;
  Vector system[15];
  Vector external[kIrqCount];
};

// Every interrupt the boards do not use goes to Default_Handler (treated as a fault).
template <unsigned kIrqCount>
constexpr VectorTable<kIrqCount> make_vector_table() {
  static_assert(kIrqCount > kIrqTim2, "the chip must have the TIM2 interrupt");
  VectorTable<kIrqCount> t{&_estack, {}, {}};
  fopid::board::fill_system_vectors(t.system);
  for (auto& v : t.external) v = Default_Handler;
  t.external[kIrqCan1Rx0] = CAN1_RX0_IRQHandler;
  t.external[kIrqCan1Sce] = CAN1_SCE_IRQHandler;
  t.external[kIrqTim2] = TIM2_IRQHandler;
  return t;
}

}  // namespace fopid::board::stm32
