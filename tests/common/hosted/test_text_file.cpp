// The whole-file reader: bytes come back as written (line ends and NUL included), and a file
// that cannot be opened is no text at all rather than an empty one.
#include "common/hosted/text_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

TEST(TextFile, ReadsEveryByte) {
  const fs::path f = fs::temp_directory_path() / ("fopid_text_file_" + std::to_string(::getpid()));
  const std::string bytes = std::string("line 1\r\nline 2\n", 15) + std::string(1, '\0') + "end";
  std::ofstream(f, std::ios::binary) << bytes;
  const auto text = fopid::hosted::read_text_file(f);
  ASSERT_TRUE(text.has_value());
  EXPECT_EQ(*text, bytes);
  fs::remove(f);
}

TEST(TextFile, EmptyFileIsAnEmptyText) {
  const fs::path f = fs::temp_directory_path() / ("fopid_text_file_empty_" + std::to_string(::getpid()));
  std::ofstream{f};
  EXPECT_EQ(fopid::hosted::read_text_file(f), std::optional<std::string>(""));
  fs::remove(f);
}

TEST(TextFile, MissingFileIsNoText) {
  EXPECT_FALSE(fopid::hosted::read_text_file("/nonexistent_dir_fopid/none.txt").has_value());
}

}  // namespace
