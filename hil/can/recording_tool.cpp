#include "hil/can/recording_tool.hpp"

#include <cstdio>

namespace fopid::hil {

int open_bus(const char* program, const std::string& iface, hosted::SocketCan& sock) {
  return sock.open_or_exit_code(iface, hosted::OpenOptions{.filters = {}, .timestamps = true, .blocking_send = true}, program);
}

std::unique_ptr<hosted::AtomicFile> open_log(const char* program, const std::string& path) {
  try {
    return std::make_unique<hosted::AtomicFile>(path);
  } catch (const hosted::FileError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return nullptr;
  }
}

}  // namespace fopid::hil
