// STM32F103 vector table: 16 system exceptions + 43 interrupts (RM0008 section 10.1.2, table 63).
#include "firmware/board/stm32-common/vector_table.hpp"
#include "firmware/board/stm32f103/registers.hpp"

__attribute__((section(".isr_vector"), used)) const fopid::board::stm32::VectorTable<fopid::board::f103::kIrqCount>
    g_vector_table = fopid::board::stm32::make_vector_table<fopid::board::f103::kIrqCount>();
