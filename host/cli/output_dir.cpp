#include "host/cli/output_dir.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include "host/cli/usage_error.hpp"

namespace fopid::cli {

void check_output_dir(const std::string& dir) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw UsageError("--out: empty directory name");
  std::error_code ec;
  const fs::path p(dir);
  if (fs::exists(p, ec)) {
    if (!fs::is_directory(p, ec)) throw UsageError(fmt::format("--out: '{}' is not a directory", dir));
    if (::access(p.c_str(), W_OK | X_OK) != 0) {
      throw UsageError(fmt::format("--out: directory '{}' is not writable", dir));
    }
    return;
  }
  const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec) || ::access(parent.c_str(), W_OK | X_OK) != 0) {
    throw UsageError(fmt::format("--out: cannot create '{}' (parent missing or not writable)", dir));
  }
}

std::filesystem::path make_output_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UsageError(fmt::format("--out: cannot create '{}': {}", dir, ec.message()));
  return dir;
}

}  // namespace fopid::cli
