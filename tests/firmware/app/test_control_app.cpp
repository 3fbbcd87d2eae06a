// State machine of the control application through the fake HAL: every transition, every fault
// class, both recovery modes, safe actions, set-point rate limit, derivative placement, counter
// wrap, status reporting and the field-command limits under every fault class.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "common/can/avr_codec.hpp"
#include "common/can/avr_messages.hpp"
#include "common/can/e2e.hpp"
#include "firmware/app/control_app.hpp"
#include "tests/firmware/app/app_rig.hpp"
#include "tests/firmware/app/fake_hal.hpp"

namespace {

using namespace fopid;
using namespace fopid::fw;
using namespace fopid::fw::test;
using can::avr::Measurement;

// ---- transitions ---------------------------------------------------------------------------

TEST(ControlApp, InitGoesToWaitAndSendsTheSafeCommand) {
  Rig<TestPi> r;
  r.cfg.safe_field_pu = 0.25f;
  r.build();
  EXPECT_EQ(r.state(), State::init);
  r.step();
  EXPECT_EQ(r.state(), State::wait_for_measurement);
  const auto c = r.last_command();
  EXPECT_EQ(c.state, static_cast<std::uint8_t>(State::wait_for_measurement));
  EXPECT_NEAR(c.field_voltage_pu, 0.25f, 0.0005f);
  EXPECT_EQ(r.hal.kicks, 1);
}

TEST(ControlApp, WaitNeedsBothEnableAndAMeasurement) {
  Rig<TestPi> r;
  r.build();
  r.step();
  r.step_meas(1.0f);  // measurement, not enabled
  EXPECT_EQ(r.state(), State::wait_for_measurement);
  r.setpoint(1.0f, true);
  r.step();  // enabled, no measurement this period
  EXPECT_EQ(r.state(), State::wait_for_measurement);
  r.step_meas(1.0f);
  EXPECT_EQ(r.state(), State::run);
}

TEST(ControlApp, EnabledAtStartRunsOnFirstMeasurement) {
  Rig<TestPi> r;
  r.cfg.enabled_at_start = true;
  r.build();
  r.step();
  r.step_meas(0.9f);
  EXPECT_EQ(r.state(), State::run);
}

TEST(ControlApp, StartIsBumplessFromTheSafeCommand) {
  Rig<TestPi> r;
  r.cfg.safe_field_pu = 0.4f;
  r.cfg.initial_setpoint_pu = 1.2f;
  r.build();
  r.step();
  r.setpoint(1.2f, true);
  r.step_meas(0.95f);
  ASSERT_EQ(r.state(), State::run);
  // The ramped set-point starts at the measurement, 0.95, and moves by at most rate*Ts = 0.0005,
  // so the first command is 0.4 + kp * 0.0005 with kp = 1.
  EXPECT_NEAR(r.app->status().setpoint_pu, 0.9505f, 1e-5f);
  EXPECT_NEAR(r.app->status().field_cmd_pu, 0.4005f, 1e-5f);
}

TEST(ControlApp, DisableInRunGoesToWait) {
  Rig<TestPi> r;
  r.start_running();
  r.setpoint(1.0f, false);
  r.step_meas(1.0f);
  EXPECT_EQ(r.state(), State::wait_for_measurement);
  EXPECT_EQ(r.flags(), 0);
}

TEST(ControlApp, InvalidConfigurationIsAPermanentFault) {
  Rig<TestPi> r;
  r.cfg.field_min_pu = 5.0f;
  r.cfg.field_max_pu = 1.0f;
  r.build();
  r.step();
  EXPECT_EQ(r.state(), State::fault);
  EXPECT_EQ(r.flags(), fault::invalid_config);
  r.cfg.recovery_valid_measurements = 1;
  for (int k = 0; k < 5; ++k) {
    r.setpoint(1.0f, (k % 2) == 1);
    r.step_meas(1.0f);
  }
  EXPECT_EQ(r.state(), State::fault);
  EXPECT_FLOAT_EQ(r.last_command().field_voltage_pu, 0.0f);
}

TEST(ControlApp, MissingDerivativeBranchIsInvalidConfiguration) {
  Rig<TestPi> r;
  r.cfg.derivative_on = DerivativeOn::measurement;
  r.build(false);
  r.step();
  EXPECT_EQ(r.state(), State::fault);
  EXPECT_EQ(r.flags(), fault::invalid_config);
}

TEST(ControlApp, InitialDesignOutsideTheSetIsInvalidConfiguration) {
  Rig<TestPi> r(2);
  r.cfg.initial_design = 2;
  r.build();
  r.step();
  EXPECT_EQ(r.flags(), fault::invalid_config);
}

// ---- fault classes -------------------------------------------------------------------------

TEST(ControlApp, TimeoutAfterConfiguredPeriods) {
  for (std::uint8_t n : {std::uint8_t{1}, std::uint8_t{3}, std::uint8_t{5}}) {
    Rig<TestPi> r;
    r.cfg.timeout_periods = n;
    r.start_running();
    for (std::uint8_t k = 1; k < n; ++k) {
      r.step();
      ASSERT_EQ(r.state(), State::run) << "n=" << int(n) << " k=" << int(k);
    }
    r.step();
    EXPECT_EQ(r.state(), State::fault) << "n=" << int(n);
    EXPECT_EQ(r.flags(), fault::timeout);
    EXPECT_EQ(r.app->status().timeouts, 1u);
  }
}

TEST(ControlApp, NoTimeoutWhileWaiting) {
  Rig<TestPi> r;
  r.build();
  for (int k = 0; k < 20; ++k) r.step();
  EXPECT_EQ(r.state(), State::wait_for_measurement);
}

TEST(ControlApp, CorruptedCrcIsAnE2eFault) {
  Rig<TestPi> r;
  r.start_running();
  can::Frame f = r.meas_frame(1.0f);
  f.data[2] ^= 0x01;
  r.step_frame(f);
  EXPECT_EQ(r.state(), State::fault);
  EXPECT_EQ(r.flags(), fault::e2e);
  EXPECT_EQ(r.app->status().bad_frames, 1u);
}

TEST(ControlApp, WrongLengthIsAnE2eFault) {
  Rig<TestPi> r;
  r.start_running();
  can::Frame f = r.meas_frame(1.0f);
  f.dlc = 8;
  r.step_frame(f);
  EXPECT_EQ(r.flags(), fault::e2e);
}

TEST(ControlApp, CounterJumpBeyondMaxDeltaIsAnE2eFault) {
  Rig<TestPi> r;
  r.cfg.max_delta_counter = 3;
  r.start_running();
  r.meas_ctr = static_cast<std::uint8_t>(r.meas_ctr + 3);  // three lost: delta 4
  r.step_meas(1.0f);
  EXPECT_EQ(r.state(), State::fault);
  EXPECT_EQ(r.flags(), fault::e2e);
}

TEST(ControlApp, LostFramesWithinMaxDeltaAreCountedNotFaulted) {
  Rig<TestPi> r;
  r.cfg.max_delta_counter = 3;
  r.start_running();
  r.meas_ctr = static_cast<std::uint8_t>(r.meas_ctr + 2);  // delta 3
  r.step_meas(1.0f);
  EXPECT_EQ(r.state(), State::run);
  EXPECT_EQ(r.app->status().missed_frames, 2u);
}

TEST(ControlApp, RepeatedCounterIsStaleAndEndsInTimeout) {
  Rig<TestPi> r;
  r.cfg.timeout_periods = 3;
  r.start_running();
  const can::Frame last = can::avr::encode(Measurement{1.0f}, static_cast<std::uint8_t>(r.meas_ctr - 1));
  for (int k = 0; k < 2; ++k) {
    r.step_frame(last);
    EXPECT_EQ(r.state(), State::run);
  }
  r.step_frame(last);
  EXPECT_EQ(r.state(), State::fault);
  EXPECT_EQ(r.flags(), fault::timeout);
  EXPECT_EQ(r.app->status().stale_frames, 3u);
}

TEST(ControlApp, MeasurementBeyondDbcRangeIsOutOfRange) {
  Rig<TestPi> r;
  r.start_running();
  can::Frame f = can::avr::encode(Measurement{1.0f}, 0);
  f.data[2] = 0x00;  // 0xE00000 * 2^-22 = 3.5 pu > 3 pu
  f.data[3] = 0x00;
  f.data[4] = 0xE0;
  can::e2e_protect(f, can::avr::kMeasurement, r.meas_ctr++);
  r.step_frame(f);
  EXPECT_EQ(r.state(), State::fault);
  EXPECT_EQ(r.flags(), fault::out_of_range);
}

TEST(ControlApp, MeasurementBeyondPlausibilityRangeIsOutOfRange) {
  Rig<TestPi> r;
  r.cfg.measurement_max_pu = 1.3f;
  r.start_running();
  r.step_meas(1.4f);
  EXPECT_EQ(r.flags(), fault::out_of_range);
}

TEST(ControlApp, SetPointOutOfRangeAndUnknownDesignAreOutOfRange) {
  {
    Rig<TestPi> r;
    r.cfg.setpoint_max_pu = 1.2f;
    r.start_running();
    r.setpoint(1.3f, true);
    r.step_meas(1.0f);
    EXPECT_EQ(r.flags(), fault::out_of_range);
  }
  {
    Rig<TestPi> r(2);
    r.start_running();
    r.design(2);
    r.step_meas(1.0f);
    EXPECT_EQ(r.flags(), fault::out_of_range);
  }
}

TEST(ControlApp, CorruptedSetPointIsAnE2eFault) {
  Rig<TestPi> r;
  r.start_running();
  can::Frame f = can::avr::encode(can::avr::SetPoint{1.1f, true}, r.sp_ctr++);
  f.data[3] ^= 0x80;
  r.hal.rx.push_back(f);
  r.step_meas(1.0f);
  EXPECT_EQ(r.flags(), fault::e2e);
  EXPECT_NEAR(r.app->status().target_setpoint_pu, 1.0f, 1e-6f) << "rejected frame must not be used";
}

TEST(ControlApp, NonFiniteControllerOutputIsAFault) {
  Rig<TestConstant> r(1, TestConstant{std::numeric_limits<float>::quiet_NaN()});
  r.cfg.safe_action = SafeAction::hold;
  r.build();
  r.step();
  r.setpoint(1.0f, true);
  r.step_meas(1.0f);
  EXPECT_EQ(r.state(), State::fault);
  EXPECT_EQ(r.flags(), fault::non_finite);
  EXPECT_TRUE(std::isfinite(r.last_command().field_voltage_pu));
}

TEST(ControlApp, LoopTimeOverBudgetIsAnOverrun) {
  Rig<TestPi> r;
  r.cfg.overrun_budget_us = 500;
  r.start_running();
  r.hal.advance_per_call_us = 300;  // two clock reads per step: 300 us loop time, within budget
  r.step_meas(1.0f);
  r.step_meas(1.0f);
  EXPECT_EQ(r.state(), State::run);
  EXPECT_EQ(r.app->status().loop_time_us, 300u);
  r.hal.advance_per_call_us = 600;
  r.step_meas(1.0f);  // this step is too long; detected at the start of the next
  EXPECT_EQ(r.state(), State::run);
  r.step_meas(1.0f);
  EXPECT_EQ(r.state(), State::fault);
  EXPECT_EQ(r.flags(), fault::overrun);
  EXPECT_GE(r.app->status().loop_time_max_us, 600u);
}

TEST(ControlApp, SkippedPeriodIsAnOverrun) {
  Rig<TestPi> r;
  r.cfg.timeout_periods = 5;
  r.start_running();
  r.t_us += r.cfg.period_us;  // the board missed one release
  r.step_meas(1.0f);
  EXPECT_EQ(r.flags(), fault::overrun);
  EXPECT_EQ(r.app->status().overruns, 1u);
}

TEST(ControlApp, ZeroBudgetDisablesLoopTimeCheck) {
  Rig<TestPi> r;
  r.cfg.overrun_budget_us = 0;
  r.start_running();
  r.hal.advance_per_call_us = 5000;
  for (int k = 0; k < 5; ++k) r.step_meas(1.0f);
  EXPECT_EQ(r.state(), State::run);
}

TEST(ControlApp, StatusReportsAllCausesOfOneFaultEpisode) {
  Rig<TestPi> r;
  r.start_running();
  can::Frame f = r.meas_frame(1.0f);
  f.data[0] ^= 0xFF;
  r.hal.rx.push_back(f);
  r.setpoint(2.9f, true);  // beyond setpoint_max_pu = 1.5
  r.step();
  EXPECT_EQ(r.flags(), fault::e2e | fault::out_of_range);
  EXPECT_EQ(r.app->status().faults_entered, 1u);
}

// ---- safe actions --------------------------------------------------------------------------

TEST(ControlApp, HoldKeepsTheLastCommandInFault) {
  Rig<TestPi> r;
  r.cfg.safe_action = SafeAction::hold;
  r.cfg.initial_setpoint_pu = 1.1f;
  r.start_running(1.0f);
  for (int k = 0; k < 50; ++k) r.step_meas(1.0f);
  float last_run_cmd = 0.0f;
  while (r.state() == State::run) {
    last_run_cmd = r.app->status().field_cmd_pu;
    r.step();  // no measurement: timeout after 3 periods
  }
  ASSERT_EQ(r.state(), State::fault);
  ASSERT_GT(last_run_cmd, 0.01f);
  for (int k = 0; k < 100; ++k) {
    r.step_meas(1.0f);
    ASSERT_EQ(r.app->status().field_cmd_pu, last_run_cmd) << k;
  }
  EXPECT_NEAR(r.last_command().field_voltage_pu, last_run_cmd, 0.0005f);
}

TEST(ControlApp, RampMovesToTheSafeLevelAtTheConfiguredRate) {
  Rig<TestConstant> r(1, TestConstant{4.0f});
  r.cfg.safe_action = SafeAction::ramp;
  r.cfg.safe_field_pu = 1.0f;
  r.cfg.safe_ramp_pu_per_s = 2.0f;  // 0.002 pu per 1 ms step
  r.cfg.timeout_periods = 1;
  r.build();
  r.step();
  r.setpoint(1.0f, true);
  r.step_meas(1.0f);
  ASSERT_FLOAT_EQ(r.app->status().field_cmd_pu, 4.0f);
  r.step();  // timeout: FAULT
  ASSERT_EQ(r.state(), State::fault);
  // From 4.0 to 1.0 at 0.002 per step: 1500 steps. The timeout step already ramps once.
  float expected = 4.0f - 0.002f;
  EXPECT_NEAR(r.app->status().field_cmd_pu, expected, 1e-4f);
  for (int k = 1; k < 1600; ++k) {
    r.step();
    expected = std::max(1.0f, expected - 0.002f);
    ASSERT_NEAR(r.app->status().field_cmd_pu, expected, 2e-3f) << k;
    ASSERT_GE(r.app->status().field_cmd_pu, 1.0f - 1e-6f) << "no overshoot";
  }
  EXPECT_FLOAT_EQ(r.app->status().field_cmd_pu, 1.0f);
}

// ---- recovery ------------------------------------------------------------------------------

TEST(ControlApp, AutomaticRecoveryAfterNConsecutiveValidMeasurements) {
  Rig<TestPi> r;
  r.cfg.recovery_valid_measurements = 5;
  r.start_running();
  for (int k = 0; k < 3; ++k) r.step();
  ASSERT_EQ(r.state(), State::fault);
  for (int k = 0; k < 4; ++k) {
    r.step_meas(1.0f);
    ASSERT_EQ(r.state(), State::fault) << k;
  }
  r.step_meas(1.0f);
  EXPECT_EQ(r.state(), State::run);
  EXPECT_EQ(r.flags(), fault::timeout) << "the cause of the last fault stays visible";
}

TEST(ControlApp, FaultDuringRecoveryRestartsTheCount) {
  Rig<TestPi> r;
  r.cfg.recovery_valid_measurements = 3;
  r.start_running();
  for (int k = 0; k < 3; ++k) r.step();
  r.step_meas(1.0f);
  r.step_meas(1.0f);
  can::Frame f = r.meas_frame(1.0f);
  f.data[0] ^= 0x10;
  r.step_frame(f);
  EXPECT_EQ(r.flags(), fault::timeout | fault::e2e);
  r.step_meas(1.0f);
  r.step_meas(1.0f);
  EXPECT_EQ(r.state(), State::fault);
  r.step_meas(1.0f);
  EXPECT_EQ(r.state(), State::run);
}

TEST(ControlApp, ManualRecoveryNeedsAnEnableToggle) {
  Rig<TestPi> r;
  r.cfg.recovery_valid_measurements = 0;
  r.start_running();
  for (int k = 0; k < 3; ++k) r.step();
  ASSERT_EQ(r.state(), State::fault);
  for (int k = 0; k < 50; ++k) r.step_meas(1.0f);
  EXPECT_EQ(r.state(), State::fault) << "valid measurements alone never recover";
  r.setpoint(1.0f, true);
  r.step_meas(1.0f);
  EXPECT_EQ(r.state(), State::fault) << "enable staying 1 is not a toggle";
  r.setpoint(1.0f, false);
  r.step_meas(1.0f);
  EXPECT_EQ(r.state(), State::wait_for_measurement);
  r.setpoint(1.0f, true);
  r.step_meas(1.0f);
  EXPECT_EQ(r.state(), State::run);
}

TEST(ControlApp, AutomaticRecoveryWhileDisabledGoesToWait) {
  Rig<TestPi> r;
  r.cfg.recovery_valid_measurements = 2;
  r.start_running();
  for (int k = 0; k < 3; ++k) r.step();
  r.setpoint(1.0f, false);
  r.step_meas(1.0f);
  r.step_meas(1.0f);
  EXPECT_EQ(r.state(), State::wait_for_measurement);
}

// ---- set-point, derivative, designs --------------------------------------------------------

TEST(ControlApp, SetPointIsRateLimited) {
  Rig<TestPi> r;
  r.cfg.setpoint_rate_pu_per_s = 0.5f;  // 0.0005 pu per 1 ms step
  r.start_running(1.0f);
  r.setpoint(1.1f, true);
  for (int k = 1; k <= 300; ++k) {
    r.step_meas(1.0f);
    const float expected = std::min(1.1f, 1.0f + 0.0005f * static_cast<float>(k));
    ASSERT_NEAR(r.app->status().setpoint_pu, expected, 2e-5f) << k;
  }
}

TEST(ControlApp, DerivativeOnErrorKicksDerivativeOnMeasurementDoesNot) {
  // Law: u = kp e + kd de/dt (backward difference). A set-point step of 0.01 pu within one
  // period (rate limit 10 pu/s) gives kd * 0.01 / Ts = 0.1 pu of kick with kd = 0.01 s.
  TestPd pd{};
  pd.kp = 1.0f;
  pd.kd = 0.01f;
  TestPd donly{};
  donly.kp = 0.0f;
  donly.kd = 0.01f;
  TestPd ponly{};  // the law of derivative on the measurement: the design without its derivative
  ponly.kp = 1.0f;
  ponly.kd = 0.0f;
  for (auto where : {DerivativeOn::error, DerivativeOn::measurement}) {
    Rig<TestPd> r(1, where == DerivativeOn::error ? pd : ponly);
    r.derivs[0] = donly;
    r.cfg.derivative_on = where;
    r.cfg.setpoint_rate_pu_per_s = 10.0f;
    r.cfg.enabled_at_start = true;
    r.cfg.safe_field_pu = 0.0f;
    r.build(true);
    r.step();
    r.step_meas(1.0f);
    r.step_meas(1.0f);
    ASSERT_EQ(r.state(), State::run);
    ASSERT_NEAR(r.app->status().field_cmd_pu, 0.0f, 1e-5f);
    r.setpoint(1.01f, true);
    r.step_meas(1.0f);
    const float kick = r.app->status().field_cmd_pu;
    if (where == DerivativeOn::error) {
      EXPECT_NEAR(kick, 0.01f + 0.1f, 1e-4f);
    } else {
      EXPECT_NEAR(kick, 0.01f, 1e-4f);
    }
    // A change of the measurement reaches the derivative in both placements: -kd dy/dt.
    r.step_meas(1.0f);
    const float before = r.app->status().field_cmd_pu;
    r.step_meas(0.999f);
    EXPECT_NEAR(r.app->status().field_cmd_pu - before, 0.001f + 0.01f, 2e-4f);
  }
}

TEST(ControlApp, DesignSwitchInRunIsBumpless) {
  TestPi a{};
  a.kp = 1.0f;
  a.ki = 10.0f;
  Rig<TestPi> r(2, a);
  r.laws[1].kp = 5.0f;
  r.laws[1].ki = 50.0f;
  r.cfg.initial_setpoint_pu = 1.05f;
  r.start_running(1.0f);
  for (int k = 0; k < 200; ++k) r.step_meas(1.0f);
  const float before = r.app->status().field_cmd_pu;
  r.design(1);
  r.step_meas(1.0f);
  EXPECT_EQ(r.app->status().active_design, 1);
  // The new law starts so that the present error gives the last command; a plain reset would
  // give kp * e = 0.25 instead.
  ASSERT_GT(std::fabs(before - 0.25f), 0.05f);
  EXPECT_NEAR(r.app->status().field_cmd_pu, before, 1e-5f);
  EXPECT_EQ(r.state(), State::run);
}

// ---- counters, status, wrap ----------------------------------------------------------------

TEST(ControlApp, CountersWrapAcrossManyPeriods) {
  Rig<TestPi> r;
  r.start_running();
  for (int k = 0; k < 100; ++k) r.step_meas(1.0f);  // measurement counter wraps six times
  EXPECT_EQ(r.state(), State::run);
  const auto cmds = r.commands();
  std::vector<std::uint8_t> ctr;
  for (const auto& f : r.hal.tx) {
    if (f.id == can::avr::kFieldCommand.id) ctr.push_back(static_cast<std::uint8_t>(f.data[1] & 0x0F));
  }
  ASSERT_GT(ctr.size(), 40u);
  for (std::size_t i = 1; i < ctr.size(); ++i) {
    ASSERT_EQ(ctr[i], (ctr[i - 1] + 1) % 16) << i;
  }
  // A receiver on the exciter side accepts every command frame (counter checked across wraps).
  can::E2eReceiver exc(1);
  for (const auto& f : r.hal.tx) {
    if (f.id == can::avr::kFieldCommand.id) {
      ASSERT_EQ(exc.check(f, can::avr::kFieldCommand).status, can::E2eStatus::ok);
    }
  }
}

TEST(ControlApp, StatusCountersWrapModulo256OnTheBus) {
  Rig<TestPi> r;
  r.cfg.timeout_periods = 200;
  r.start_running();
  for (int k = 0; k < 300; ++k) {
    r.hal.rx.push_back(can::avr::encode(Measurement{1.0f}, static_cast<std::uint8_t>(r.meas_ctr - 1)));
    if (k % 150 == 149) {
      r.step_meas(1.0f);
    } else {
      r.step();
    }
  }
  r.hal.tx.clear();
  for (int k = 0; k < 10; ++k) r.step_meas(1.0f);
  EXPECT_EQ(r.app->status().stale_frames, 300u);
  can::avr::Status s{};
  bool found = false;
  for (const auto& f : r.hal.tx) {
    if (f.id == can::avr::kStatus.id) found = can::avr::decode(f, s) == can::avr::DecodeStatus::ok;
  }
  ASSERT_TRUE(found);
  EXPECT_EQ(s.stale_frames, 300 % 256);
  EXPECT_EQ(s.state, static_cast<std::uint8_t>(State::run));
}

TEST(ControlApp, StatusFramesAtTheirDividers) {
  Rig<TestPi> r;
  r.cfg.enabled_at_start = true;
  r.build();
  for (int k = 0; k < 200; ++k) r.step_meas(1.0f);
  int n_cmd = 0;
  int n_st = 0;
  int n_st2 = 0;
  for (const auto& f : r.hal.tx) {
    n_cmd += f.id == can::avr::kFieldCommand.id;
    n_st += f.id == can::avr::kStatus.id;
    n_st2 += f.id == can::avr::kStatus2.id;
  }
  EXPECT_EQ(n_cmd, 200);
  EXPECT_EQ(n_st, 20);
  EXPECT_EQ(n_st2, 2);
}

TEST(ControlApp, ErrorFramesForeignIdsAndTxFailuresAreCounted) {
  Rig<TestPi> r;
  r.start_running();
  can::Frame err{};
  err.error = true;
  r.hal.rx.push_back(err);
  can::Frame foreign{};
  foreign.id = 0x7FF;
  r.hal.rx.push_back(foreign);
  r.hal.tx_ok = false;
  r.hal.dropped = 7;
  r.step_meas(1.0f);
  EXPECT_EQ(r.state(), State::run);
  EXPECT_EQ(r.app->status().error_frames, 1u);
  EXPECT_EQ(r.app->status().ignored_frames, 1u);
  EXPECT_GE(r.app->status().tx_failures, 1u);
}

TEST(ControlApp, ReceiveWorkPerStepIsBounded) {
  Rig<TestPi> r;
  r.cfg.rx_frames_per_step = 16;
  r.build();
  r.step();
  can::Frame foreign{};
  foreign.id = 0x7FF;
  for (int k = 0; k < 100; ++k) r.hal.rx.push_back(foreign);
  r.step();
  EXPECT_EQ(r.hal.rx.size(), 84u);
  EXPECT_EQ(r.hal.kicks, 2);
}

// ---- limits under every fault class --------------------------------------------------------

enum class Inject { timeout, e2e_crc, e2e_length, e2e_jump, range, non_finite, overrun, config };

TEST(ControlApp, FieldCommandStaysWithinLimitsUnderEveryFaultClass) {
  const Inject all[] = {Inject::timeout, Inject::e2e_crc, Inject::e2e_length, Inject::e2e_jump,
                        Inject::range, Inject::non_finite, Inject::overrun, Inject::config};
  for (SafeAction action : {SafeAction::hold, SafeAction::ramp}) {
    for (Inject what : all) {
      // A law that asks for far more than the limits, so that only the application's clamp keeps
      // the command inside [-2, 3].
      Rig<TestConstant> r(1, TestConstant{1e6f});
      r.cfg.field_min_pu = -2.0f;
      r.cfg.field_max_pu = 3.0f;
      r.cfg.safe_field_pu = 0.5f;
      r.cfg.safe_action = action;
      r.cfg.overrun_budget_us = 100;
      r.cfg.measurement_max_pu = 2.0f;
      if (what == Inject::config) r.cfg.period_us = 0;
      r.build();
      r.step();
      r.setpoint(1.0f, true);
      for (int k = 0; k < 20; ++k) r.step_meas(1.0f);
      switch (what) {
        case Inject::timeout: for (int k = 0; k < 5; ++k) r.step(); break;
        case Inject::e2e_crc: {
          can::Frame f = r.meas_frame(1.0f);
          f.data[0] ^= 1;
          r.step_frame(f);
        } break;
        case Inject::e2e_length: {
          can::Frame f = r.meas_frame(1.0f);
          f.dlc = 2;
          r.step_frame(f);
        } break;
        case Inject::e2e_jump: r.meas_ctr = static_cast<std::uint8_t>(r.meas_ctr + 8); r.step_meas(1.0f); break;
        case Inject::range: r.step_meas(2.5f); break;
        case Inject::non_finite: r.laws[0].value = std::numeric_limits<float>::infinity(); r.step_meas(1.0f); break;
        case Inject::overrun: r.hal.advance_per_call_us = 1000; r.step_meas(1.0f); r.step_meas(1.0f); break;
        case Inject::config: break;
      }
      for (int k = 0; k < 3000; ++k) r.step_meas(1.0f);
      const int cls = static_cast<int>(what);
      EXPECT_EQ(r.state(), State::fault) << cls;
      for (const auto& c : r.commands()) {
        ASSERT_GE(c.field_voltage_pu, -2.0f - 0.0005f) << cls;
        ASSERT_LE(c.field_voltage_pu, 3.0f + 0.0005f) << cls;
      }
      if (action == SafeAction::ramp && what != Inject::config) {
        EXPECT_NEAR(r.last_command().field_voltage_pu, 0.5f, 0.0005f) << cls;
      }
    }
  }
}

}  // namespace
