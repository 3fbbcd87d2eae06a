#pragma once
// STM32F103 (medium density) register addresses used by this board. RM0008 Rev 21 (STM32F101xx,
// F102xx, F103xx, F105xx and F107xx reference manual); section named per group.
#include <cstdint>

#include "firmware/board/stm32-common/bxcan_timing.hpp"

namespace fopid::board::f103 {

// 7.3.11 RCC register map, base 0x4002 1000 (table 3 "register boundary addresses")
inline constexpr std::uintptr_t kRcc = 0x40021000;
inline constexpr std::uintptr_t kRccCr = kRcc + 0x00;       // 7.3.1
inline constexpr std::uintptr_t kRccCfgr = kRcc + 0x04;     // 7.3.2
inline constexpr std::uintptr_t kRccApb2enr = kRcc + 0x18;  // 7.3.7
inline constexpr std::uintptr_t kRccApb1enr = kRcc + 0x1C;  // 7.3.8
inline constexpr std::uintptr_t kRccCsr = kRcc + 0x24;      // 7.3.10
inline constexpr std::uint32_t kCfgrPpre1Div2 = 4u << 8;
inline constexpr std::uint32_t kCfgrPllSrcHse = 1u << 16;
inline constexpr std::uint32_t kCfgrPllMul9 = 7u << 18;  // PLLMUL 0111 = x9
inline constexpr std::uint32_t kApb2enrAfio = 1u << 0;
inline constexpr std::uint32_t kApb2enrGpioA = 1u << 2;
inline constexpr std::uint32_t kApb2enrGpioB = 1u << 3;
inline constexpr std::uint32_t kApb1enrTim2 = 1u << 0;
inline constexpr std::uint32_t kApb1enrCan1 = 1u << 25;

// 3.3.3 Embedded flash memory: FLASH_ACR (PM0075 section 3.1), 2 wait states for 48..72 MHz.
inline constexpr std::uintptr_t kFlashAcr = 0x40022000;
inline constexpr std::uint32_t kAcrLatency2 = 2u;
inline constexpr std::uint32_t kAcrPrftbe = 1u << 4;

// 9.2 GPIO registers: GPIOA 0x4001 0800, GPIOB 0x4001 0C00
inline constexpr std::uintptr_t kGpioA = 0x40010800;
inline constexpr std::uintptr_t kGpioB = 0x40010C00;
inline constexpr std::uintptr_t kGpioCrl = 0x00;   // 9.2.1
inline constexpr std::uintptr_t kGpioCrh = 0x04;   // 9.2.2
inline constexpr std::uintptr_t kGpioOdr = 0x0C;   // 9.2.4
inline constexpr std::uintptr_t kGpioBsrr = 0x10;  // 9.2.5

// 10.1.2 table 63 (vector table for other STM32F10xxx devices): interrupt count; the positions
// used are those of the F4 as well (stm32-common/vector_table.hpp).
inline constexpr unsigned kIrqCount = 43;

// Clock tree (7.2): HSE 8 MHz x PLL 9 = 72 MHz SYSCLK, AHB /1, APB1 /2 = 36 MHz (max 36),
// APB2 /1 = 72 MHz. TIM2 on APB1 with prescaler != 1 runs at 2 x APB1 = 72 MHz.
inline constexpr std::uint32_t kHseHz = 8000000;
inline constexpr std::uint32_t kSysclkHz = kHseHz * 9;
inline constexpr std::uint32_t kApb1Hz = kSysclkHz / 2;
inline constexpr std::uint32_t kTim2Hz = 2 * kApb1Hz;
static_assert(kSysclkHz == 72000000u, "SYSCLK must be 72 MHz");
static_assert(kApb1Hz == 36000000u, "APB1 must be 36 MHz");

// CAN1 at 500 kbit/s from APB1 (stm32-common/bxcan_timing.hpp); a clock tree that cannot give
// it exactly fails here.
inline constexpr bxcan::BitTiming kCan500k = bxcan::compute_bit_timing(kApb1Hz, 500000);
static_assert(kCan500k.valid && kCan500k.brp == 9 && kCan500k.quanta() == 8, "36 MHz / (9 x 8 tq) = 500 kbit/s");

}  // namespace fopid::board::f103
