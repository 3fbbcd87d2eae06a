#pragma once
// Outputs are never half-written: content goes to a temporary file in the target's folder, is
// flushed, fsync'ed and closed, then renamed over the target (rename is atomic within one file
// system). A reader sees the old file or the whole new one; a failed write leaves the old one.
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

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

 private:
  std::filesystem::path target_;
  std::filesystem::path tmp_;
  std::FILE* f_ = nullptr;
  bool failed_ = false;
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
