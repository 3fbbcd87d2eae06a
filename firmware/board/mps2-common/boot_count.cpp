#include "firmware/board/mps2-common/boot_count.hpp"

#include <cstdint>

namespace {
// QEMU starts with zeroed RAM, so the magic is absent on the first boot of a run.
constexpr std::uint32_t kBootCountMagic = 0xB0075EC5u;
struct BootCount {
  std::uint32_t magic;
  std::uint32_t boots;
};
__attribute__((section(".noinit"))) BootCount g_boot_count;
}  // namespace

namespace fopid::board::mps2 {

std::uint32_t count_boot() {
  if (g_boot_count.magic != kBootCountMagic) {
    g_boot_count.boots = 0u;
    g_boot_count.magic = kBootCountMagic;
  }
  return ++g_boot_count.boots;
}

}  // namespace fopid::board::mps2
