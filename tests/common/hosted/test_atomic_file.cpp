#include "common/hosted/atomic_file.hpp"
#include "common/hosted/text_file.hpp"
#include "tests/common/hosted/scratch_dir.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <functional>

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
  const fopid::test::ScratchDir scratch("fopid_atomic_test");
  const fs::path& dir = scratch.path();
  const fs::path f = dir / "out.txt";
  fopid::hosted::write_file_atomically(f, "first\n");
  fopid::hosted::write_file_atomically(f, "second\n");
  EXPECT_EQ(content_of(f), "second\n");
  EXPECT_EQ(entries_in(dir), 1);
}

TEST(AtomicFile, UnwritableDirectoryIsAFileError) {
  EXPECT_THROW(fopid::hosted::write_file_atomically("/nonexistent_dir_fopid/x.txt", "x"),
               fopid::hosted::FileError);
}

TEST(AtomicFile, UncommittedFileLeavesTheTargetAsItWas) {
  const fopid::test::ScratchDir scratch("fopid_atomic_partial");
  const fs::path& dir = scratch.path();
  const fs::path f = dir / "bus.log";
  fopid::hosted::write_file_atomically(f, "old\n");
  {
    fopid::hosted::AtomicFile partial(f);
    partial.write("new, but never committed\n");
  }
  EXPECT_EQ(content_of(f), "old\n");
  EXPECT_EQ(entries_in(dir), 1) << "the temporary is removed";
}

TEST(AtomicFile, PiecesWrittenThenCommittedFormTheFile) {
  const fopid::test::ScratchDir scratch("fopid_atomic_pieces");
  const fs::path& dir = scratch.path();
  const fs::path f = dir / "log.txt";
  {
    fopid::hosted::AtomicFile out(f);
    out.write("a\n");
    std::fputs("b\n", out.stream());
    EXPECT_FALSE(fs::exists(f)) << "nothing is visible before commit";
    out.commit();
  }
  EXPECT_EQ(content_of(f), "a\nb\n");
}

TEST(AtomicFile, ErrorTextOverloadReportsInsteadOfThrowing) {
  std::string error;
  EXPECT_FALSE(fopid::hosted::write_file_atomically("/nonexistent_dir_fopid/x.txt", "x", error));
  EXPECT_NE(error.find("/nonexistent_dir_fopid/x.txt"), std::string::npos) << error;
}

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const fopid::hosted::FileError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(AtomicFile, AReplacedFileKeepsItsPermissionBits) {
  fopid::test::ScratchDir d("fopid_atomic_mode");
  const fs::path f = d.path() / "secret.json";
  fopid::hosted::write_file_atomically(f, "old\n");
  fs::permissions(f, fs::perms::owner_read | fs::perms::owner_write);
  fopid::hosted::write_file_atomically(f, "new\n");
  EXPECT_EQ(slurp(f), "new\n");
  EXPECT_EQ(fs::status(f).permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
  fs::permissions(f, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec);
  fopid::hosted::write_file_atomically(f, "newer\n");
  EXPECT_EQ(fs::status(f).permissions() & fs::perms::all, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec);
}

TEST(AtomicFile, ASymlinkIsWrittenThroughAndStaysALink) {
  fopid::test::ScratchDir d("fopid_atomic_link");
  fs::create_directories(d.path() / "real");
  fopid::hosted::write_file_atomically(d.path() / "real" / "out.h", "old\n");
  fs::create_symlink("real/out.h", d.path() / "link.h");
  fs::create_symlink("link.h", d.path() / "link2.h");  // a chain of two
  fopid::hosted::write_file_atomically(d.path() / "link2.h", "new\n");
  EXPECT_TRUE(fs::is_symlink(d.path() / "link.h"));
  EXPECT_TRUE(fs::is_symlink(d.path() / "link2.h"));
  EXPECT_EQ(slurp(d.path() / "real" / "out.h"), "new\n");
  EXPECT_EQ(entries_in(d.path()), 3);
}

TEST(AtomicFile, ADanglingSymlinkCreatesTheFileItNames) {
  fopid::test::ScratchDir d("fopid_atomic_dangling");
  fs::create_symlink("made.txt", d.path() / "link.txt");
  fopid::hosted::write_file_atomically(d.path() / "link.txt", "x\n");
  EXPECT_TRUE(fs::is_symlink(d.path() / "link.txt"));
  EXPECT_EQ(slurp(d.path() / "made.txt"), "x\n");
}

TEST(AtomicFile, ACharacterDeviceIsWrittenInPlace) {
  fopid::hosted::write_file_atomically("/dev/null", "discarded\n");
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null must stay a device";
}

TEST(AtomicFile, StdoutIsWrittenInPlaceWhateverItIs) {
  fopid::test::ScratchDir d("fopid_atomic_stdout");
  const fs::path f = d.path() / "captured.txt";
  std::fflush(stdout);
  const int saved = ::dup(1);
  const int fd = ::open(f.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ASSERT_GE(fd, 0);
  ::dup2(fd, 1);
  ::close(fd);
  const std::string error = message_of([] { fopid::hosted::write_file_atomically("/dev/stdout", "to stdout\n"); });
  ::dup2(saved, 1);
  ::close(saved);
  EXPECT_EQ(error, "(no error)");
  EXPECT_EQ(slurp(f), "to stdout\n");
  EXPECT_EQ(entries_in(d.path()), 1) << "no temporary beside the redirected file";
}

TEST(AtomicFile, ADirectoryOrFifoIsRefusedSayingWhatItIs) {
  fopid::test::ScratchDir d("fopid_atomic_refused");
  fs::create_directories(d.path() / "dir");
  EXPECT_NE(message_of([&] { fopid::hosted::write_file_atomically(d.path() / "dir", "x"); }).find("it is a directory"),
            std::string::npos);
  ASSERT_EQ(::mkfifo((d.path() / "fifo").c_str(), 0600), 0);
  EXPECT_NE(message_of([&] { fopid::hosted::write_file_atomically(d.path() / "fifo", "x"); }).find("it is a FIFO"),
            std::string::npos);
  EXPECT_TRUE(fs::is_directory(d.path() / "dir"));
  EXPECT_TRUE(fs::is_fifo(d.path() / "fifo"));
  EXPECT_EQ(entries_in(d.path()), 2) << "no temporary left";
}

TEST(OutputSet, AFailingMemberLeavesEveryMemberAsItWas) {
  fopid::test::ScratchDir d("fopid_atomic_set");
  fopid::hosted::write_file_atomically(d.path() / "b1.json", "old json\n");
  fs::create_directories(d.path() / "b1.h");  // the header cannot be written
  fopid::hosted::OutputSet set;
  set.add(d.path() / "b1.json", "new json\n");
  set.add(d.path() / "b1.h", "new header\n");
  EXPECT_NE(message_of([&] { set.commit(); }).find("b1.h"), std::string::npos);
  EXPECT_EQ(slurp(d.path() / "b1.json"), "old json\n");
  EXPECT_EQ(entries_in(d.path()), 2) << "no temporary left";
}

TEST(OutputSet, AllMembersAppearTogether) {
  fopid::test::ScratchDir d("fopid_atomic_set_ok");
  fopid::hosted::OutputSet set;
  set.add(d.path() / "a.csv", "a\n");
  set.add(d.path() / "b.json", "b\n");
  set.commit();
  EXPECT_EQ(slurp(d.path() / "a.csv"), "a\n");
  EXPECT_EQ(slurp(d.path() / "b.json"), "b\n");
  EXPECT_EQ(entries_in(d.path()), 2);
}

TEST(AtomicFile, ATerminationSignalLeavesNoTemporary) {
  fopid::test::ScratchDir d("fopid_atomic_signal");
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      fopid::hosted::AtomicFile f(d.path() / "run.json");
      f.write("half of it");
      ::raise(sig);
      ::_exit(0);  // not reached when the signal ends the process
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the signal still ends the program";
    EXPECT_EQ(WTERMSIG(status), sig);
    EXPECT_EQ(entries_in(d.path()), 0) << "signal " << sig << " left a temporary";
  }
}
