// Each fault class, checked with the protocol's own receiver (E2E check and decoder).
#include <gtest/gtest.h>

#include "common/can/avr_codec.hpp"
#include "common/can/avr_messages.hpp"
#include "common/can/e2e.hpp"
#include "hil/faults/fault_injector.hpp"

namespace {

namespace avr = fopid::can::avr;
using fopid::can::E2eReceiver;
using fopid::can::E2eStatus;
using fopid::can::Frame;
using fopid::hil::FaultInjector;
using fopid::hil::FaultSpec;
using fopid::hil::FaultType;

FaultSpec burst(FaultType t, std::int64_t at, std::int64_t frames = 1) {
  FaultSpec f;
  f.type = t;
  f.from_k = at;
  f.frames = frames;
  f.to_k = at + frames;
  return f;
}

// Runs periods 0..n-1 and returns what went on the bus, period by period.
std::vector<std::vector<Frame>> run(FaultInjector& inj, int n) {
  std::vector<std::vector<Frame>> out;
  for (int k = 0; k < n; ++k) {
    std::vector<Frame> fr;
    inj.pre_measurement(k, fr);
    inj.measurement(k, 1.0f, fr);
    out.push_back(fr);
  }
  return out;
}

std::vector<E2eStatus> classify(const std::vector<std::vector<Frame>>& bus) {
  E2eReceiver rx(3);
  std::vector<E2eStatus> st;
  for (const auto& period : bus) {
    for (const auto& f : period) {
      if (f.id == avr::kMeasurement.id && !f.error) st.push_back(rx.check(f, avr::kMeasurement).status);
    }
  }
  return st;
}

TEST(FaultInjector, CleanFramesPassTheE2eCheckAndDecode) {
  FaultInjector inj({});
  const auto bus = run(inj, 40);  // more than two counter wraps
  for (auto s : classify(bus)) EXPECT_EQ(s, E2eStatus::ok);
  avr::Measurement m{};
  ASSERT_EQ(avr::decode(bus[5][0], m), avr::DecodeStatus::ok);
  EXPECT_NEAR(m.terminal_voltage_pu, 1.0f, 1e-4f);
}

TEST(FaultInjector, BadCrcIsCaughtByTheReceiver) {
  FaultInjector inj({burst(FaultType::bad_crc, 3, 2)});
  const auto st = classify(run(inj, 8));
  EXPECT_EQ(st[3], E2eStatus::wrong_crc);
  EXPECT_EQ(st[4], E2eStatus::wrong_crc);
  EXPECT_EQ(st[5], E2eStatus::ok);  // two frames skipped: a counter step of 3 is within max_delta 3
  EXPECT_EQ(inj.counts().corrupted_crc, 2u);
}

TEST(FaultInjector, StaleCounterIsARepeatAndTheSequenceResumes) {
  FaultInjector inj({burst(FaultType::stale_counter, 4)});
  const auto st = classify(run(inj, 8));
  EXPECT_EQ(st[4], E2eStatus::repeated);
  EXPECT_EQ(st[5], E2eStatus::ok);
  EXPECT_EQ(st[6], E2eStatus::ok);
}

TEST(FaultInjector, JumpedCounterBreaksTheSequence) {
  FaultInjector inj({{.type = FaultType::jumped_counter, .from_k = 4, .to_k = 5, .jump = 6}});
  const auto st = classify(run(inj, 8));
  EXPECT_EQ(st[4], E2eStatus::wrong_sequence);
  EXPECT_EQ(st[5], E2eStatus::ok);
}

TEST(FaultInjector, WrongDlcIsAWrongLength) {
  FaultInjector inj({{.type = FaultType::wrong_dlc, .from_k = 2, .to_k = 3, .dlc = 8}});
  const auto bus = run(inj, 4);
  EXPECT_EQ(bus[2][0].dlc, 8u);
  EXPECT_EQ(classify(bus)[2], E2eStatus::wrong_length);
}

TEST(FaultInjector, NanAndOutOfRangePassE2eButFailTheRangeCheck) {
  FaultInjector inj(
      {burst(FaultType::nan_value, 1), {.type = FaultType::out_of_range, .from_k = 3, .to_k = 4, .value_pu = 3.5}});
  const auto bus = run(inj, 5);
  for (auto s : classify(bus)) EXPECT_EQ(s, E2eStatus::ok);
  avr::Measurement m{};
  EXPECT_EQ(avr::decode(bus[1][0], m), avr::DecodeStatus::out_of_range);
  EXPECT_EQ(fopid::can::raw_get(bus[1][0], avr::kMeasurementSignals[2]), 0xFFFFFFu);
  EXPECT_EQ(avr::decode(bus[3][0], m), avr::DecodeStatus::out_of_range);
  EXPECT_EQ(fopid::can::raw_get(bus[3][0], avr::kMeasurementSignals[2]), 14680064u);  // 3.5 * 2^22
  EXPECT_EQ(avr::decode(bus[4][0], m), avr::DecodeStatus::ok);
}

TEST(FaultInjector, LossDropsAboutTheRateAndIsSeeded) {
  const FaultSpec f{.type = FaultType::loss, .from_k = 0, .to_k = 10000, .rate = 0.1, .seed = 9};
  FaultInjector a({f}), b({f});
  const auto bus_a = run(a, 10000);
  const auto bus_b = run(b, 10000);
  std::size_t sent = 0;
  for (std::size_t k = 0; k < bus_a.size(); ++k) {
    sent += bus_a[k].size();
    EXPECT_EQ(bus_a[k].size(), bus_b[k].size());
  }
  const double rate = 1.0 - static_cast<double>(sent) / 10000.0;
  EXPECT_NEAR(rate, 0.1, 5.0 * std::sqrt(0.1 * 0.9 / 10000.0));
  EXPECT_EQ(a.counts().dropped, 10000u - sent);
}

TEST(FaultInjector, BurstLossLeavesACounterGap) {
  FaultInjector inj({burst(FaultType::burst_loss, 5, 4)});
  const auto bus = run(inj, 12);
  for (int k = 5; k < 9; ++k) EXPECT_TRUE(bus[static_cast<std::size_t>(k)].empty());
  const auto st = classify(bus);
  EXPECT_EQ(st[5], E2eStatus::wrong_sequence);  // 4 lost > max_delta 3 - 1
}

TEST(FaultInjector, DelayedFramesArriveLateWithTheirOldCounter) {
  FaultInjector inj({{.type = FaultType::delay, .from_k = 3, .to_k = 4, .delay_frames = 2}});
  const auto bus = run(inj, 7);
  EXPECT_TRUE(bus[3].empty());
  ASSERT_EQ(bus[5].size(), 2u);
  const auto old_counter = fopid::can::raw_get(bus[5][0], avr::kMeasurementSignals[1]);
  const auto new_counter = fopid::can::raw_get(bus[5][1], avr::kMeasurementSignals[1]);
  EXPECT_EQ(old_counter, 3u);
  EXPECT_EQ(new_counter, 5u);
}

TEST(FaultInjector, FloodSendsTenForeignFramesPerPeriod) {
  FaultInjector inj({{.type = FaultType::flood, .from_k = 1, .to_k = 3, .per_period = 10}});
  const auto bus = run(inj, 4);
  EXPECT_EQ(bus[0].size(), 1u);
  ASSERT_EQ(bus[1].size(), 11u);
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_GE(bus[1][i].id, 0x700u);
    EXPECT_NE(bus[1][i].id, avr::kMeasurement.id);
  }
  EXPECT_EQ(inj.counts().flood, 20u);
}

TEST(FaultInjector, ErrorFramesAndSilence) {
  FaultInjector inj({{.type = FaultType::error_frames, .from_k = 0, .to_k = 2, .per_period = 3},
                     {.type = FaultType::silent, .from_k = 2, .to_k = 4}});
  const auto bus = run(inj, 5);
  ASSERT_EQ(bus[0].size(), 4u);
  EXPECT_TRUE(bus[0][0].error);
  EXPECT_TRUE(bus[2].empty());
  EXPECT_TRUE(bus[3].empty());
  EXPECT_EQ(bus[4].size(), 1u);
  EXPECT_TRUE(inj.silent(3));
  EXPECT_GT(inj.silent_wall_wait_us(2), 0);
  EXPECT_EQ(inj.silent_wall_wait_us(3), 0);
}

TEST(FaultInjector, ParseRejectsUnknownFieldsAndBadValues) {
  fopid::hil::FaultSpec f;
  std::string error;
  EXPECT_FALSE(fopid::hil::parse_fault(nlohmann::json::parse(R"({"type": "wrong_dlc", "at_s": 1, "dlc": 5})"), 1e-3, f,
                                       error, "faults[0]"));
  EXPECT_NE(error.find("faults[0].dlc"), std::string::npos) << error;
  EXPECT_FALSE(fopid::hil::parse_fault(nlohmann::json::parse(R"({"type": "loss", "from_s": 1, "to_s": 2, "rate": 2})"),
                                       1e-3, f, error, "faults[1]"));
  EXPECT_NE(error.find("faults[1].rate"), std::string::npos) << error;
  EXPECT_FALSE(fopid::hil::parse_fault(nlohmann::json::parse(R"({"type": "bad_crc", "at_s": 1, "colour": 2})"), 1e-3, f,
                                       error, "f"));
  EXPECT_NE(error.find("f.colour"), std::string::npos) << error;
  ASSERT_TRUE(fopid::hil::parse_fault(nlohmann::json::parse(R"({"type": "bad_crc", "at_s": 0.25, "frames": 3})"), 1e-3, f,
                                      error, "f"))
      << error;
  EXPECT_EQ(f.from_k, 250);
  EXPECT_EQ(f.frames, 3);
}

}  // namespace
