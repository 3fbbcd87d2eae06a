#pragma once
// The enumerations carried on the bus, with their names as the DBC gives them: controller state
// (Cmd_State, St_State: VAL_ tables of avr.dbc), fault-cause bits (St_FaultFlags, CM_ of avr.dbc)
// and the cause codes of the boot fault report (Fr_Cause: VAL_ table).
// The application, the harness's reports and the tests name states and faults from here only.
#include <cstdint>

namespace fopid::can::avr {

enum class CtrlState : std::uint8_t { init = 0, wait_for_measurement = 1, run = 2, fault = 3 };
inline constexpr std::uint8_t kCtrlStateCount = 4;

// "INIT", "WAIT_FOR_MEASUREMENT", "RUN", "FAULT"; nullptr for a value the DBC does not define.
constexpr const char* state_name(std::uint8_t value) {
  constexpr const char* kNames[kCtrlStateCount] = {"INIT", "WAIT_FOR_MEASUREMENT", "RUN", "FAULT"};
  return value < kCtrlStateCount ? kNames[value] : nullptr;
}
constexpr const char* state_name(CtrlState s) { return state_name(static_cast<std::uint8_t>(s)); }

// St_FaultFlags bits.
namespace fault {
inline constexpr std::uint8_t timeout = 1u << 0;         // no valid measurement for timeout_periods
inline constexpr std::uint8_t e2e = 1u << 1;             // wrong length, CRC or counter jump
inline constexpr std::uint8_t out_of_range = 1u << 2;    // a decoded value outside its range
inline constexpr std::uint8_t non_finite = 1u << 3;      // the controller produced NaN or infinity
inline constexpr std::uint8_t overrun = 1u << 4;         // loop time over budget or a period skipped
inline constexpr std::uint8_t invalid_config = 1u << 5;  // configuration or design set rejected at INIT
inline constexpr std::uint8_t kBitCount = 6;
}  // namespace fault

// "timeout", "e2e", "out_of_range", "non_finite", "overrun", "invalid_config" for bits 0..5.
constexpr const char* fault_flag_name(std::uint8_t bit) {
  constexpr const char* kNames[fault::kBitCount] = {"timeout", "e2e", "out_of_range", "non_finite", "overrun",
                                                    "invalid_config"};
  return bit < fault::kBitCount ? kNames[bit] : nullptr;
}

// Fr_Cause: what ended the previous run. The board's fault handlers use the same numbers
// (firmware/board/cortex-m/startup.hpp FaultCause; the board checks them at compile time).
enum class FaultCause : std::uint8_t {
  hard_fault = 1,
  mem_manage = 2,
  bus_fault = 3,
  usage_fault = 4,
  unexpected_irq = 5,
  pure_virtual = 6,
  clock_bringup = 7,  // the clock tree did not start (oscillator or PLL did not lock)
  can_bringup = 8,    // the CAN controller did not leave initialisation mode
};
inline constexpr std::uint8_t kFaultCauseMax = 8;

// "HARD_FAULT" .. "CAN_BRINGUP" for 1..8; nullptr for a value the DBC does not define.
constexpr const char* fault_cause_name(std::uint8_t value) {
  constexpr const char* kNames[kFaultCauseMax] = {"HARD_FAULT",     "MEM_MANAGE",   "BUS_FAULT",     "USAGE_FAULT",
                                                  "UNEXPECTED_IRQ", "PURE_VIRTUAL", "CLOCK_BRINGUP", "CAN_BRINGUP"};
  return value >= 1 && value <= kFaultCauseMax ? kNames[value - 1] : nullptr;
}

}  // namespace fopid::can::avr
