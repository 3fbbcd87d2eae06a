#include "firmware/board/mps2-common/forced_fault.hpp"

#include <cstring>

#include "firmware/board/cortex-m/core_regs.hpp"
#include "firmware/board/cortex-m/mmio.hpp"

// UDF is permanently undefined in Thumb (ARMv7-M ARM A7.7.194): the stacked PC is its address.
extern "C" __attribute__((noinline, used)) void fopid_pil_undefined_instruction() {
  __asm volatile("udf #0" ::: "memory");
  for (;;) {
  }
}

namespace fopid::board::mps2 {

ForcedFault forced_fault_of(const char* name) {
  if (std::strcmp(name, "undef") == 0) return ForcedFault::undefined_instruction;
  if (std::strcmp(name, "undef-escalated") == 0) return ForcedFault::undefined_instruction_escalated;
  return ForcedFault::none;
}

void force_fault(ForcedFault fault) {
  if (fault == ForcedFault::none) return;
  if (fault == ForcedFault::undefined_instruction_escalated) {
    // A disabled configurable fault escalates to HardFault (ARMv7-M ARM B1.5.8).
    clear_bits(core::kScbShcsr, core::kShcsrUsgFaultEna);
    data_sync_barrier();
    instruction_sync_barrier();
  }
  fopid_pil_undefined_instruction();
}

}  // namespace fopid::board::mps2
