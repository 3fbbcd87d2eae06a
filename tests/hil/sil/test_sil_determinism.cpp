// Lockstep is deterministic: the same scenarios run twice over vcan (fixtures
// sil_scenarios_over_vcan and sil_repeat_over_vcan, two separate sandbox boots) give the same
// bytes, and so does a third run through the QEMU guest (sil_repeat_qemu_over_vcan), whatever
// backend the first two used. Only the start-up handshake may differ: it repeats a resting measurement until the
// controller has started, which takes a machine-dependent number of tries. Those repeats shift
// the E2E counters of every later measurement frame, so frames.log is compared byte for byte
// when the two runs needed the same number of tries and frame by frame (identifier and value
// of every field command) otherwise.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "common/can/avr_codec.hpp"
#include "common/can/avr_messages.hpp"
#include "hil/can/candump_log.hpp"
#include "tests/hil/support/run_command.hpp"

namespace {

using fopid::hil::test::read_text;

const std::string kSil = FOPID_SIL_DIR;

// Every AVR_FieldCommand's value and state, in order.
std::vector<std::pair<float, int>> commands(const std::string& log) {
  std::vector<std::pair<float, int>> out;
  std::istringstream in(log);
  std::string line, error;
  while (std::getline(in, line)) {
    const auto f = fopid::hil::parse_candump_line(line, error);
    EXPECT_TRUE(f.has_value()) << error << ": " << line;
    if (!f || f->frame.error || f->frame.id != fopid::can::avr::kFieldCommand.id) continue;
    fopid::can::avr::FieldCommand c{};
    EXPECT_EQ(fopid::can::avr::decode(f->frame, c), fopid::can::avr::DecodeStatus::ok) << line;
    out.emplace_back(c.field_voltage_pu, static_cast<int>(c.state));
  }
  return out;
}

// (scenario, folder of the second run): "repeat" is a second boot of the same backend,
// "repeat-qemu" a run through the QEMU guest.
class LockstepRepeat : public ::testing::TestWithParam<std::tuple<const char*, const char*>> {};

TEST_P(LockstepRepeat, SameBytesTwice) {
  const auto [scenario, second] = GetParam();
  const std::string a = kSil + "/runs/" + scenario + "/";
  const std::string b = kSil + "/" + second + "/" + scenario + "/";
  const std::string trace = read_text(a + "trace.csv");
  ASSERT_GT(trace.size(), 10000u) << a;
  EXPECT_TRUE(trace == read_text(b + "trace.csv")) << "trace.csv differs between " << a << " and " << b;

  auto ma = nlohmann::json::parse(read_text(a + "metrics.json"));
  auto mb = nlohmann::json::parse(read_text(b + "metrics.json"));
  const auto tries_a = ma["frames"]["handshake"].get<int>();
  const auto tries_b = mb["frames"]["handshake"].get<int>();
  ma["frames"].erase("handshake");
  mb["frames"].erase("handshake");
  EXPECT_EQ(ma, mb);

  const std::string fa = read_text(a + "frames.log");
  const std::string fb = read_text(b + "frames.log");
  if (tries_a == tries_b) {
    EXPECT_TRUE(fa == fb) << "frames.log differs with the same handshake (" << tries_a << " tries)";
  }
  const auto ca = commands(fa);
  EXPECT_GT(ca.size(), 1000u);
  EXPECT_EQ(ca, commands(fb));
}

// A fault-free step, a seeded random loss, and a fault that puts the controller in FAULT.
INSTANTIATE_TEST_SUITE_P(Sil, LockstepRepeat,
                         ::testing::Combine(::testing::Values("b1_step", "fault_loss", "fault_bad_crc"),
                                            ::testing::Values("repeat", "repeat-qemu")),
                         [](const ::testing::TestParamInfo<LockstepRepeat::ParamType>& p) {
                           std::string n = std::string(std::get<0>(p.param)) + "_" + std::get<1>(p.param);
                           for (auto& c : n) c = (c == '-') ? '_' : c;
                           return n;
                         });

}  // namespace
