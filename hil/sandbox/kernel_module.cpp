#include "hil/sandbox/kernel_module.hpp"

#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace fopid::hil::sandbox {

bool load_kernel_module(const std::string& path, std::string& error) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    error = "cannot open kernel module " + path + ": " + std::strerror(errno);
    return false;
  }
  // glibc has no wrapper for finit_module; the empty string is the (absent) parameter list.
  const long rc = ::syscall(SYS_finit_module, fd, "", 0);
  const int err = errno;
  ::close(fd);
  if (rc != 0 && err != EEXIST) {
    error = "loading kernel module " + path + " failed: " + std::strerror(err) +
            (err == ENOEXEC ? " (not a module for this kernel)" : "");
    return false;
  }
  return true;
}

}  // namespace fopid::hil::sandbox
