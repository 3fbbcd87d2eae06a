#pragma once
// Loads a kernel module file into the running kernel (the UML guest's), as insmod does, with one
// finit_module(2) call. In the guest every process start costs about 0.1 s (each system call of a
// UML process is a ptrace round trip of the host), so the guest init loads the CAN modules itself
// instead of running kmod's insmod four times.
#include <string>

namespace fopid::hil::sandbox {

// true when the module is loaded now (already loaded counts as success); otherwise false with
// `error` naming the file and the kernel's reason.
bool load_kernel_module(const std::string& path, std::string& error);

}  // namespace fopid::hil::sandbox
