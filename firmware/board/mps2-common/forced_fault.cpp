#include "firmware/board/mps2-common/forced_fault.hpp"

#include <cstdint>
#include <cstring>

#include "firmware/board/cortex-m/core_regs.hpp"
#include "firmware/board/cortex-m/mmio.hpp"
#include "firmware/board/cortex-m/startup.hpp"

// UDF is permanently undefined in Thumb (ARMv7-M ARM A7.7.194): the stacked PC is its address.
extern "C" __attribute__((noinline, used)) void fopid_pil_undefined_instruction() {
  __asm volatile("udf #0" ::: "memory");
  for (;;) {
  }
}

// A load from where no device answers: a precise bus error, so the stacked PC is the load.
extern "C" __attribute__((noinline, used)) void fopid_pil_bus_error_read() {
  const std::uint32_t value = fopid::board::reg32(fopid::board::mps2::kNoDeviceAddress);
  __asm volatile("" ::"r"(value));  // the load is the point, not the value
  for (;;) {
  }
}

namespace fopid::board::mps2 {

ForcedFault forced_fault_of(const char* name) {
  if (std::strcmp(name, "undef") == 0) return ForcedFault::undefined_instruction;
  if (std::strcmp(name, "undef-escalated") == 0) return ForcedFault::undefined_instruction_escalated;
  if (std::strcmp(name, "bus") == 0) return ForcedFault::bus_error;
  if (std::strcmp(name, "can-bringup") == 0) return ForcedFault::can_bringup;
  return ForcedFault::none;
}

void force_fault(ForcedFault fault) {
  switch (fault) {
    case ForcedFault::none:
      return;
    case ForcedFault::undefined_instruction:
      fopid_pil_undefined_instruction();
    case ForcedFault::undefined_instruction_escalated:
      // A disabled configurable fault escalates to HardFault (ARMv7-M ARM B1.5.8).
      clear_bits(core::kScbShcsr, core::kShcsrUsgFaultEna);
      data_sync_barrier();
      instruction_sync_barrier();
      fopid_pil_undefined_instruction();
    case ForcedFault::bus_error:
      fopid_pil_bus_error_read();
    case ForcedFault::can_bringup:
      fail_bringup(FaultCause::can_bringup);
  }
}

}  // namespace fopid::board::mps2
