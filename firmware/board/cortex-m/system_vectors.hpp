#pragma once
// The 15 system exception entries of a vector table (ARMv7-M ARM B1.5.3), the same on every
// board here: reset and the four fault handlers, Default_Handler for NMI, SVCall, DebugMonitor,
// PendSV and SysTick (none is used; SysTick only counts), null in the reserved slots.
#include "firmware/board/cortex-m/startup.hpp"

namespace fopid::board {

using Vector = void (*)();

constexpr void fill_system_vectors(Vector (&system)[15]) {
  for (auto& v : system) v = nullptr;  // reserved: exception numbers 7..10 and 13
  system[0] = Reset_Handler;
  system[1] = Default_Handler;  // NMI
  system[2] = HardFault_Handler;
  system[3] = MemManage_Handler;
  system[4] = BusFault_Handler;
  system[5] = UsageFault_Handler;
  system[10] = Default_Handler;  // SVCall
  system[11] = Default_Handler;  // DebugMonitor
  system[13] = Default_Handler;  // PendSV
  system[14] = Default_Handler;  // SysTick
}

}  // namespace fopid::board
