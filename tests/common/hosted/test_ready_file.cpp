#include "common/hosted/ready_file.hpp"
#include "tests/common/hosted/scratch_dir.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

TEST(ReadyFile, CreatesAnEmptyFileAndTruncatesAnOldOne) {
  const fopid::test::ScratchDir scratch("fopid-ready");
  const fs::path& d = scratch.path();
  std::string error;
  ASSERT_TRUE(fopid::hosted::create_ready_file((d / "a.ready").string(), error)) << error;
  EXPECT_TRUE(fs::is_regular_file(d / "a.ready"));
  EXPECT_EQ(fs::file_size(d / "a.ready"), 0u);
  std::ofstream(d / "b.ready") << "left over from an earlier run";
  ASSERT_TRUE(fopid::hosted::create_ready_file((d / "b.ready").string(), error)) << error;
  EXPECT_EQ(fs::file_size(d / "b.ready"), 0u);
}

TEST(ReadyFile, AMissingFolderIsAnErrorNamingThePath) {
  const fopid::test::ScratchDir scratch("fopid-ready-missing");
  const fs::path& d = scratch.path();
  const std::string path = (d / "no" / "such" / "x.ready").string();
  std::string error;
  EXPECT_FALSE(fopid::hosted::create_ready_file(path, error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("No such file"), std::string::npos) << error;
}

TEST(ReadyFile, AFifoWithoutAReaderFailsInsteadOfBlocking) {
  const fopid::test::ScratchDir scratch("fopid-ready-fifo");
  const fs::path& d = scratch.path();
  const std::string path = (d / "fifo").string();
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  std::string error;
  EXPECT_FALSE(fopid::hosted::create_ready_file(path, error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
}
