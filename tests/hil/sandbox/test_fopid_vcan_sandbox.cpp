// The sandbox gives scripts a working vcan: frames sent by can-utils and by the harness's own
// SocketCAN code are recorded by candump -L inside it, and the host checks the logs afterwards.
#include <cpuid.h>
#include <gtest/gtest.h>

#include <algorithm>

#include <filesystem>
#include <initializer_list>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "hil/can/candump_log.hpp"
#include "tests/hil/support/run_command.hpp"

namespace {

using fopid::hil::LoggedFrame;
using namespace fopid::hil::test;

const std::string kBin = std::string(FOPID_BINARY_DIR) + "/bin";
const std::string kSandbox = kBin + "/fopid-vcan-sandbox";

// The sandbox failed with its exit code `code` and said each of `phrases` on stderr.
void expect_failure(const CommandResult& r, int code, std::initializer_list<const char*> phrases) {
  EXPECT_EQ(r.exit_code, code) << r.err;
  for (const char* phrase : phrases) EXPECT_NE(r.err.find(phrase), std::string::npos) << phrase << " not in: " << r.err;
}

std::vector<LoggedFrame> parse_log(const std::string& path) {
  std::vector<LoggedFrame> frames;
  std::istringstream in(read_text(path));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::string error;
    auto f = fopid::hil::parse_candump_line(line, error);
    EXPECT_TRUE(f.has_value()) << path << ": " << error << " in '" << line << "'";
    if (f) frames.push_back(*f);
  }
  return frames;
}

// timing.env: t_* are seconds since the epoch; backend=, qemu_accel=, passed_over_*= are words.
std::map<std::string, std::string> read_env(const std::string& path) {
  std::map<std::string, std::string> t;
  std::istringstream in(read_text(path));
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) t[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return t;
}

std::map<std::string, double> read_timing(const std::string& path) {
  std::map<std::string, double> t;
  for (const auto& [k, v] : read_env(path)) {
    if (k.rfind("t_", 0) == 0) t[k] = std::stod(v);
  }
  return t;
}

TEST(VcanSandbox, CandumpRecordsFramesFromCanUtilsAndFromOwnSocketCode) {
  const std::string dir = fresh_results_dir("sandbox_frames");
  // cangen -D i: the payload is a little-endian counter from 0; -g 1: 1 ms gap.
  const std::string script =
      "set -e\n"
      "cd \"$FOPID_RESULTS_DIR\"\n"
      "candump -L \"$FOPID_CAN_IFACE\" > candump.log &\n"
      "dump=$!\n"
      "'" + kBin + "/fopid-can-probe' recv --iface \"$FOPID_CAN_IFACE\" --count 31 --out probe.log --timeout-ms 5000 &\n"
      "probe=$!\n"
      "sleep 0.3\n"
      "cansend \"$FOPID_CAN_IFACE\" 123#DEADBEEF\n"
      "cangen \"$FOPID_CAN_IFACE\" -n 10 -I 321 -L 8 -D i -g 1\n"
      "'" + kBin + "/fopid-can-probe' send --iface \"$FOPID_CAN_IFACE\" --id 0x1A5 --count 20 --interval-us 500\n"
      "wait $probe\n"
      "sleep 0.1\n"
      "kill -INT $dump\n"
      "wait $dump || true\n"
      "echo \"iface=$FOPID_CAN_IFACE sandbox=$FOPID_SANDBOX\"\n";
  write_text(dir + "/script.sh", script);
  const auto r = run_sandboxed(kSandbox, dir);
  ASSERT_EQ(r.exit_code, 0) << "stdout:\n" << r.out << "\nstderr:\n" << r.err;
  EXPECT_NE(r.out.find("iface="), std::string::npos) << r.out;

  const auto dumped = parse_log(dir + "/candump.log");
  ASSERT_EQ(dumped.size(), 31u) << read_text(dir + "/candump.log");
  EXPECT_EQ(dumped[0].frame.id, 0x123u);
  ASSERT_EQ(dumped[0].frame.dlc, 4u);
  EXPECT_EQ(dumped[0].frame.data[0], 0xDE);
  EXPECT_EQ(dumped[0].frame.data[3], 0xEF);
  for (unsigned k = 0; k < 10; ++k) {
    const auto& f = dumped[1 + k].frame;
    EXPECT_EQ(f.id, 0x321u);
    ASSERT_EQ(f.dlc, 8u);
    EXPECT_EQ(f.data[0], k) << "cangen frame " << k;
    for (unsigned b = 1; b < 8; ++b) EXPECT_EQ(f.data[b], 0u) << "cangen frame " << k << " byte " << b;
  }
  for (unsigned k = 0; k < 20; ++k) {
    const auto& f = dumped[11 + k].frame;
    EXPECT_EQ(f.id, 0x1A5u);
    ASSERT_EQ(f.dlc, 8u);
    EXPECT_EQ(f.data[0], k) << "probe frame " << k;
    EXPECT_EQ(f.data[4], static_cast<std::uint8_t>(~k));
  }
  for (std::size_t i = 1; i < dumped.size(); ++i) EXPECT_GE(dumped[i].time_us, dumped[i - 1].time_us);

  // The harness's receiver saw the same 31 frames in the same order.
  const auto probed = parse_log(dir + "/probe.log");
  ASSERT_EQ(probed.size(), dumped.size());
  for (std::size_t i = 0; i < probed.size(); ++i) {
    EXPECT_EQ(probed[i].frame.id, dumped[i].frame.id) << i;
    EXPECT_EQ(probed[i].frame.data[0], dumped[i].frame.data[0]) << i;
  }

  const auto t = read_timing(dir + "/sandbox/timing.env");
  ASSERT_TRUE(t.count("t_start") && t.count("t_vcan_up") && t.count("t_end"));
  const double boot_to_test_s = t.at("t_vcan_up") - t.at("t_start");
  EXPECT_GT(boot_to_test_s, 0.0);
  RecordProperty("boot_to_test_ms", static_cast<int>(boot_to_test_s * 1000.0));
}

TEST(VcanSandbox, ScriptExitCodeAndOutputComeBack) {
  const std::string dir = results_dir_with_script(
      "sandbox_exit",
      "ip link show \"$FOPID_CAN_IFACE\" | grep -q 'link/can' || exit 3\n"
      "ip link show \"$FOPID_CAN_IFACE\" | grep -q '[<,]UP[,>]' || exit 4\n"
      "echo to-stdout; echo to-stderr >&2; exit 7\n");
  const auto r = run_sandboxed(kSandbox, dir);
  EXPECT_EQ(r.exit_code, 7) << r.err;
  EXPECT_EQ(r.out, "to-stdout\n");
  EXPECT_NE(r.err.find("to-stderr"), std::string::npos);
}

TEST(VcanSandbox, KernelThatDoesNotBootIsAClearFailure) {
  const std::string dir = results_dir_with_script("sandbox_noboot", "exit 0\n");
  // /bin/false stands in for a UML kernel that dies at once.
  const auto r = run_sandboxed(kSandbox, dir, "--mode uml", "FOPID_UML_KERNEL=/bin/false");
  expect_failure(r, 92, {"UML guest did not boot"});
}

// The XSAVE probe, against an independent computation of the same size: the end of the highest
// state component the OS enabled in XCR0 (CPUID 0xD sub-leaf i: EAX size, EBX offset), and at
// least the legacy area plus the XSAVE header (512 + 64 bytes).
TEST(VcanSandbox, XsaveProbeReportsTheEnabledStateSize) {
  const auto r = run_command("'" + kBin + "/fopid-xsave-probe' --max-bytes 1000000", kBin);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const unsigned long reported = std::stoul(r.out);
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  __get_cpuid(1, &eax, &ebx, &ecx, &edx);
  const bool osxsave = (ecx & bit_OSXSAVE) != 0;
  if (!osxsave) {
    EXPECT_EQ(reported, 0u);
    return;
  }
  unsigned xcr0_lo = 0, xcr0_hi = 0;
  __asm__ volatile("xgetbv" : "=a"(xcr0_lo), "=d"(xcr0_hi) : "c"(0));
  const unsigned long long xcr0 = (static_cast<unsigned long long>(xcr0_hi) << 32) | xcr0_lo;
  unsigned long expected = 512 + 64;
  for (unsigned i = 2; i < 63; ++i) {
    if (((xcr0 >> i) & 1u) == 0) continue;
    __get_cpuid_count(0xD, i, &eax, &ebx, &ecx, &edx);
    expected = std::max<unsigned long>(expected, static_cast<unsigned long>(ebx) + eax);
  }
  EXPECT_EQ(reported, expected);
  // Over the limit: exit 1, same size printed; bad limit: exit 2.
  const auto over = run_command("'" + kBin + "/fopid-xsave-probe' --max-bytes 0", kBin);
  EXPECT_EQ(over.exit_code, 1);
  EXPECT_EQ(std::stoul(over.out), expected);
  const auto bad = run_command("'" + kBin + "/fopid-xsave-probe' --max-bytes -5", kBin);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(bad.out.empty());
  EXPECT_NE(bad.err.find("--max-bytes"), std::string::npos) << bad.err;
}

// Where the probe says UML would panic (simulated with a limit of 0 bytes), auto goes on to
// QEMU and says why it passed over each backend, on stderr and in timing.env.
TEST(VcanSandbox, AutoPassesOverUmlWhenTheProbeSaysItWouldPanic) {
  const std::string dir = results_dir_with_script("sandbox_auto_xsave", "echo \"sandbox=$FOPID_SANDBOX\"\n");
  const auto r = run_sandboxed(kSandbox, dir, "--mode auto", "FOPID_UML_XSAVE_LIMIT=0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto env = read_env(dir + "/sandbox/timing.env");
  if (env.at("backend") == "host") {
    EXPECT_EQ(r.out, "sandbox=host\n");  // this host's kernel has vcan: the first choice works
    return;
  }
  EXPECT_EQ(env.at("backend"), "qemu");
  EXPECT_EQ(r.out, "sandbox=qemu\n");
  ASSERT_TRUE(env.count("passed_over_host") && env.count("passed_over_uml")) << read_text(dir + "/sandbox/timing.env");
  EXPECT_NE(env.at("passed_over_uml").find("XSAVE area is"), std::string::npos) << env.at("passed_over_uml");
  EXPECT_NE(r.err.find("fopid-vcan-sandbox: backend qemu"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("passed over uml: this CPU's XSAVE area is"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("passed over host: 'ip link add type vcan' failed"), std::string::npos) << r.err;
  const auto t = read_timing(dir + "/sandbox/timing.env");
  EXPECT_GT(t.at("t_vcan_up"), t.at("t_start"));
  EXPECT_GT(t.at("t_script_end"), t.at("t_vcan_up"));
  EXPECT_GE(t.at("t_end"), t.at("t_script_end"));
}

TEST(VcanSandbox, NoWorkingBackendFailsWith91AndOneLinePerBackend) {
  const std::string dir = results_dir_with_script("sandbox_none", "exit 0\n");
  const auto r = run_sandboxed(kSandbox, dir, "--mode auto", "FOPID_UML_KERNEL=/nonexistent/linux.uml FOPID_QEMU=/nonexistent/qemu-system-x86_64");
  if (r.exit_code == 0) {
    EXPECT_EQ(read_env(dir + "/sandbox/timing.env").at("backend"), "host");  // a kernel with vcan
    return;
  }
  EXPECT_EQ(r.exit_code, 91) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("no way to get a vcan interface:\n  host: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\n  uml: no User-Mode Linux kernel at '/nonexistent/linux.uml'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\n  qemu: '/nonexistent/qemu-system-x86_64' not found"), std::string::npos) << r.err;
}

// --- the QEMU backend, asked for by name ---------------------------------------------------

TEST(VcanSandboxQemu, RunsTheScriptWithVcanAndReportsBackend) {
  const std::string dir = results_dir_with_script(
      "sandbox_qemu_exit",
      "ip link show \"$FOPID_CAN_IFACE\" | grep -q 'link/can' || exit 3\n"
      "ip link show \"$FOPID_CAN_IFACE\" | grep -q '[<,]UP[,>]' || exit 4\n"
      "echo \"$FOPID_SANDBOX $FOPID_CAN_IFACE\" > \"$FOPID_RESULTS_DIR/seen.txt\"\n"
      "echo to-stdout; echo to-stderr >&2; exit 7\n");
  const auto r = run_sandboxed(kSandbox, dir, "--mode qemu");
  EXPECT_EQ(r.exit_code, 7) << r.err;
  EXPECT_EQ(r.out, "to-stdout\n");
  EXPECT_NE(r.err.find("to-stderr"), std::string::npos);
  EXPECT_EQ(read_text(dir + "/seen.txt"), "qemu vcan0\n");
  const auto env = read_env(dir + "/sandbox/timing.env");
  EXPECT_EQ(env.at("backend"), "qemu");
  EXPECT_TRUE(env.at("qemu_accel") == "tcg" || env.at("qemu_accel") == "kvm") << env.at("qemu_accel");
  const auto t = read_timing(dir + "/sandbox/timing.env");
  const double boot_to_vcan_s = t.at("t_vcan_up") - t.at("t_start");
  EXPECT_GT(boot_to_vcan_s, 0.0);
  EXPECT_GT(t.at("t_script_end"), t.at("t_vcan_up"));
  RecordProperty("boot_to_vcan_ms", static_cast<int>(boot_to_vcan_s * 1000.0));
}

// A copy of the prepared guest kernel directory, with one file replaced.
std::string fake_kernel_dir(const std::string& dir, const std::string& replace, const std::string& content) {
  const auto real_dir = run_command("'" + kBin + "/fopid-guest-kernel' dir", kBin);
  EXPECT_EQ(real_dir.exit_code, 0) << real_dir.err;
  const std::filesystem::path real = real_dir.out.substr(0, real_dir.out.find('\n'));
  const std::filesystem::path fake = std::filesystem::path(dir) / "kernel";
  std::filesystem::create_directories(fake / "can");
  for (const char* f : {"VERSION", "vmlinux", "boot-modules.cpio", "can/order"}) {
    if (replace != f) std::filesystem::create_symlink(real / f, fake / f);
  }
  std::istringstream order(read_text((real / "can/order").string()));
  std::string m;
  while (std::getline(order, m)) {
    if ("can/" + m != replace) std::filesystem::create_symlink(real / "can" / m, fake / "can" / m);
  }
  write_text((fake / replace).string(), content);
  return fake.string();
}

TEST(VcanSandboxQemu, KernelThatDoesNotBootIsAClearFailure) {
  const std::string dir = results_dir_with_script("sandbox_qemu_noboot", "exit 0\n");
  const std::string k = fake_kernel_dir(dir, "vmlinux", "not a kernel\n");
  const auto r = run_sandboxed(kSandbox, dir, "--mode qemu --timeout 60", "FOPID_QEMU_KERNEL_DIR='" + k + "'");
  expect_failure(r, 92, {"QEMU guest did not boot"});
}

TEST(VcanSandboxQemu, ModuleTheGuestKernelRejectsIsAClearFailure) {
  const std::string dir = results_dir_with_script("sandbox_qemu_badmodule", "exit 0\n");
  const std::string k = fake_kernel_dir(dir, "can/vcan.ko", "not a kernel module\n");
  const auto r = run_sandboxed(kSandbox, dir, "--mode qemu", "FOPID_QEMU_KERNEL_DIR='" + k + "'");
  expect_failure(r, 93, {"vcan could not be provisioned in the QEMU guest", "vcan.ko"});
}

TEST(VcanSandboxQemu, UnpreparedGuestKernelIsAClearFailure) {
  const std::string dir = results_dir_with_script("sandbox_qemu_nokernel", "exit 0\n");
  const auto r = run_sandboxed(kSandbox, dir, "--mode qemu", "FOPID_QEMU_KERNEL_DIR='" + dir + "/none'");
  expect_failure(r, 91, {"qemu: the guest kernel is not prepared", "fopid-guest-kernel install"});
}

TEST(VcanSandbox, UmlModuleTheGuestKernelRejectsIsAClearFailure) {
  const std::string dir = results_dir_with_script("sandbox_badmodule", "exit 0\n");
  // A module tree like Debian's, whose vcan.ko is not a module: the guest init must say so.
  std::string version;
  for (const auto& e : std::filesystem::directory_iterator("/usr/lib/uml/modules")) version = e.path().filename().string();
  ASSERT_FALSE(version.empty());
  const std::filesystem::path real = "/usr/lib/uml/modules/" + version + "/kernel";
  const std::filesystem::path fake = std::filesystem::path(dir) / "modules" / version / "kernel";
  for (const char* m : {"net/can/can.ko", "net/can/can-raw.ko", "drivers/net/can/dev/can-dev.ko"}) {
    std::filesystem::create_directories((fake / m).parent_path());
    std::filesystem::copy_file(real / m, fake / m);
  }
  write_text((fake / "drivers/net/can/vcan.ko").string(), "not a kernel module\n");
  const auto r = run_sandboxed(kSandbox, dir, "--mode uml", "FOPID_UML_MODULES='" + dir + "/modules'");
  if (run_command("'" + kBin + "/fopid-xsave-probe'", kBin).exit_code == 1) {
    // On this CPU UML 6.1 panics before any module loads: the defined outcome is exit 92, after
    // a warning that names the cause.
    expect_failure(r, 92, {"XSAVE area is"});
    return;
  }
  expect_failure(r, 93, {"vcan could not be provisioned", "vcan.ko"});
}

TEST(VcanSandbox, MissingUmlKernelIsAClearFailure) {
  const std::string dir = results_dir_with_script("sandbox_nokernel", "exit 0\n");
  const auto r = run_sandboxed(kSandbox, dir, "--mode uml", "FOPID_UML_KERNEL=/nonexistent/linux.uml");
  expect_failure(r, 91, {"user-mode-linux"});
}

TEST(VcanSandbox, BadUsageIsAClearFailure) {
  const std::string dir = fresh_results_dir("sandbox_usage");
  const auto r = run_command("'" + kSandbox + "' --mode sideways --results '" + dir + "' /dev/null", dir);
  expect_failure(r, 90, {"--mode must be"});
}

}  // namespace
