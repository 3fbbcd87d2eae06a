#pragma once
// Configuration of the control application. Plain data, validated once at INIT; an invalid
// configuration keeps the application in FAULT (flag invalid_config) with the safe command.
#include <cstdint>

#include "common/can/avr_messages.hpp"

namespace fopid::fw {

// What the field command does outside RUN (WAIT_FOR_MEASUREMENT and FAULT).
enum class SafeAction : std::uint8_t {
  hold,  // keep the last command: the generator keeps its excitation
  ramp,  // move to safe_field_pu at safe_ramp_pu_per_s
};

// Where the derivative acts. On the error, a set-point step reaches the derivative (the
// "derivative kick" the paper shows for mu > 1); on the measurement it does not.
enum class DerivativeOn : std::uint8_t { error, measurement };

struct AppConfig {
  std::uint32_t period_us = 1000;              // control period Ts
  std::uint8_t timeout_periods = 3;            // RUN -> FAULT after this many periods without a valid measurement
  std::uint16_t recovery_valid_measurements = 0;  // >0: automatic recovery after N consecutive valid
                                                  // measurements; 0: only an enable 1->0->1 toggle
  std::uint8_t max_delta_counter = 3;          // E2E: largest accepted counter step (2 lost frames)
  std::uint32_t overrun_budget_us = 1000;      // loop time above this is an overrun; 0 disables the check
  SafeAction safe_action = SafeAction::ramp;
  float safe_field_pu = 0.0f;
  float safe_ramp_pu_per_s = 2.0f;
  float field_min_pu = -10.0f;                 // limits of the field command in every state
  float field_max_pu = 10.0f;
  float setpoint_rate_pu_per_s = 0.5f;         // set-point rate limit
  float setpoint_min_pu = 0.0f;
  float setpoint_max_pu = 1.5f;
  float measurement_min_pu = 0.0f;             // plausibility range inside the DBC range
  float measurement_max_pu = 3.0f;
  float initial_setpoint_pu = 1.0f;
  bool enabled_at_start = false;               // otherwise wait for an AVR_SetPoint with enable = 1
  std::uint8_t initial_design = 0;
  DerivativeOn derivative_on = DerivativeOn::error;
  std::uint8_t rx_frames_per_step = 16;        // bounds the receive work of one step
  std::uint16_t status_divider = 10;           // AVR_Status every N steps (10 ms at 1 kHz, as in the DBC)
  std::uint16_t status2_divider = 100;         // AVR_Status2 every N steps
};

namespace detail {
constexpr bool finite(float x) { return x == x && x - x == 0.0f; }
constexpr bool within(float x, float lo, float hi) { return finite(x) && x >= lo && x <= hi; }
}  // namespace detail

// nullptr when valid, otherwise the name of the first offending field.
constexpr const char* first_invalid_field(const AppConfig& c) {
  const auto& vt = can::avr::kMeasTerminalVoltage;
  const auto& vf = can::avr::kCmdFieldVoltage;
  const auto& vr = can::avr::kSpVoltageRef;
  if (c.period_us < 50 || c.period_us > 1000000) return "period_us";
  if (c.timeout_periods < 1) return "timeout_periods";
  if (c.max_delta_counter < 1 || c.max_delta_counter > 15) return "max_delta_counter";
  if (!detail::within(c.field_min_pu, vf.min, vf.max)) return "field_min_pu";
  if (!detail::within(c.field_max_pu, c.field_min_pu, vf.max) || !(c.field_max_pu > c.field_min_pu)) {
    return "field_max_pu";
  }
  if (!detail::within(c.safe_field_pu, c.field_min_pu, c.field_max_pu)) return "safe_field_pu";
  if (!detail::finite(c.safe_ramp_pu_per_s) || !(c.safe_ramp_pu_per_s > 0.0f)) return "safe_ramp_pu_per_s";
  if (!detail::finite(c.setpoint_rate_pu_per_s) || !(c.setpoint_rate_pu_per_s > 0.0f)) {
    return "setpoint_rate_pu_per_s";
  }
  if (!detail::within(c.setpoint_min_pu, vr.min, vr.max)) return "setpoint_min_pu";
  if (!detail::within(c.setpoint_max_pu, c.setpoint_min_pu, vr.max)) return "setpoint_max_pu";
  if (!detail::within(c.measurement_min_pu, vt.min, vt.max)) return "measurement_min_pu";
  if (!detail::within(c.measurement_max_pu, vt.min, vt.max) || !(c.measurement_max_pu > c.measurement_min_pu)) {
    return "measurement_max_pu";
  }
  if (!detail::within(c.initial_setpoint_pu, c.setpoint_min_pu, c.setpoint_max_pu)) return "initial_setpoint_pu";
  if (c.rx_frames_per_step < 1) return "rx_frames_per_step";
  if (c.status_divider < 1) return "status_divider";
  if (c.status2_divider < 1) return "status2_divider";
  return nullptr;
}

static_assert(first_invalid_field(AppConfig{}) == nullptr, "defaults must be valid");

}  // namespace fopid::fw
