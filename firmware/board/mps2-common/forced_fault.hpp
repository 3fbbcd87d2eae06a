#pragma once
// Faults on purpose, for the PIL test of the fault record and its report after the reset. Each
// function is a symbol of its own (extern "C", never inlined), so the test can take the faulting
// address range from the image's symbol table rather than from the firmware's own output.
namespace fopid::board::mps2 {

enum class ForcedFault {
  none,
  undefined_instruction,            // UsageFault, CFSR.UNDEFINSTR
  undefined_instruction_escalated,  // the same with UsageFault disabled: HardFault, HFSR.FORCED
};

// "undef", "undef-escalated"; none for anything else.
ForcedFault forced_fault_of(const char* name);

// Executes the fault; returns only for ForcedFault::none.
void force_fault(ForcedFault fault);

}  // namespace fopid::board::mps2

extern "C" [[noreturn]] void fopid_pil_undefined_instruction();
