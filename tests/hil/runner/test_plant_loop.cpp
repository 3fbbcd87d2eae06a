// The plant loop against an in-process peer that plays a proportional controller on the wire
// protocol; results are checked against closed forms of the loop, not against earlier runs.
#include <gtest/gtest.h>

#include <map>
#include <utility>

#include <cmath>
#include <deque>

#include "common/can/avr_codec.hpp"
#include "common/can/avr_messages.hpp"
#include "common/can/e2e.hpp"
#include "hil/runner/plant_loop.hpp"
#include "hil/runner/run_report.hpp"

namespace {

namespace avr = fopid::can::avr;
using fopid::can::Frame;
using fopid::hosted::RxResult;

// Answers every measurement-ID frame with u = kp (r - y) (holding u on a frame that fails E2E
// or range checks), as a lockstep controller does.
class ProportionalPeer final : public fopid::hil::Bus {
 public:
  explicit ProportionalPeer(double kp) : kp_(kp), rx_(3), rx_sp_(3) {}

  bool send(const Frame& f, std::string&) override {
    if (f.id == avr::kSetPoint.id) {
      avr::SetPoint sp{};
      if (rx_sp_.check(f, avr::kSetPoint).status == fopid::can::E2eStatus::ok && avr::decode(f, sp) == avr::DecodeStatus::ok) {
        r_ = sp.voltage_ref_pu;
      }
      return true;
    }
    if (f.id != avr::kMeasurement.id || f.error) {
      ++foreign_;
      return true;
    }
    const auto e2e = rx_.check(f, avr::kMeasurement);
    avr::Measurement m{};
    if (e2e.status == fopid::can::E2eStatus::ok && avr::decode(f, m) == avr::DecodeStatus::ok) {
      u_ = static_cast<float>(kp_ * (static_cast<double>(r_) - static_cast<double>(m.terminal_voltage_pu)));
    } else {
      ++rejected_;
    }
    queue_.push_back(avr::encode(avr::FieldCommand{u_, 2}, counter_++));
    return true;
  }

  RxResult receive(Frame& out, std::int64_t, std::string&, std::uint64_t* rx_time_us) override {
    if (rx_time_us != nullptr) *rx_time_us = 0;
    if (queue_.empty()) return RxResult::timeout;
    out = queue_.front();
    queue_.pop_front();
    return RxResult::frame;
  }

  std::uint32_t kernel_drops() const override { return 0; }

  int rejected_ = 0;
  int foreign_ = 0;

 private:
  double kp_;
  fopid::can::E2eReceiver rx_, rx_sp_;
  float r_ = 0.0f;
  float u_ = 0.0f;
  std::uint8_t counter_ = 0;
  std::deque<Frame> queue_;
};

fopid::hil::Scenario step_scenario() {
  fopid::hil::Scenario s;
  s.name = "p_loop";
  s.ts_s = 1e-3;
  s.duration_s = 20.0;
  s.setpoint = fopid::hil::SignalProfile(fopid::hil::SignalProfile::Kind::steps, 0.0, {{0.1, 1.0}});
  return s;
}

fopid::hil::PlantLoopOptions fast_options() {
  fopid::hil::PlantLoopOptions o;
  o.handshake_timeout_us = 1000;
  return o;
}

TEST(PlantLoop, ProportionalLoopSettlesAtTheClosedLoopDcGain) {
  ProportionalPeer peer(0.05);
  const auto r = fopid::hil::run_plant_loop(step_scenario(), peer, fast_options());
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.trace.size(), 20000u);
  // DC loop gain K_A K_E K_G K_S kp = 0.5: y = 0.5 / 1.5 r. The command is quantised to 1 mV pu
  // (DBC), which the plant gain 10 turns into steps of 0.01 pu; half a step bounds the error.
  EXPECT_NEAR(r.trace.back().terminal_voltage_pu, 1.0 / 3.0, 0.005);
  EXPECT_EQ(r.ctrl.replies_missing, 0u);
  EXPECT_EQ(r.measurement_frames_sent, 20000u);
  EXPECT_EQ(r.ctrl.last_state, 2);
}

TEST(PlantLoop, OneSampleDelayAppliesThePreviousCommand) {
  auto s = step_scenario();
  s.duration_s = 1.0;
  ProportionalPeer peer(0.05);
  const auto r = fopid::hil::run_plant_loop(s, peer, fast_options());
  ASSERT_TRUE(r.ok) << r.error;
  for (std::size_t k = 1; k < r.trace.size(); ++k) {
    ASSERT_EQ(r.trace[k].applied_field_pu, r.trace[k - 1].field_cmd_pu) << k;
  }
  s.delay_samples = 0;
  ProportionalPeer peer0(0.05);
  const auto r0 = fopid::hil::run_plant_loop(s, peer0, fast_options());
  for (std::size_t k = 0; k < r0.trace.size(); ++k) ASSERT_EQ(r0.trace[k].applied_field_pu, r0.trace[k].field_cmd_pu);
}

TEST(PlantLoop, SameScenarioSameBytes) {
  auto s = step_scenario();
  s.duration_s = 2.0;
  s.noise_std_pu = 0.002;
  s.noise_seed = 11;
  s.faults = {{.type = fopid::hil::FaultType::loss, .from_k = 500, .to_k = 1500, .rate = 0.05}};
  ProportionalPeer a(0.05), b(0.05);
  const auto ra = fopid::hil::run_plant_loop(s, a, fast_options());
  const auto rb = fopid::hil::run_plant_loop(s, b, fast_options());
  EXPECT_EQ(fopid::hil::trace_csv(ra), fopid::hil::trace_csv(rb));
  EXPECT_EQ(fopid::hil::frames_log(ra), fopid::hil::frames_log(rb));
  EXPECT_GT(ra.injected.dropped, 0u);
}

TEST(PlantLoop, InjectedFaultsReachThePeer) {
  auto s = step_scenario();
  s.duration_s = 0.5;
  s.faults = {{.type = fopid::hil::FaultType::bad_crc, .from_k = 200, .to_k = 203, .frames = 3},
              {.type = fopid::hil::FaultType::flood, .from_k = 300, .to_k = 310}};
  ProportionalPeer peer(0.05);
  const auto r = fopid::hil::run_plant_loop(s, peer, fast_options());
  ASSERT_TRUE(r.ok) << r.error;
  // Three CRC failures, then the first good frame: its counter step of 4 exceeds max_delta 3.
  EXPECT_EQ(peer.rejected_, 4);
  EXPECT_EQ(peer.foreign_, 100);
  EXPECT_EQ(r.injected.corrupted_crc, 3u);
  EXPECT_EQ(r.ctrl.replies_missing, 0u);  // faulty frames are answered too
}

TEST(PlantLoop, MetricsAndAssertions) {
  ProportionalPeer peer(0.05);
  auto s = step_scenario();
  std::string error;
  ASSERT_TRUE(fopid::hil::parse_assertions(
      nlohmann::json::parse(R"({"metrics": {"ss_error": {"min": 0.6, "max": 0.7}}, "never": ["FAULT"],
                                "state_at": [{"t_s": 5, "state": "RUN"}]})"),
      s.assertions, error))
      << error;
  const auto r = fopid::hil::run_plant_loop(s, peer, fast_options());
  const auto m = fopid::hil::compute_metrics(s, r);
  ASSERT_TRUE(m.has_step);
  EXPECT_NEAR(m.step.steady_state_error, 2.0 / 3.0, 0.005);
  const auto v = fopid::hil::evaluate_assertions(s, r, m);
  for (const auto& a : v) EXPECT_TRUE(a.passed) << a.name << ": " << a.detail;
  // A wrong expectation fails.
  ASSERT_TRUE(fopid::hil::parse_assertions(
      nlohmann::json::parse(R"({"enter": [{"state": "FAULT", "between_s": [0, 20]}]})"), s.assertions, error))
      << error;
  const auto v2 = fopid::hil::evaluate_assertions(s, r, m);
  bool any_failed = false;
  for (const auto& a : v2) any_failed = any_failed || !a.passed;
  EXPECT_TRUE(any_failed);
}

// The command criteria: a gentle peer stays off the field limits, a hard one sits on them, and a
// bound on the time at the limits tells the two apart.
TEST(PlantLoop, CommandCriteriaJudgeTheFieldCommand) {
  auto s = step_scenario();
  s.duration_s = 2.0;
  s.field_limits = {-5.0, 5.0};
  std::string error;
  ASSERT_TRUE(fopid::hil::parse_assertions(
      nlohmann::json::parse(R"({"metrics": {"saturation_time_s": {"max": 0}, "command_rms_pu": {"max": 0.01}}})"),
      s.assertions, error))
      << error;
  const auto verdicts = [&s](double gain) {
    ProportionalPeer peer(gain);
    const auto r = fopid::hil::run_plant_loop(s, peer, fast_options());
    const auto m = fopid::hil::compute_metrics(s, r);
    std::map<std::string, bool> out;
    for (const auto& a : fopid::hil::evaluate_assertions(s, r, m)) out[a.name] = a.passed;
    return std::pair{out, m.command};
  };
  const auto [gentle, gentle_cmd] = verdicts(0.05);
  EXPECT_TRUE(gentle.at("metrics.saturation_time_s"));
  EXPECT_TRUE(gentle.at("metrics.command_rms_pu"));
  EXPECT_EQ(gentle_cmd.at_limits_s, 0.0);
  const auto [hard, hard_cmd] = verdicts(8.0);  // 8 pu at the step: beyond the +5 pu limit
  EXPECT_FALSE(hard.at("metrics.saturation_time_s"));
  EXPECT_GT(hard_cmd.at_limits_s, 0.0);
}

}  // namespace
