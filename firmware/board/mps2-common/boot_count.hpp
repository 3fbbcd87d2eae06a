#pragma once
// The number of this boot within one QEMU run: 1 after QEMU starts, +1 after every system reset.
// Kept in .noinit like the fault record (QEMU resets the CPU and devices but does not rewrite RAM
// outside the image's loaded bytes; tests/firmware/board/test_pil_fault_report.cpp relies on it),
// so a PIL test can script a fault, a reset and a clean reset in one process.
#include <cstdint>

namespace fopid::board::mps2 {

// Counts this boot; call once, early.
std::uint32_t count_boot();

}  // namespace fopid::board::mps2
