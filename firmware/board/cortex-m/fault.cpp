// Fault handlers and failed bring-up: record what happened, force the safe state, wait for the
// watchdog reset.
#include <cstdint>

#include "firmware/board/cortex-m/core_regs.hpp"
#include "firmware/board/cortex-m/mmio.hpp"
#include "firmware/board/cortex-m/startup.hpp"

namespace {
__attribute__((section(".noinit"))) fopid::board::FaultRecord g_fault_record;

// Magic last: a reset while the record is being written leaves none that looks whole.
void record(std::uint32_t cause, std::uint32_t pc, std::uint32_t lr) {
  using namespace fopid::board;
  g_fault_record.cause = cause;
  g_fault_record.lr = lr;
  g_fault_record.pc = pc;
  g_fault_record.cfsr = reg32(core::kScbCfsr);
  g_fault_record.hfsr = reg32(core::kScbHfsr);
  g_fault_record.mmfar = reg32(core::kScbMmfar);
  g_fault_record.bfar = reg32(core::kScbBfar);
  g_fault_record.magic = kFaultRecordMagic;
}
}  // namespace

namespace fopid::board {

const FaultRecord* take_previous_fault() {
  static FaultRecord previous;
  if (g_fault_record.magic != kFaultRecordMagic) return nullptr;
  previous = g_fault_record;
  g_fault_record.magic = 0u;
  return &previous;
}

// noinline: the return address must be the bring-up code's, not an inlined copy's caller.
__attribute__((noinline)) void fail_bringup(FaultCause cause) {
  disable_interrupts();
  record(cause_code(cause), static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(__builtin_return_address(0))),
         0u);
  fopid_board_safe_state(cause_code(cause));
}

void request_system_reset() {
  data_sync_barrier();  // outstanding writes (the record) complete before the reset
  reg32(core::kScbAircr) = core::kAircrVectKey | core::kAircrSysResetReq;
  data_sync_barrier();
  for (;;) {
  }
}

void enable_fault_exceptions() {
  set_bits(core::kScbShcsr, core::kShcsrMemFaultEna | core::kShcsrBusFaultEna | core::kShcsrUsgFaultEna);
  set_bits(core::kScbCcr, core::kCcrDiv0Trp);
  data_sync_barrier();
  instruction_sync_barrier();
}

}  // namespace fopid::board

extern "C" {

// frame: the exception stack frame (r0 r1 r2 r3 r12 lr pc xpsr), from whichever stack was active.
[[noreturn]] __attribute__((used)) void fopid_fault_entry(const std::uint32_t* frame, std::uint32_t cause) {
  using namespace fopid::board;
  disable_interrupts();
  record(cause, frame[6], frame[5]);
  fopid_board_safe_state(cause);
}

// EXC_RETURN bit 2 tells which stack holds the frame (ARMv7-M ARM B1.5.8).
#define FOPID_FAULT_TRAMPOLINE(name, cause)                      \
  __attribute__((naked)) void name() {                           \
    __asm volatile(                                              \
        "tst lr, #4\n"                                           \
        "ite eq\n"                                               \
        "mrseq r0, msp\n"                                        \
        "mrsne r0, psp\n"                                        \
        "movs r1, %0\n"                                          \
        "b fopid_fault_entry\n" ::"i"(                          \
            fopid::board::cause_code(fopid::board::FaultCause::cause))); \
  }

FOPID_FAULT_TRAMPOLINE(HardFault_Handler, hard_fault)
FOPID_FAULT_TRAMPOLINE(MemManage_Handler, mem_manage)
FOPID_FAULT_TRAMPOLINE(BusFault_Handler, bus_fault)
FOPID_FAULT_TRAMPOLINE(UsageFault_Handler, usage_fault)
FOPID_FAULT_TRAMPOLINE(Default_Handler, unexpected_irq)

#undef FOPID_FAULT_TRAMPOLINE
}
