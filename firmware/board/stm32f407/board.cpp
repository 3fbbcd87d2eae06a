// STM32F407 part of the STM32 board (stm32-common/chip.hpp): pins, bus clocks and the
// field-enable line. The program itself is stm32-common/board_runtime.cpp.
#include <cstdint>

#include "firmware/board/cortex-m/mmio.hpp"
#include "firmware/board/stm32-common/board_hooks.hpp"
#include "firmware/board/stm32-common/chip.hpp"
#include "firmware/board/stm32f407/registers.hpp"

namespace fopid::board {

namespace {
using namespace f407;

// PB8 = CAN1_RX, PB9 = CAN1_TX (AF9, datasheet DS8626 table 9); PB0 = field enable output.
constexpr unsigned kPinCanRx = 8;
constexpr unsigned kPinCanTx = 9;
constexpr std::uint32_t kAfCan1 = 9;
constexpr unsigned kPinFieldEnable = 0;
}  // namespace

void chip::connect_peripherals() {
  set_bits(kRccAhb1enr, kAhb1enrGpioB);
  data_sync_barrier();
  const std::uintptr_t gpio = kGpioB;
  // MODER: 10 = alternate function for the CAN pins, 01 = output for field enable.
  write_field(gpio + kGpioModer, (3u << (2 * kPinCanRx)) | (3u << (2 * kPinCanTx)) | (3u << (2 * kPinFieldEnable)),
              (2u << (2 * kPinCanRx)) | (2u << (2 * kPinCanTx)) | (1u << (2 * kPinFieldEnable)));
  write_field(gpio + kGpioAfrh, (0xFu << (4 * (kPinCanRx - 8))) | (0xFu << (4 * (kPinCanTx - 8))),
              (kAfCan1 << (4 * (kPinCanRx - 8))) | (kAfCan1 << (4 * (kPinCanTx - 8))));
  write_field(gpio + kGpioOspeedr, 3u << (2 * kPinCanTx), 2u << (2 * kPinCanTx));  // fast
  write_field(gpio + kGpioPupdr, 3u << (2 * kPinCanRx), 1u << (2 * kPinCanRx));    // pull-up: recessive
  reg32(gpio + kGpioBsrr) = 1u << (16 + kPinFieldEnable);                         // low until RUN allowed
  set_bits(kRccApb1enr, kApb1enrTim2 | kApb1enrCan1);
  data_sync_barrier();
}

void field_enable(bool on) { reg32(kGpioB + kGpioBsrr) = on ? (1u << kPinFieldEnable) : (1u << (16 + kPinFieldEnable)); }

}  // namespace fopid::board
