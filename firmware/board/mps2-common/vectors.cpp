// Vector table of the MPS2 AN385/AN386 FPGA images (CMSDK peripherals): 16 system exceptions and
// 32 external interrupts (Application Note AN385, section 3.8 "Interrupt map"). The PIL boards
// use no interrupt; every entry but reset and the faults goes to Default_Handler.
#include <cstdint>

#include "firmware/board/cortex-m/startup.hpp"
#include "firmware/board/cortex-m/system_vectors.hpp"

namespace {
using fopid::board::Vector;
constexpr unsigned kExternalInterrupts = 32;

struct VectorTable {
  std::uint32_t* initial_sp;
  Vector system[15];
  Vector external[kExternalInterrupts];
};

constexpr VectorTable make_table() {
  VectorTable t{&_estack, {}, {}};
  fopid::board::fill_system_vectors(t.system);
  for (auto& v : t.external) v = Default_Handler;
  return t;
}
}  // namespace

__attribute__((section(".isr_vector"), used)) const VectorTable g_vector_table = make_table();
