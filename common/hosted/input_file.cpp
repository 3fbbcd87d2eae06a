#include "common/hosted/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/hosted/input_error.hpp"

namespace fopid::hosted {

namespace {

const char* kind_of(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string read_input_file(const std::string& path, const std::string& field, const std::string& what,
                            std::size_t max_bytes) {
  auto fail = [&](const std::string& why) { return InputError(field, "cannot read " + what + " '" + path + "': " + why); };
  // O_NONBLOCK: opening a FIFO must not wait for a writer; the fstat below refuses it anyway.
  const Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (f.fd < 0) throw fail(std::strerror(errno));
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) throw fail(std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw fail(std::string("it is ") + kind_of(st.st_mode) + ", not a file");
  if (static_cast<unsigned long long>(st.st_size) > max_bytes) {
    throw fail("it is " + std::to_string(st.st_size) + " bytes, more than the " + std::to_string(max_bytes) +
               " bytes such a file may have");
  }
  std::string text;
  text.resize(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  // A file that grows while we read is read up to its size at open: the limit holds.
  while (got < text.size()) {
    const ssize_t n = ::read(f.fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw fail(std::strerror(errno));
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  text.resize(got);
  return text;
}

nlohmann::json parse_json_input(const std::string& text, const std::string& path, const std::string& field) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error for malformed text, out_of_range 406 for a number no double holds (1e999).
    throw InputError(field, path + ": not valid JSON: " + e.what());
  }
}

}  // namespace fopid::hosted
