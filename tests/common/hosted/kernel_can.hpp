#pragma once
// Whether this kernel has SocketCAN, probed directly (not through the code under test): tests
// of error paths expect one message or the other.
#include <linux/can.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

namespace fopid::hosted::test {

inline bool kernel_has_af_can() {
  const int fd = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd >= 0) {
    ::close(fd);
    return true;
  }
  return errno != EAFNOSUPPORT;
}

}  // namespace fopid::hosted::test
