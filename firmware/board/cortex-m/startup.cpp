// Reset handler and the few run-time support symbols a freestanding C++ image needs.
#include "firmware/board/cortex-m/startup.hpp"

#include <cstdint>

#include "firmware/board/cortex-m/core_regs.hpp"
#include "firmware/board/cortex-m/mmio.hpp"

extern "C" {
extern std::uint32_t _sidata;
extern std::uint32_t _sdata;
extern std::uint32_t _edata;
extern std::uint32_t _sbss;
extern std::uint32_t _ebss;
using InitFunction = void (*)();
extern InitFunction __init_array_start[];
extern InitFunction __init_array_end[];
[[noreturn]] void fopid_board_main();

[[noreturn]] void Reset_Handler() {
#if defined(__ARM_FP)
  // The FPU is off after reset; any VFP instruction before this would be a UsageFault (NOCP).
  fopid::board::set_bits(fopid::board::core::kScbCpacr, fopid::board::core::kCpacrCp10Cp11Full);
  fopid::board::data_sync_barrier();
  fopid::board::instruction_sync_barrier();
#endif
  // Word loops written out (not memcpy) so nothing runs before .data and .bss are valid.
  const std::uint32_t* src = &_sidata;
  for (std::uint32_t* dst = &_sdata; dst < &_edata;) *dst++ = *src++;
  for (std::uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0u;
  for (InitFunction* f = __init_array_start; f < __init_array_end; ++f) (*f)();
  fopid_board_main();
}

// Firmware never exits, so static destructors never run: registering them is a no-op, and
// newlib's atexit machinery (which may allocate) is never linked.
void* __dso_handle = nullptr;
int __cxa_atexit(void (*)(void*), void*, void*) { return 0; }
int __aeabi_atexit(void*, void (*)(void*), void*) { return 0; }

[[noreturn]] void __cxa_pure_virtual() { fopid_board_safe_state(fopid::board::cause_code(fopid::board::FaultCause::pure_virtual)); }
}
