// STM32F407 vector table: 16 system exceptions + 82 interrupts (RM0090 section 12.2, table 61).
#include "firmware/board/stm32-common/vector_table.hpp"
#include "firmware/board/stm32f407/registers.hpp"

__attribute__((section(".isr_vector"), used)) const fopid::board::stm32::VectorTable<fopid::board::f407::kIrqCount>
    g_vector_table = fopid::board::stm32::make_vector_table<fopid::board::f407::kIrqCount>();
