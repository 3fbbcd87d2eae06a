// fopid-bus-record on a real vcan (sandbox): a burst sent back to back, far faster than the
// SIL loop, must be in the log complete and in order, and SIGTERM ends the recording cleanly.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "hil/can/candump_log.hpp"
#include "tests/hil/support/run_command.hpp"

namespace {

using namespace fopid::hil::test;

const std::string kBin = std::string(FOPID_BINARY_DIR) + "/bin";

TEST(BusRecordVcan, BackToBackBurstIsRecordedCompleteAndInOrder) {
  const std::string dir = fresh_results_dir("bus_record_burst");
  constexpr unsigned kFrames = 20000;
  write_text(dir + "/script.sh",
             "cd \"$FOPID_RESULTS_DIR\"\n"
             "'" + kBin + "/fopid-bus-record' --iface \"$FOPID_CAN_IFACE\" --out bus.log 2> record.err &\n"
             "rec=$!\n"
             "sleep 0.3\n"
             "'" + kBin + "/fopid-can-probe' send --iface \"$FOPID_CAN_IFACE\" --id 0x2A0 --count " +
                 std::to_string(kFrames) + " --interval-us 0 || exit 5\n"
             "sleep 0.1\n"
             "kill -TERM $rec\n"
             "wait $rec\n"
             "echo \"rc=$?\"\n");
  const auto r = run_sandboxed(kBin + "/fopid-vcan-sandbox", dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("rc=0"), std::string::npos) << r.out << read_text(dir + "/record.err");

  std::istringstream in(read_text(dir + "/bus.log"));
  std::string line, error;
  unsigned k = 0;
  std::uint64_t last_us = 0;
  while (std::getline(in, line)) {
    const auto f = fopid::hil::parse_candump_line(line, error);
    ASSERT_TRUE(f.has_value()) << error << ": " << line;
    ASSERT_EQ(f->frame.id, 0x2A0u) << line;
    // fopid-can-probe numbers its frames: bytes 0..3 little-endian k.
    const unsigned got = f->frame.data[0] | (f->frame.data[1] << 8) | (f->frame.data[2] << 16) |
                         (static_cast<unsigned>(f->frame.data[3]) << 24);
    ASSERT_EQ(got, k) << "frame " << k << " missing or out of order";
    EXPECT_GE(f->time_us, last_us);
    last_us = f->time_us;
    ++k;
  }
  EXPECT_EQ(k, kFrames);
}

}  // namespace
