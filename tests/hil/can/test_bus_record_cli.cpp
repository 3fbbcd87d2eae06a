// fopid-bus-record's bad input: a usage error exits 2, a socket that cannot be opened exits 1
// with the reason, and no log file appears in either case.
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

TEST(BusRecordCli, UnusableInterfaceIsARuntimeFailureWithItsReason) {
  const std::string dir = fresh_results_dir("bus_record_noiface");
  const auto r = run_command("'" + kRecord + "' --iface nosuchcan7 --out '" + dir + "/bus.log'", dir);
  EXPECT_EQ(r.exit_code, 1);
  // A kernel with CAN names the missing interface; this machine's kernel has no AF_CAN at all.
  const bool named = r.err.find("'nosuchcan7' does not exist") != std::string::npos ||
                     r.err.find("this kernel has no CAN") != std::string::npos;
  EXPECT_TRUE(named) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/bus.log"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/bus.log.tmp"));
}

}  // namespace
