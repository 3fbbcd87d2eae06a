#pragma once
// A test's scratch folder under the system's temporary directory, named after the test process
// (CTest runs each test in its own process, so parallel tests never share one) and removed with
// everything in it when the object goes away: a test run leaves nothing behind in /tmp.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace fopid::test {

class ScratchDir {
 public:
  explicit ScratchDir(const std::string& prefix)
      : path_(std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;  // a destructor must not throw; a leftover folder is only litter
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// One scratch folder for the whole test process, removed at exit; the first call's prefix names it
// (each test file calls it with one prefix).
inline const std::filesystem::path& process_scratch(const std::string& prefix) {
  static const ScratchDir dir(prefix);
  return dir.path();
}

}  // namespace fopid::test
