// fopid-guest-init: PID 1 of the sandbox's guest, User-Mode Linux or QEMU (started by the init
// script that fopid-vcan-sandbox writes, which sets the environment and execs this; in QEMU the
// initramfs's fopid-guest-boot has mounted the host's files and chrooted first).
//
//   fopid-guest-init --backend uml|qemu --sandbox DIR --results DIR --script FILE --cwd DIR
//                    --iface vcan0 --module can.ko --module can-raw.ko ...
//
// Mounts /proc and /sys (UML; fopid-guest-boot did it in QEMU), loads the CAN modules, brings lo
// up, creates and raises the vcan interface, runs `sh FILE` with FOPID_CAN_IFACE,
// FOPID_RESULTS_DIR and FOPID_SANDBOX set to the backend, and powers the guest off. It does in
// one process what the shell did with nine (mount, 4 insmod, 3 ip, date): a process start costs
// about 0.1 s in UML and 12 ms in QEMU under TCG.
// The files in DIR are the sandbox's contract with the host side:
//   timing.env       t_guest_init, t_vcan_up, t_script_end appended (seconds since the epoch);
//                    UML shares the host's clock, so it writes them itself. A QEMU guest's clock
//                    starts from the emulated RTC (whole seconds): there each stamp is a console
//                    line "fopid-sandbox-mark NAME" that the host times when it reads it.
//   rc               the script's exit code, or 93 when provisioning failed
//   guest-error.txt  why provisioning failed
//   stdout.txt, stderr.txt  the script's output
#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <sys/mount.h>
#include <sys/reboot.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "common/hosted/guarded_main.hpp"
#include "hil/sandbox/kernel_module.hpp"
#include "hil/sandbox/net_link.hpp"

namespace {

constexpr int kProvisioningFailed = 93;

struct Options {
  std::string backend = "uml", sandbox_dir, results_dir, script, cwd, iface = "vcan0";
  std::vector<std::string> modules;
};

// PID 1 must never exit: the kernel would panic instead of powering off. Started anywhere else
// (by hand on a host, --help), it must never power the machine off.
[[noreturn]] void power_off(int rc = 0) {
  if (::getpid() != 1) std::exit(rc);
  ::sync();
  ::reboot(RB_POWER_OFF);
  for (;;) ::pause();
}

void write_file(const std::string& path, const std::string& text, bool append) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (append ? O_APPEND : O_TRUNC), 0644);
  if (fd < 0) return;
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n <= 0) break;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  ::close(fd);
}

void stamp(const Options& o, const char* name) {
  if (o.backend == "qemu") {
    std::printf("fopid-sandbox-mark %s\n", name);
    std::fflush(stdout);
    return;
  }
  timespec ts{};
  ::clock_gettime(CLOCK_REALTIME, &ts);
  char line[64];
  std::snprintf(line, sizeof line, "%s=%lld.%09ld\n", name, static_cast<long long>(ts.tv_sec), ts.tv_nsec);
  write_file(o.sandbox_dir + "/timing.env", line, true);
}

[[noreturn]] void fail(const Options& o, const std::string& why) {
  write_file(o.sandbox_dir + "/guest-error.txt", why + "\n", false);
  write_file(o.sandbox_dir + "/rc", std::to_string(kProvisioningFailed) + "\n", false);
  power_off();
}

void provision(const Options& o) {
  if (o.backend == "uml") {
    if (::mount("proc", "/proc", "proc", 0, nullptr) != 0) fail(o, std::string("mount /proc failed in the UML guest: ") + std::strerror(errno));
    if (::mount("sys", "/sys", "sysfs", 0, nullptr) != 0) fail(o, std::string("mount /sys failed in the UML guest: ") + std::strerror(errno));
    // Fresh tmpfs mounts keep the guest's /dev/shm and /run away from the host's (hostfs root).
    // Best effort: a host without these directories still gets a working sandbox.
    ::mount("tmpfs", "/dev/shm", "tmpfs", 0, nullptr);
    ::mount("tmpfs", "/run", "tmpfs", 0, nullptr);
  }
  std::string error;
  for (const auto& m : o.modules) {
    if (!fopid::hil::sandbox::load_kernel_module(m, error)) fail(o, error);
  }
  // The loopback is a courtesy for scripts; the sandbox works without it.
  fopid::hil::sandbox::set_link_up("lo", error);
  if (!fopid::hil::sandbox::create_vcan_up(o.iface, error)) fail(o, error);
}

int run_script(const Options& o) {
  const pid_t pid = ::fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    if (::chdir(o.cwd.c_str()) != 0 && ::chdir(o.results_dir.c_str()) != 0) _exit(127);
    ::setenv("FOPID_CAN_IFACE", o.iface.c_str(), 1);
    ::setenv("FOPID_RESULTS_DIR", o.results_dir.c_str(), 1);
    ::setenv("FOPID_SANDBOX", o.backend.c_str(), 1);
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = ::open((o.sandbox_dir + "/stdout.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open((o.sandbox_dir + "/stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0) _exit(127);
    ::dup2(in, 0);
    ::dup2(out, 1);
    ::dup2(err, 2);
    ::execl("/bin/sh", "sh", o.script.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return 127;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

static int program_main(int argc, char** argv) {
  Options o;
  CLI::App app{"fopid-guest-init: PID 1 of the fopid-vcan-sandbox guest (UML or QEMU)"};
  app.add_option("--backend", o.backend, "uml or qemu")->check(CLI::IsMember({"uml", "qemu"}));
  app.add_option("--sandbox", o.sandbox_dir, "sandbox directory (timing.env, rc, script output)")->required();
  app.add_option("--results", o.results_dir, "results directory given to the script")->required();
  app.add_option("--script", o.script, "POSIX sh script to run")->required();
  app.add_option("--cwd", o.cwd, "working directory of the script")->required();
  app.add_option("--iface", o.iface, "name of the vcan interface to create");
  app.add_option("--module", o.modules, "kernel module to load, in order (repeatable)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Only fopid-vcan-sandbox starts this; the host side reports the missing rc file.
    power_off(app.exit(e));
  }
  if (::getpid() != 1) {
    // It loads kernel modules and creates links: on a host that would change the host.
    std::fprintf(stderr, "fopid-guest-init: error: runs only as PID 1 of the fopid-vcan-sandbox guest\n");
    return 2;
  }
  stamp(o, "t_guest_init");
  provision(o);
  stamp(o, "t_vcan_up");
  const int rc = run_script(o);
  stamp(o, "t_script_end");
  write_file(o.sandbox_dir + "/rc", std::to_string(rc) + "\n", false);
  power_off();
}

int main(int argc, char** argv) {
  return fopid::hosted::guarded_main("fopid-guest-init", [&] { return program_main(argc, argv); });
}
