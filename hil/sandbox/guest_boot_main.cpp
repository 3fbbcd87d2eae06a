// fopid-guest-boot: /init of the sandbox's QEMU guest, the only program in the initramfs.
//
// The kernel starts it with the arguments after `--` on its command line:
//   /init RESULTS_DIR INIT_SCRIPT
// It loads the modules listed in /modules/order (virtio, 9p, overlay; appended to the initramfs
// by the sandbox from Debian's kernel package), mounts the host's root (9p tag `hostroot`,
// read-only) under an overlay whose upper layer is guest RAM, mounts the results folder (9p tag
// `results`, read-write) at its own host path, mounts proc, sys, dev, devpts, /dev/shm and /run,
// chroots into the overlay and execs `/bin/sh INIT_SCRIPT`: from there on the guest runs the
// host's own programs, and the script execs fopid-guest-init, which stays PID 1.
//
// Static: nothing of the host is reachable before the mounts. A failure prints one line
// starting "fopid-guest-boot: error:" on the console (the host reports it as "guest did not
// boot") and powers off; PID 1 must never exit, or the kernel panics instead.
#include <fcntl.h>
#include <sys/mount.h>
#include <sys/reboot.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "hil/sandbox/kernel_module.hpp"

namespace {

[[noreturn]] void power_off() {
  ::sync();
  ::reboot(RB_POWER_OFF);
  for (;;) ::pause();
}

[[noreturn]] void fail(const std::string& why) {
  std::fprintf(stderr, "fopid-guest-boot: error: %s\n", why.c_str());
  std::fflush(stderr);
  power_off();
}

std::string errno_text() { return std::strerror(errno); }

void make_dirs(const std::string& path) {
  for (std::size_t i = 1; i <= path.size(); ++i) {
    if (i == path.size() || path[i] == '/') {
      const std::string part = path.substr(0, i);
      if (::mkdir(part.c_str(), 0755) != 0 && errno != EEXIST) fail("mkdir " + part + ": " + errno_text());
    }
  }
}

void mount_or_fail(const char* source, const std::string& target, const char* type, unsigned long flags,
                   const std::string& options) {
  make_dirs(target);
  if (::mount(source, target.c_str(), type, flags, options.empty() ? nullptr : options.c_str()) != 0) {
    fail(std::string("mount ") + type + " " + source + " on " + target + " (" + options + "): " + errno_text());
  }
}

// stdin, stdout and stderr on the serial console: the initramfs has no /dev/console node, so
// the kernel started us without them.
void open_console() {
  const int fd = ::open("/dev/console", O_RDWR);
  if (fd < 0) return;
  for (int k = 0; k < 3; ++k) ::dup2(fd, k);
  if (fd > 2) ::close(fd);
}

void load_boot_modules() {
  std::FILE* order = std::fopen("/modules/order", "r");
  if (order == nullptr) fail("/modules/order missing from the initramfs: " + errno_text());
  char line[256];
  std::string error;
  while (std::fgets(line, sizeof line, order) != nullptr) {
    std::string name(line);
    while (!name.empty() && (name.back() == '\n' || name.back() == '\r')) name.pop_back();
    if (name.empty()) continue;
    if (!fopid::hil::sandbox::load_kernel_module("/modules/" + name, error)) fail(error);
  }
  std::fclose(order);
}

}  // namespace

int main(int argc, char** argv) {
  make_dirs("/dev");
  if (::mount("devtmpfs", "/dev", "devtmpfs", 0, nullptr) == 0) open_console();
  if (argc != 3) fail("expected the results folder and the init script after '--' on the kernel command line");
  const std::string results = argv[1];
  const std::string init_script = argv[2];
  if (results.empty() || results.front() != '/') fail("the results folder must be an absolute path: '" + results + "'");

  load_boot_modules();
  // cache=loose: the lower layer is read-only for the guest's lifetime, so the guest may keep
  // what it read (program starts read many small files). The results share is shared with the
  // host while both run: cache=mmap keeps only what mmap needs.
  mount_or_fail("hostroot", "/lower", "9p", MS_RDONLY, "trans=virtio,version=9p2000.L,msize=512000,cache=loose");
  mount_or_fail("tmpfs", "/rw", "tmpfs", 0, "mode=0755");
  make_dirs("/rw/upper");
  make_dirs("/rw/work");
  mount_or_fail("overlay", "/root", "overlay", 0, "lowerdir=/lower,upperdir=/rw/upper,workdir=/rw/work");
  mount_or_fail("results", "/root" + results, "9p", 0, "trans=virtio,version=9p2000.L,msize=512000,cache=mmap");
  mount_or_fail("proc", "/root/proc", "proc", 0, "");
  mount_or_fail("sys", "/root/sys", "sysfs", 0, "");
  mount_or_fail("devtmpfs", "/root/dev", "devtmpfs", 0, "");
  mount_or_fail("devpts", "/root/dev/pts", "devpts", 0, "");
  mount_or_fail("tmpfs", "/root/dev/shm", "tmpfs", 0, "");
  mount_or_fail("tmpfs", "/root/run", "tmpfs", 0, "");
  if (::chroot("/root") != 0 || ::chdir("/") != 0) fail("chroot into the host's root: " + errno_text());
  ::execl("/bin/sh", "sh", init_script.c_str(), static_cast<char*>(nullptr));
  fail("exec /bin/sh " + init_script + ": " + errno_text());
}
