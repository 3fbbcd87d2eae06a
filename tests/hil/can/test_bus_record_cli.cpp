// fopid-bus-record's bad input: a usage error or a wrong interface name exits 2, a kernel that
// cannot give a CAN socket exits 1 with the reason, and no log file appears in any case.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/hil/support/run_command.hpp"

namespace {

using fopid::hil::test::fresh_results_dir;
using fopid::hil::test::run_command;

const std::string kRecord = std::string(FOPID_BINARY_DIR) + "/bin/fopid-bus-record";

TEST(BusRecordCli, MissingArgumentsAreAUsageError) {
  const std::string dir = fresh_results_dir("bus_record_usage");
  auto r = run_command("'" + kRecord + "'", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--iface"), std::string::npos) << r.err;
  r = run_command("'" + kRecord + "' --iface vcan0 --out '" + dir + "/bus.log' --batch-ms 0", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--batch-ms"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/bus.log"));
}

TEST(BusRecordCli, AMissingInterfaceIsBadInputAndAKernelWithoutCanIsAFailure) {
  const std::string dir = fresh_results_dir("bus_record_noiface");
  const auto r = run_command("'" + kRecord + "' --iface nosuchcan7 --out '" + dir + "/bus.log'", dir);
  // The interface is looked up first; only a kernel without AF_CAN gets past that to the socket.
  if (r.err.find("'nosuchcan7' does not exist") != std::string::npos) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
  } else {
    EXPECT_NE(r.err.find("this kernel has no CAN"), std::string::npos) << r.err;
    EXPECT_EQ(r.exit_code, 1) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/bus.log"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/bus.log.tmp"));
}

TEST(BusRecordCli, AnInterfaceNameLongerThanTheKernelAllowsIsBadInput) {
  const std::string dir = fresh_results_dir("bus_record_longname");
  const auto r = run_command("'" + kRecord + "' --iface abcdefghijklmnopq --out '" + dir + "/bus.log'", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("longer than 15 characters"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_FALSE(std::filesystem::exists(dir + "/bus.log"));
}

}  // namespace
