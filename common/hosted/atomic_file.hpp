#pragma once
// Outputs are never half-written, and they respect what is already at the path:
//   - nothing there, or a regular file: the content goes to a temporary file in the target's
//     folder, is flushed, fsync'ed and closed, then renamed over the target (atomic within one
//     file system). A reader sees the old file or the whole new one; a failed write leaves the
//     old one. A replaced file keeps its permission bits.
//   - a symbolic link: followed (up to 40 links); the file it names is written as above and the
//     link stays a link.
//   - a character device (/dev/null, a terminal) and the process's own descriptors (/dev/stdout,
//     /dev/stderr, /dev/fd/N, /proc/self/fd/N, whatever they are): written in place, as a shell
//     redirection would; there is nothing to replace atomically.
//   - a directory, FIFO, socket or block device: refused with a FileError saying what it is.
// A temporary file is removed on every failure, and on SIGINT, SIGTERM or SIGHUP in a program
// that leaves those signals at their default action (the signal then ends the program as usual).
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fopid::hosted {

struct FileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A file written in pieces (a bus log): write() as data comes, commit() at the end. Destroyed
// without commit(), it removes the temporary and the target stays as it was.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);  // throws FileError naming the target
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  // The stream, for callers that format into it directly (fputs, setvbuf before the first write).
  std::FILE* stream() { return f_; }
  void write(std::string_view text);
  void commit();  // throws FileError naming the target

  // For OutputSet: flush and close now, rename later with publish_prepared().
  void prepare();
  void publish_prepared();
  bool in_place() const { return in_place_; }

 private:
  void drop_temporary();
  std::filesystem::path target_;    // as the caller named it, for messages
  std::filesystem::path resolved_;  // the file that is replaced (links followed)
  std::filesystem::path tmp_;
  std::FILE* f_ = nullptr;
  bool in_place_ = false;
  bool tmp_live_ = false;  // the temporary exists and is ours to remove
  bool failed_ = false;
  int slot_ = -1;  // in the temporaries' registry
};

// Several files that appear together or not at all (emit's header and JSON, tune's front and run
// record): every member is written and flushed first, then all are renamed with the termination
// signals blocked, so neither a write error nor Ctrl-C leaves a new member beside an old one.
class OutputSet {
 public:
  void add(std::filesystem::path target, std::string content);
  void commit();  // throws FileError naming the member that failed; then no member was replaced

 private:
  std::vector<std::pair<std::filesystem::path, std::string>> members_;
};

// Throws FileError naming the target.
void write_file_atomically(const std::filesystem::path& target, std::string_view content);
// The same for callers that report errors as text: false and the message in `error`.
bool write_file_atomically(const std::filesystem::path& target, std::string_view content, std::string& error);

// For a file another program writes (gnuplot's image): a temporary name beside the target, and
// the rename that publishes it (throws FileError; the temporary is removed on failure).
std::filesystem::path temporary_beside(const std::filesystem::path& target);
void publish(const std::filesystem::path& temporary, const std::filesystem::path& target);

}  // namespace fopid::hosted
