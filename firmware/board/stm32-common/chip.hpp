#pragma once
// What each STM32 chip folder (stm32f407, stm32f103) gives the shared board program
// (board_runtime.cpp): the parts that differ between the F4 and F1 lines. Two hooks (the clock
// tree; the pin multiplexing and bus clocks) and one table of traits (addresses and clocks that
// follow from the tree). Start-up order, NVIC, interrupts and the safe state are shared.
#include <cstdint>

#include "firmware/board/stm32-common/bxcan_timing.hpp"

namespace fopid::board::chip {

struct Traits {
  std::uintptr_t rcc_csr;     // RCC_CSR, whose reset flags tell a watchdog reset (rcc.hpp)
  std::uint32_t tim2_hz;      // TIM2's kernel clock (twice APB1, the APB1 prescaler being above 1)
  bxcan::BitTiming can_500k;  // CAN1 at 500 kbit/s from APB1 (each chip checks it at compile time)
};
extern const Traits kTraits;

// HSE crystal -> PLL -> SYSCLK with the chip's bus prescalers and flash wait states. False when
// the crystal or the PLL does not come up (the board then refuses to run the loop).
bool start_clock_tree();
// CAN1 RX/TX pins to the bxCAN cell, the field-enable output driven low, and the bus clocks of
// TIM2 and CAN1 switched on.
void connect_peripherals();

}  // namespace fopid::board::chip
