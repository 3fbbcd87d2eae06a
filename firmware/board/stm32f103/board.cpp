// STM32F103 part of the STM32 board (stm32-common/chip.hpp): pins, bus clocks and the
// field-enable line. The program itself is stm32-common/board_runtime.cpp.
#include <cstdint>

#include "firmware/board/cortex-m/mmio.hpp"
#include "firmware/board/stm32-common/board_hooks.hpp"
#include "firmware/board/stm32-common/chip.hpp"
#include "firmware/board/stm32f103/registers.hpp"

namespace fopid::board {

namespace {
using namespace f103;

// PA11 = CAN_RX, PA12 = CAN_TX (no remap, RM0008 9.3.3 table 28); PB0 = field enable output.
constexpr unsigned kPinCanRx = 11;
constexpr unsigned kPinCanTx = 12;
constexpr unsigned kPinFieldEnable = 0;
}  // namespace

void chip::connect_peripherals() {
  set_bits(kRccApb2enr, kApb2enrAfio | kApb2enrGpioA | kApb2enrGpioB);
  data_sync_barrier();
  // CRH nibble per pin 8..15 (MODE[1:0], CNF[1:0]): CAN_RX input pull-up (CNF 10, MODE 00, ODR 1),
  // CAN_TX alternate push-pull 50 MHz (CNF 10, MODE 11).
  write_field(kGpioA + kGpioCrh, (0xFu << (4 * (kPinCanRx - 8))) | (0xFu << (4 * (kPinCanTx - 8))),
              (0x8u << (4 * (kPinCanRx - 8))) | (0xBu << (4 * (kPinCanTx - 8))));
  set_bits(kGpioA + kGpioOdr, 1u << kPinCanRx);
  // PB0: general push-pull output 2 MHz (CNF 00, MODE 10), low until RUN is allowed.
  reg32(kGpioB + kGpioBsrr) = 1u << (16 + kPinFieldEnable);
  write_field(kGpioB + kGpioCrl, 0xFu << (4 * kPinFieldEnable), 0x2u << (4 * kPinFieldEnable));
  set_bits(kRccApb1enr, kApb1enrTim2 | kApb1enrCan1);
  data_sync_barrier();
}

void field_enable(bool on) { reg32(kGpioB + kGpioBsrr) = on ? (1u << kPinFieldEnable) : (1u << (16 + kPinFieldEnable)); }

}  // namespace fopid::board
