#pragma once
// STM32F407 register addresses used by this board. RM0090 Rev 19 (STM32F405/415, F407/417,
// F427/437, F429/439 reference manual); section named per group.
#include <cstdint>

#include "firmware/board/stm32-common/bxcan_timing.hpp"

namespace fopid::board::f407 {

// 7.3.24 RCC register map, base 0x4002 3800 (table 1 "register boundary addresses")
inline constexpr std::uintptr_t kRcc = 0x40023800;
inline constexpr std::uintptr_t kRccCr = kRcc + 0x00;       // 7.3.1
inline constexpr std::uintptr_t kRccPllcfgr = kRcc + 0x04;  // 7.3.2
inline constexpr std::uintptr_t kRccCfgr = kRcc + 0x08;     // 7.3.3
inline constexpr std::uintptr_t kRccAhb1enr = kRcc + 0x30;  // 7.3.10
inline constexpr std::uintptr_t kRccApb1enr = kRcc + 0x40;  // 7.3.13
inline constexpr std::uintptr_t kRccCsr = kRcc + 0x74;      // 7.3.21
inline constexpr std::uint32_t kPllcfgrSrcHse = 1u << 22;
inline constexpr std::uint32_t kCfgrPpre1Div4 = 5u << 10;
inline constexpr std::uint32_t kCfgrPpre2Div2 = 4u << 13;
inline constexpr std::uint32_t kAhb1enrGpioB = 1u << 1;
inline constexpr std::uint32_t kApb1enrTim2 = 1u << 0;
inline constexpr std::uint32_t kApb1enrCan1 = 1u << 25;
inline constexpr std::uint32_t kApb1enrPwr = 1u << 28;

// 5.4.1 PWR power control register: VOS scale 1 is required above 144 MHz.
inline constexpr std::uintptr_t kPwrCr = 0x40007000;
inline constexpr std::uint32_t kPwrCrVos = 1u << 14;

// 3.9 Flash interface registers: ACR (3.9.1)
inline constexpr std::uintptr_t kFlashAcr = 0x40023C00;
inline constexpr std::uint32_t kAcrLatency5 = 5u;  // table 10: 5 WS for 150..168 MHz at 2.7..3.6 V
inline constexpr std::uint32_t kAcrPrften = 1u << 8;
inline constexpr std::uint32_t kAcrIcen = 1u << 9;
inline constexpr std::uint32_t kAcrDcen = 1u << 10;

// 8.4 GPIO registers, GPIOB base 0x4002 0400
inline constexpr std::uintptr_t kGpioB = 0x40020400;
inline constexpr std::uintptr_t kGpioModer = 0x00;   // 8.4.1
inline constexpr std::uintptr_t kGpioOspeedr = 0x08; // 8.4.3
inline constexpr std::uintptr_t kGpioPupdr = 0x0C;   // 8.4.4
inline constexpr std::uintptr_t kGpioBsrr = 0x18;    // 8.4.7
inline constexpr std::uintptr_t kGpioAfrh = 0x24;    // 8.4.10

// 12.2 table 61 (vector table for STM32F405xx/07xx and STM32F415xx/17xx): interrupt count; the
// positions used are those of the F1 as well (stm32-common/vector_table.hpp).
inline constexpr unsigned kIrqCount = 82;

// Clock tree (7.2): HSE 8 MHz crystal, PLL M = 8 -> 1 MHz VCO input, N = 336 -> 336 MHz VCO,
// P = 2 -> 168 MHz SYSCLK, Q = 7 -> 48 MHz for USB/SDIO/RNG. AHB /1, APB1 /4 = 42 MHz (max 42),
// APB2 /2 = 84 MHz (max 84). TIM2 on APB1 with prescaler != 1 runs at 2 x APB1 = 84 MHz.
inline constexpr std::uint32_t kHseHz = 8000000;
inline constexpr std::uint32_t kPllM = 8;
inline constexpr std::uint32_t kPllN = 336;
inline constexpr std::uint32_t kPllP = 2;
inline constexpr std::uint32_t kPllQ = 7;
inline constexpr std::uint32_t kSysclkHz = kHseHz / kPllM * kPllN / kPllP;
inline constexpr std::uint32_t kApb1Hz = kSysclkHz / 4;
inline constexpr std::uint32_t kTim2Hz = 2 * kApb1Hz;
static_assert(kSysclkHz == 168000000u, "SYSCLK must be 168 MHz");
static_assert(kHseHz / kPllM * kPllN / kPllQ == 48000000u, "PLL48CK must be 48 MHz");
static_assert(kApb1Hz == 42000000u, "APB1 must be 42 MHz");

// CAN1 at 500 kbit/s from APB1 (stm32-common/bxcan_timing.hpp); a clock tree that cannot give
// it exactly fails here.
inline constexpr bxcan::BitTiming kCan500k = bxcan::compute_bit_timing(kApb1Hz, 500000);
static_assert(kCan500k.valid && kCan500k.brp == 6 && kCan500k.quanta() == 14, "42 MHz / (6 x 14 tq) = 500 kbit/s");

}  // namespace fopid::board::f407
