#include "common/hosted/ready_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const char* name) {
  const fs::path d = fs::temp_directory_path() / (std::string(name) + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(ReadyFile, CreatesAnEmptyFileAndTruncatesAnOldOne) {
  const fs::path d = fresh_dir("fopid-ready");
  std::string error;
  ASSERT_TRUE(fopid::hosted::create_ready_file((d / "a.ready").string(), error)) << error;
  EXPECT_TRUE(fs::is_regular_file(d / "a.ready"));
  EXPECT_EQ(fs::file_size(d / "a.ready"), 0u);
  std::ofstream(d / "b.ready") << "left over from an earlier run";
  ASSERT_TRUE(fopid::hosted::create_ready_file((d / "b.ready").string(), error)) << error;
  EXPECT_EQ(fs::file_size(d / "b.ready"), 0u);
  fs::remove_all(d);
}

TEST(ReadyFile, AMissingFolderIsAnErrorNamingThePath) {
  const fs::path d = fresh_dir("fopid-ready-missing");
  const std::string path = (d / "no" / "such" / "x.ready").string();
  std::string error;
  EXPECT_FALSE(fopid::hosted::create_ready_file(path, error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("No such file"), std::string::npos) << error;
  fs::remove_all(d);
}

TEST(ReadyFile, AFifoWithoutAReaderFailsInsteadOfBlocking) {
  const fs::path d = fresh_dir("fopid-ready-fifo");
  const std::string path = (d / "fifo").string();
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  std::string error;
  EXPECT_FALSE(fopid::hosted::create_ready_file(path, error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
  fs::remove_all(d);
}
