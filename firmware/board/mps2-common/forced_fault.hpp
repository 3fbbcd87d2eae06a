#pragma once
// Faults on purpose, for the PIL test of the fault record and its report after the reset. Each
// faulting function is a symbol of its own (extern "C", never inlined), so the test can take the
// faulting address range from the image's symbol table rather than from the firmware's own output.
#include <cstdint>

namespace fopid::board::mps2 {

enum class ForcedFault {
  none,
  undefined_instruction,            // UsageFault, CFSR.UNDEFINSTR
  undefined_instruction_escalated,  // the same with UsageFault disabled: HardFault, HFSR.FORCED
  bus_error,                        // precise BusFault, CFSR.PRECISERR and BFARVALID
  can_bringup,                      // the CAN bring-up failure path (cortex-m fail_bringup)
};

// "undef", "undef-escalated", "bus", "can-bringup"; none for anything else.
ForcedFault forced_fault_of(const char* name);

// Executes the fault; returns only for ForcedFault::none.
void force_fault(ForcedFault fault);

// No device answers here on QEMU's MPS2 machines: a read ends in a bus error (measured on
// mps2-an385 and mps2-an386: CFSR 0x8200, BFAR 0x6000 0000).
inline constexpr std::uintptr_t kNoDeviceAddress = 0x60000000u;

}  // namespace fopid::board::mps2

extern "C" [[noreturn]] void fopid_pil_undefined_instruction();
extern "C" [[noreturn]] void fopid_pil_bus_error_read();
