#include "common/hosted/ready_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace fopid::hosted {

bool create_ready_file(const std::string& path, std::string& error) {
  // O_NONBLOCK: a FIFO at the path with no reader must fail (ENXIO), never block the program.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NONBLOCK | O_CLOEXEC, 0644);
  if (fd < 0) {
    error = "cannot create the ready file " + path + ": " + std::strerror(errno);
    return false;
  }
  if (::close(fd) != 0) {
    error = "cannot create the ready file " + path + ": " + std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace fopid::hosted
