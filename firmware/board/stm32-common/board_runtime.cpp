// The STM32 board program, the same on both chips: bring-up order, interrupt priorities, the
// control-period and CAN interrupts, and the safe state. What differs per chip comes through
// chip.hpp; the application is attached through fopid_board_* hooks (board_hooks.hpp).
#include <cstdint>

#include "common/can/frame.hpp"
#include "firmware/board/cortex-m/core_regs.hpp"
#include "firmware/board/cortex-m/mmio.hpp"
#include "firmware/board/cortex-m/startup.hpp"
#include "firmware/board/stm32-common/board_hooks.hpp"
#include "firmware/board/stm32-common/bxcan.hpp"
#include "firmware/board/stm32-common/chip.hpp"
#include "firmware/board/stm32-common/control_timer.hpp"
#include "firmware/board/stm32-common/iwdg.hpp"
#include "firmware/board/stm32-common/rcc.hpp"
#include "firmware/board/stm32-common/vector_table.hpp"

namespace fopid::board {
namespace {
// bxCAN1 sits at 0x4000 6400 on both lines (RM0090 table 1, RM0008 table 3; on the F1 it
// shares its message SRAM with USB, which these boards leave off).
constexpr std::uintptr_t kCan1 = 0x40006400;

bxcan::Driver g_can(kCan1);
ControlTimer g_timer;
}  // namespace
}  // namespace fopid::board

using namespace fopid::board;

extern "C" {

[[noreturn]] void fopid_board_main() {
  enable_fault_exceptions();
  const bool watchdog_reset = rcc::take_watchdog_reset_flag(chip::kTraits.rcc_csr);
  const bool clocks_ok = chip::start_clock_tree();
  chip::connect_peripherals();

  const bxcan::FilterPlan filters = bxcan::plan_filters(kReceiveIds, kReceiveIdCount);
  const bool can_ok = clocks_ok && g_can.start(chip::kTraits.can_500k, filters);
  // Taken (and cleared) before a failed bring-up below writes a record of its own.
  const FaultRecord* const previous_fault = take_previous_fault();
  fopid_board_app_init(g_can, g_timer, BootReport{watchdog_reset, previous_fault, clocks_ok, can_ok});
  if (!clocks_ok) fail_bringup(FaultCause::clock_bringup);
  if (!can_ok) fail_bringup(FaultCause::can_bringup);

  iwdg::start();
  // CAN receive preempts the control step (group priority 0 < 1); errors are least urgent.
  core::nvic_set_priority(stm32::kIrqCan1Rx0, 0x00);
  core::nvic_set_priority(stm32::kIrqTim2, 0x40);
  core::nvic_set_priority(stm32::kIrqCan1Sce, 0x80);
  core::nvic_enable(stm32::kIrqCan1Rx0);
  core::nvic_enable(stm32::kIrqCan1Sce);
  g_timer.start(chip::kTraits.tim2_hz, kControlPeriodUs);
  core::nvic_enable(stm32::kIrqTim2);
  for (;;) wait_for_interrupt();
}

void TIM2_IRQHandler() {
  const bool overran = g_timer.acknowledge_period();
  fopid_board_control_period(g_timer.now_us(), overran);
  g_timer.check_overrun();
}

void CAN1_RX0_IRQHandler() { g_can.on_rx0_interrupt(); }
void CAN1_SCE_IRQHandler() { g_can.on_status_change_interrupt(); }

[[noreturn]] void fopid_board_safe_state(std::uint32_t cause) {
  disable_interrupts();
  field_enable(false);
  if (g_safe_command_ready) g_can.force_transmit(g_safe_command_frame);
  (void)cause;  // recorded in .noinit by the caller, reported after the watchdog reset
  // No watchdog refresh from here on: the IWDG resets the core within its timeout.
  for (;;) {
  }
}
}
