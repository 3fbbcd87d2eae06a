// fopid-xsave-probe: prints the size in bytes of this CPU's XSAVE area for the features the host
// kernel enabled (CPUID leaf 0xD, sub-leaf 0, EBX).
//
//   fopid-xsave-probe [--max-bytes N]     exit 0: size <= N (default 2696); 1: larger; 2: usage
//
// Why: Debian 12's User-Mode Linux kernel (6.1) restores a guest thread's registers with
// PTRACE_SETREGSET(NT_X86_XSTATE) and a buffer whose size was fixed when it was built, 2 696
// bytes. The host kernel rejects a buffer shorter than its own XSAVE size with EFAULT, and the
// guest panics at boot ("ptrace set fp regs failed, errno = 14"). With AMX tiles enabled the
// size is 11 008 bytes, so on such hosts UML cannot boot; the sandbox asks this first.
#include <cpuid.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

constexpr unsigned long kUmlXsaveBufferBytes = 2696;

bool parse_bytes(const char* text, unsigned long& out) {
  if (text == nullptr || *text == '\0' || *text == '-' || *text == '+') return false;
  char* end = nullptr;
  errno = 0;
  const unsigned long v = std::strtoul(text, &end, 10);
  if (errno != 0 || *end != '\0' || v > 1UL << 30) return false;
  out = v;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  unsigned long max_bytes = kUmlXsaveBufferBytes;
  if (argc == 2 && (std::strcmp(argv[1], "-h") == 0 || std::strcmp(argv[1], "--help") == 0)) {
    std::printf("usage: fopid-xsave-probe [--max-bytes N]  (default %lu, the UML 6.1 buffer)\n", kUmlXsaveBufferBytes);
    return 0;
  }
  if (argc == 3 && std::strcmp(argv[1], "--max-bytes") == 0) {
    if (!parse_bytes(argv[2], max_bytes)) {
      std::fprintf(stderr, "fopid-xsave-probe: error: --max-bytes must be a whole number of bytes, not '%s'\n", argv[2]);
      return 2;
    }
  } else if (argc != 1) {
    std::fprintf(stderr, "fopid-xsave-probe: error: usage: fopid-xsave-probe [--max-bytes N]\n");
    return 2;
  }
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  // Leaf 0xD exists only where XSAVE does; without XSAVE there is no XSTATE buffer to reject.
  if (__get_cpuid_max(0, nullptr) < 0xD || !__get_cpuid_count(0xD, 0, &eax, &ebx, &ecx, &edx)) {
    std::printf("0\n");
    return 0;
  }
  std::printf("%u\n", ebx);
  return ebx <= max_bytes ? 0 : 1;
}
