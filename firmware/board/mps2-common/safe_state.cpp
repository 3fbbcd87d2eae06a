// On the PIL boards the safe state ends the run: the fault is reported on the semihosting console
// and QEMU exits non-zero, so a faulting image fails its test instead of hanging until timeout.
// A test that forces a fault asks for a system reset instead (the board's watchdog reset).
#include "firmware/board/mps2-common/safe_state.hpp"

#include <cstdint>

#include "firmware/board/cortex-m/startup.hpp"
#include "firmware/board/mps2-common/semihosting.hpp"

namespace {
bool g_reset_on_fault = false;
}  // namespace

namespace fopid::board::mps2 {
void reset_on_fault(bool on) { g_reset_on_fault = on; }
}  // namespace fopid::board::mps2

extern "C" [[noreturn]] void fopid_board_safe_state(std::uint32_t cause) {
  static const char* const kNames[] = {"?",          "HardFault",  "MemManage",       "BusFault",
                                       "UsageFault", "unexpected interrupt", "pure virtual call",
                                       "clock bring-up", "CAN bring-up"};
  constexpr std::uint32_t kNameCount = sizeof(kNames) / sizeof(kNames[0]);
  fopid::board::semihosting::write0("fopid: fault, safe state: ");
  fopid::board::semihosting::write0(cause < kNameCount ? kNames[cause] : kNames[0]);
  if (g_reset_on_fault) {
    fopid::board::semihosting::write0(", system reset\n");
    fopid::board::request_system_reset();
  }
  fopid::board::semihosting::write0("\n");
  fopid::board::semihosting::exit(100u + cause);
}
