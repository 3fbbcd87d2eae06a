#pragma once
// The start of every program that records the bus (fopid-can-probe recv, fopid-bus-record): a
// raw socket with kernel receive timestamps, and the log written through an atomic file. Each
// prints "program: why" on stderr when it fails.
#include <memory>
#include <string>

#include "common/hosted/atomic_file.hpp"
#include "common/hosted/socketcan.hpp"

namespace fopid::hil {

// 0 once open; otherwise the exit code: 2 when the interface named is wrong, 1 for the machine.
int open_bus(const char* program, const std::string& iface, hosted::SocketCan& sock);

// Null when the log cannot be created.
std::unique_ptr<hosted::AtomicFile> open_log(const char* program, const std::string& path);

}  // namespace fopid::hil
