#pragma once
// The whole content of a file, read as bytes; nullopt when it cannot be opened. The reading half
// of atomic_file.hpp: callers decide what a missing file means (an error, or an empty text).
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace fopid::hosted {

inline std::optional<std::string> read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace fopid::hosted
