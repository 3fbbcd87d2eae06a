#include "common/hosted/atomic_file.hpp"
#include "common/hosted/text_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

std::string content_of(const fs::path& f) { return fopid::hosted::read_text_file(f).value_or(""); }

int entries_in(const fs::path& dir) {
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  return entries;
}

}  // namespace

TEST(AtomicFile, ReplacesContentAndLeavesNoTemporary) {
  const fs::path dir = fs::temp_directory_path() / "fopid_atomic_test";
  fs::create_directories(dir);
  const fs::path f = dir / "out.txt";
  fopid::hosted::write_file_atomically(f, "first\n");
  fopid::hosted::write_file_atomically(f, "second\n");
  EXPECT_EQ(content_of(f), "second\n");
  EXPECT_EQ(entries_in(dir), 1);
  fs::remove_all(dir);
}

TEST(AtomicFile, UnwritableDirectoryIsAFileError) {
  EXPECT_THROW(fopid::hosted::write_file_atomically("/nonexistent_dir_fopid/x.txt", "x"),
               fopid::hosted::FileError);
}

TEST(AtomicFile, UncommittedFileLeavesTheTargetAsItWas) {
  const fs::path dir = fs::temp_directory_path() / ("fopid_atomic_partial_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path f = dir / "bus.log";
  fopid::hosted::write_file_atomically(f, "old\n");
  {
    fopid::hosted::AtomicFile partial(f);
    partial.write("new, but never committed\n");
  }
  EXPECT_EQ(content_of(f), "old\n");
  EXPECT_EQ(entries_in(dir), 1) << "the temporary is removed";
  fs::remove_all(dir);
}

TEST(AtomicFile, PiecesWrittenThenCommittedFormTheFile) {
  const fs::path dir = fs::temp_directory_path() / ("fopid_atomic_pieces_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path f = dir / "log.txt";
  {
    fopid::hosted::AtomicFile out(f);
    out.write("a\n");
    std::fputs("b\n", out.stream());
    EXPECT_FALSE(fs::exists(f)) << "nothing is visible before commit";
    out.commit();
  }
  EXPECT_EQ(content_of(f), "a\nb\n");
  fs::remove_all(dir);
}

TEST(AtomicFile, ErrorTextOverloadReportsInsteadOfThrowing) {
  std::string error;
  EXPECT_FALSE(fopid::hosted::write_file_atomically("/nonexistent_dir_fopid/x.txt", "x", error));
  EXPECT_NE(error.find("/nonexistent_dir_fopid/x.txt"), std::string::npos) << error;
}
