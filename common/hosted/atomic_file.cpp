#include "common/hosted/atomic_file.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <system_error>
#include <utility>

#include "common/hosted/error_text.hpp"

namespace fopid::hosted {

namespace fs = std::filesystem;

fs::path temporary_beside(const fs::path& target) {
  // pid + per-process counter: unique among concurrent writers without any randomness
  static std::atomic<unsigned> counter{0};
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  return dir / fmt::format(".{}.tmp.{}.{}", target.filename().string(), ::getpid(), counter++);
}

void publish(const fs::path& temporary, const fs::path& target) {
  std::error_code ec;
  fs::rename(temporary, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw FileError("cannot replace '" + target.string() + "': " + ec.message());
  }
}

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)), tmp_(temporary_beside(target_)) {
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (f_ == nullptr) throw FileError("cannot write '" + target_.string() + "' (directory not writable?)");
}

AtomicFile::~AtomicFile() {
  if (f_ == nullptr) return;
  std::fclose(f_);
  std::error_code ec;
  fs::remove(tmp_, ec);
}

void AtomicFile::write(std::string_view text) {
  if (std::fwrite(text.data(), 1, text.size(), f_) != text.size()) failed_ = true;
}

void AtomicFile::commit() {
  const bool flushed = !failed_ && std::ferror(f_) == 0 && std::fflush(f_) == 0 && ::fsync(::fileno(f_)) == 0;
  const bool closed = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!flushed || !closed) {
    std::error_code ec;
    fs::remove(tmp_, ec);
    throw FileError("cannot write '" + target_.string() + "' (disk full?)");
  }
  publish(tmp_, target_);
}

void write_file_atomically(const fs::path& target, std::string_view content) {
  AtomicFile f(target);
  f.write(content);
  f.commit();
}

bool write_file_atomically(const fs::path& target, std::string_view content, std::string& error) {
  return as_error_text<FileError>(error, [&] { write_file_atomically(target, content); });
}

}  // namespace fopid::hosted
