#include "common/hosted/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <memory>
#include <system_error>
#include <utility>

#include "common/hosted/error_text.hpp"

namespace fopid::hosted {

namespace fs = std::filesystem;

namespace {

// Temporaries that a termination signal must not leave behind. A fixed table of fixed buffers:
// the handler may only call async-signal-safe functions (unlink, signal, raise).
constexpr int kSlots = 32;
struct Slot {
  char path[4096];
  volatile std::sig_atomic_t used;
};
Slot g_slots[kSlots];
std::atomic<bool> g_handlers_installed{false};

extern "C" void remove_temporaries_and_die(int sig) {
  for (auto& s : g_slots) {
    if (s.used != 0) ::unlink(s.path);
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void install_handlers_once() {
  if (g_handlers_installed.exchange(true)) return;
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) != 0) continue;
    // A program with its own handler (fopid-bus-record, fopid-ctrl) ends cleanly by itself, and
    // an ignored signal stays ignored.
    if (old.sa_handler != SIG_DFL || (old.sa_flags & SA_SIGINFO) != 0) continue;
    struct sigaction sa {};
    sa.sa_handler = remove_temporaries_and_die;
    sigemptyset(&sa.sa_mask);
    ::sigaction(sig, &sa, nullptr);
  }
}

int register_temporary(const fs::path& p) {
  install_handlers_once();
  const std::string s = p.string();
  if (s.size() >= sizeof(Slot::path)) return -1;
  for (int i = 0; i < kSlots; ++i) {
    if (g_slots[i].used != 0) continue;
    std::memcpy(g_slots[i].path, s.c_str(), s.size() + 1);
    g_slots[i].used = 1;
    return i;
  }
  return -1;  // more than kSlots open at once: still written, only not cleaned up on a signal
}

void unregister_temporary(int& slot) {
  if (slot >= 0) g_slots[slot].used = 0;
  slot = -1;
}

// The process's own descriptors: the shell set them up, so they are written as they are.
bool names_own_descriptor(const std::string& p) {
  return p == "/dev/stdout" || p == "/dev/stderr" || p.rfind("/dev/fd/", 0) == 0 || p.rfind("/proc/self/fd/", 0) == 0;
}

const char* kind_of(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISSOCK(m)) return "a socket";
  if (S_ISBLK(m)) return "a block device";
  return "not a regular file";
}

// Follows symbolic links without requiring the last one to resolve: a dangling link names the
// file to create.
fs::path follow_links(const fs::path& target) {
  fs::path p = target;
  for (int depth = 0; depth < 40; ++depth) {
    std::error_code ec;
    if (!fs::is_symlink(p, ec)) return p;
    const fs::path next = fs::read_symlink(p, ec);
    if (ec) throw FileError("cannot write '" + target.string() + "': cannot read the link '" + p.string() + "': " + ec.message());
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
  throw FileError("cannot write '" + target.string() + "': more than 40 symbolic links");
}

}  // namespace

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

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  const std::string name = target_.string();
  if (name.empty()) throw FileError("cannot write '': empty file name");
  struct stat st {};
  const bool exists = ::stat(name.c_str(), &st) == 0;
  if (!exists && errno != ENOENT) throw FileError("cannot write '" + name + "': " + std::strerror(errno));
  if (names_own_descriptor(name) || (exists && S_ISCHR(st.st_mode))) {
    in_place_ = true;
    f_ = std::fopen(name.c_str(), "wb");
    if (f_ == nullptr) throw FileError("cannot write '" + name + "': " + std::strerror(errno));
    return;
  }
  if (exists && !S_ISREG(st.st_mode)) throw FileError("cannot write '" + name + "': it is " + kind_of(st.st_mode));
  resolved_ = follow_links(target_);
  tmp_ = temporary_beside(resolved_);
  const mode_t mode = exists ? (st.st_mode & 07777) : 0666;
  // O_EXCL: never write through something planted at the temporary's name.
  const int fd = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
  if (fd < 0) throw FileError("cannot write '" + name + "': " + std::strerror(errno) + " (creating a file in '" +
                              tmp_.parent_path().string() + "')");
  // The kept mode must not depend on the umask: an existing 0600 file stays 0600, 0755 stays 0755.
  if (exists) (void)::fchmod(fd, mode);
  tmp_live_ = true;
  slot_ = register_temporary(tmp_);
  f_ = ::fdopen(fd, "wb");
  if (f_ == nullptr) {
    ::close(fd);
    drop_temporary();
    throw FileError("cannot write '" + name + "': out of memory");
  }
}

void AtomicFile::drop_temporary() {
  if (tmp_live_) {
    std::error_code ec;
    fs::remove(tmp_, ec);
    tmp_live_ = false;
  }
  unregister_temporary(slot_);
}

AtomicFile::~AtomicFile() {
  if (f_ != nullptr) std::fclose(f_);
  drop_temporary();
}

void AtomicFile::write(std::string_view text) {
  if (std::fwrite(text.data(), 1, text.size(), f_) != text.size()) failed_ = true;
}

void AtomicFile::prepare() {
  bool ok = !failed_ && std::ferror(f_) == 0 && std::fflush(f_) == 0;
  // A terminal or pipe cannot be fsync'ed (EINVAL); that is no write error.
  if (ok && ::fsync(::fileno(f_)) != 0 && !(in_place_ && (errno == EINVAL || errno == EROFS || errno == ENOTSUP))) ok = false;
  const int saved = errno;
  const bool closed = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!ok || !closed) {
    drop_temporary();
    throw FileError("cannot write '" + target_.string() + "': " + std::strerror(ok ? errno : saved));
  }
}

void AtomicFile::publish_prepared() {
  if (in_place_) return;
  std::error_code ec;
  fs::rename(tmp_, resolved_, ec);
  if (ec) {
    drop_temporary();
    throw FileError("cannot replace '" + target_.string() + "'" +
                    (resolved_ == target_ ? std::string() : " (the link's target '" + resolved_.string() + "')") + ": " +
                    ec.message());
  }
  tmp_live_ = false;
  unregister_temporary(slot_);
}

void AtomicFile::commit() {
  prepare();
  publish_prepared();
}

void OutputSet::add(fs::path target, std::string content) { members_.emplace_back(std::move(target), std::move(content)); }

void OutputSet::commit() {
  std::vector<std::unique_ptr<AtomicFile>> files;
  files.reserve(members_.size());
  // Every member complete on disk before any is published; a failure here removes them all.
  for (const auto& [target, content] : members_) {
    files.push_back(std::make_unique<AtomicFile>(target));
    files.back()->write(content);
    files.back()->prepare();
  }
  sigset_t block, old;
  sigemptyset(&block);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&block, sig);
  ::sigprocmask(SIG_BLOCK, &block, &old);
  std::string error;
  for (auto& f : files) {
    // Renames within one folder fail only when the folder changes under us; the rest still go.
    try {
      f->publish_prepared();
    } catch (const FileError& e) {
      if (error.empty()) error = e.what();
    }
  }
  ::sigprocmask(SIG_SETMASK, &old, nullptr);
  if (!error.empty()) throw FileError(error);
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
