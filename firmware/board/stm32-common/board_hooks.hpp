#pragma once
// The seam between the STM32 board program (board_runtime.cpp over chip.hpp) and the
// application glue (app_main.cpp: the same for both chips, numeric type chosen by the core).
#include <cstddef>
#include <cstdint>

#include "common/can/frame.hpp"
#include "firmware/board/cortex-m/startup.hpp"
#include "firmware/board/stm32-common/bxcan.hpp"
#include "firmware/board/stm32-common/bxcan_filters.hpp"
#include "firmware/board/stm32-common/control_timer.hpp"

namespace fopid::board {

struct BootReport {
  bool watchdog_reset;            // the previous run ended in a watchdog reset
  const FaultRecord* last_fault;  // and this fault had been recorded (or nullptr)
  bool clocks_ok;
  bool can_ok;
};

// Identifiers the controller consumes (acceptance filters), defined by the glue from the codec.
extern const bxcan::FilterId kReceiveIds[];
extern const std::size_t kReceiveIdCount;
extern const std::uint32_t kControlPeriodUs;

// Set by the glue: the encoded safe command the fault handler puts on the bus.
extern can::Frame g_safe_command_frame;
extern bool g_safe_command_ready;

// Drives the exciter's field-enable line.
void field_enable(bool on);

}  // namespace fopid::board

// Implemented by the application glue.
void fopid_board_app_init(fopid::board::bxcan::Driver& can, fopid::board::ControlTimer& timer,
                          const fopid::board::BootReport& boot);
void fopid_board_control_period(std::uint64_t now_us, bool overran);
