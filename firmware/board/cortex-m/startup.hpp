#pragma once
// Reset and run-time support shared by every Cortex-M board. Each board provides its vector table
// (its own interrupt count) and two hooks: fopid_board_main() and fopid_board_safe_state().
#include <cstdint>

#include "common/can/avr_enums.hpp"

extern "C" {
// Linker-script symbols (firmware/board/cortex-m/sections.ld).
extern std::uint32_t _estack;
// Reset entry, first word after the initial stack pointer in every vector table.
[[noreturn]] void Reset_Handler();
// The board's program, entered once .data, .bss and the static constructors are ready.
// (C++ forbids calling main(), so the boards' entry has its own name.)
[[noreturn]] void fopid_board_main();
// Unexpected interrupt: treated like a fault (safe state, then wait for the watchdog).
void Default_Handler();
void HardFault_Handler();
void MemManage_Handler();
void BusFault_Handler();
void UsageFault_Handler();
// Board hook called from every fault handler with interrupts disabled. Must not return to the
// faulting code; it puts the outputs into the safe state and then never kicks the watchdog.
[[noreturn]] void fopid_board_safe_state(std::uint32_t cause);
}

namespace fopid::board {

// The cause passed to fopid_board_safe_state() and kept in the record is the bus's Fr_Cause
// (common/can/avr_enums.hpp), so a cause has one number on the core and on the bus.
using can::avr::FaultCause;
constexpr std::uint32_t cause_code(FaultCause cause) { return static_cast<std::uint32_t>(cause); }

// What the fault handler saw, kept in .noinit RAM so that it survives the watchdog reset and can
// be reported by the next boot (magic tells a record from power-on garbage).
struct FaultRecord {
  std::uint32_t magic;
  std::uint32_t cause;
  std::uint32_t pc;
  std::uint32_t lr;
  std::uint32_t cfsr;
  std::uint32_t hfsr;
  std::uint32_t mmfar;
  std::uint32_t bfar;
};
inline constexpr std::uint32_t kFaultRecordMagic = 0xFA017EC0u;

// The record of the previous run's fault, or nullptr; clears it so it is reported once.
const FaultRecord* take_previous_fault();

// A bring-up step that failed (clock tree, CAN controller): recorded like a fault, so the next boot
// reports it, with the caller's return address as PC, LR 0 and CFSR/HFSR as they read now; then
// the safe state.
[[noreturn]] void fail_bringup(FaultCause cause);

// SYSRESETREQ (ARMv7-M ARM B3.2.6): a system reset that keeps RAM, hence .noinit.
[[noreturn]] void request_system_reset();

// MemManage, BusFault and UsageFault get their own handlers (otherwise they escalate to
// HardFault) and integer division by zero traps instead of returning 0.
void enable_fault_exceptions();

}  // namespace fopid::board
