// The sandbox gives scripts a working vcan: frames sent by can-utils and by the harness's own
// SocketCAN code are recorded by candump -L inside it, and the host checks the logs afterwards.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "hil/can/candump_log.hpp"
#include "tests/hil/support/run_command.hpp"

namespace {

using fopid::hil::LoggedFrame;
using fopid::hil::test::fresh_results_dir;
using fopid::hil::test::read_text;
using fopid::hil::test::run_command;
using fopid::hil::test::write_text;

const std::string kBin = std::string(FOPID_BINARY_DIR) + "/bin";
const std::string kSandbox = kBin + "/fopid-vcan-sandbox";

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

std::map<std::string, double> read_timing(const std::string& path) {
  std::map<std::string, double> t;
  std::istringstream in(read_text(path));
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) t[line.substr(0, eq)] = std::stod(line.substr(eq + 1));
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
  const auto r = run_command("'" + kSandbox + "' --results '" + dir + "' '" + dir + "/script.sh'", dir);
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
  const std::string dir = fresh_results_dir("sandbox_exit");
  write_text(dir + "/script.sh",
             "ip link show \"$FOPID_CAN_IFACE\" | grep -q 'link/can' || exit 3\n"
             "ip link show \"$FOPID_CAN_IFACE\" | grep -q '[<,]UP[,>]' || exit 4\n"
             "echo to-stdout; echo to-stderr >&2; exit 7\n");
  const auto r = run_command("'" + kSandbox + "' --results '" + dir + "' '" + dir + "/script.sh'", dir);
  EXPECT_EQ(r.exit_code, 7) << r.err;
  EXPECT_EQ(r.out, "to-stdout\n");
  EXPECT_NE(r.err.find("to-stderr"), std::string::npos);
}

TEST(VcanSandbox, KernelThatDoesNotBootIsAClearFailure) {
  const std::string dir = fresh_results_dir("sandbox_noboot");
  write_text(dir + "/script.sh", "exit 0\n");
  // /bin/false stands in for a UML kernel that dies at once.
  const auto r = run_command("FOPID_UML_KERNEL=/bin/false '" + kSandbox + "' --mode uml --results '" + dir +
                                 "' '" + dir + "/script.sh'",
                             dir);
  EXPECT_EQ(r.exit_code, 92);
  EXPECT_NE(r.err.find("UML guest did not boot"), std::string::npos) << r.err;
}

TEST(VcanSandbox, ModuleTheGuestKernelRejectsIsAClearFailure) {
  const std::string dir = fresh_results_dir("sandbox_badmodule");
  write_text(dir + "/script.sh", "exit 0\n");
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
  const auto r = run_command("FOPID_UML_MODULES='" + dir + "/modules' '" + kSandbox + "' --mode uml --results '" + dir +
                                 "' '" + dir + "/script.sh'",
                             dir);
  EXPECT_EQ(r.exit_code, 93) << r.err;
  EXPECT_NE(r.err.find("vcan could not be provisioned"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("vcan.ko"), std::string::npos) << r.err;
}

TEST(VcanSandbox, MissingUmlKernelIsAClearFailure) {
  const std::string dir = fresh_results_dir("sandbox_nokernel");
  write_text(dir + "/script.sh", "exit 0\n");
  const auto r = run_command("FOPID_UML_KERNEL=/nonexistent/linux.uml '" + kSandbox + "' --mode uml --results '" +
                                 dir + "' '" + dir + "/script.sh'",
                             dir);
  EXPECT_EQ(r.exit_code, 91);
  EXPECT_NE(r.err.find("user-mode-linux"), std::string::npos) << r.err;
}

TEST(VcanSandbox, BadUsageIsAClearFailure) {
  const std::string dir = fresh_results_dir("sandbox_usage");
  const auto r = run_command("'" + kSandbox + "' --mode sideways --results '" + dir + "' /dev/null", dir);
  EXPECT_EQ(r.exit_code, 90);
  EXPECT_NE(r.err.find("--mode must be"), std::string::npos) << r.err;
}

}  // namespace
