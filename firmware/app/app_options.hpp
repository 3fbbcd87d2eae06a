#pragma once
// What an operator chooses for the application (fopid-ctrl's flags, a SIL scenario's controller
// arguments), and the one rule that turns it and a coefficient table into an AppConfig. Plain
// data, freestanding: every host that configures the application goes through make_app_config,
// so an in-process reference and the Linux controller cannot configure it differently.
#include <cstdint>

#include "common/can/avr_messages.hpp"
#include "firmware/app/app_config.hpp"

namespace fopid::fw {

struct AppOptions {
  int design = 0;                        // initial design index
  int timeout_periods = 3;
  int recovery_valid_measurements = 0;   // 0: recovery by an enable toggle only
  int max_delta_counter = 3;
  SafeAction safe_action = SafeAction::ramp;
  float safe_field_pu = 0.0f;
  float safe_ramp_pu_per_s = 2.0f;
  bool field_min_set = false;            // otherwise the design's saturation, within the DBC range
  float field_min_pu = 0.0f;
  bool field_max_set = false;
  float field_max_pu = 0.0f;
  float initial_setpoint_pu = 1.0f;
  float setpoint_rate_pu_per_s = 0.5f;
  bool enabled_at_start = false;
  DerivativeOn derivative_on = DerivativeOn::error;
  bool realtime = false;                 // lockstep otherwise: its steps have no wall clock
  long overrun_budget_us = -1;           // realtime only; -1: one period
};

// The period of a table's ts_s as the application runs it: whole microseconds in [50 us, 1 s],
// 0 when ts_s is not one (within 1e-3 of a period).
constexpr std::uint32_t period_us_of(float ts_s) {
  const double period = static_cast<double>(ts_s) * 1e6;
  if (!(period >= 49.5 && period <= 1000000.5)) return 0;
  const auto us = static_cast<std::uint32_t>(period + 0.5);
  const double off = period - static_cast<double>(us);
  return (off < 0.0 ? -off : off) > 1e-3 * period ? 0 : us;
}

// design_out_*_pu: the initial design's command saturation in engineering units. Integer options
// are taken as the flag parser bounded them; the result is checked by first_invalid_field().
constexpr AppConfig make_app_config(const AppOptions& o, std::uint32_t period_us, float design_out_min_pu,
                                    float design_out_max_pu) {
  const auto& vf = can::avr::kCmdFieldVoltage;
  AppConfig c{};
  c.period_us = period_us;
  c.timeout_periods = static_cast<std::uint8_t>(o.timeout_periods);
  c.recovery_valid_measurements = static_cast<std::uint16_t>(o.recovery_valid_measurements);
  c.max_delta_counter = static_cast<std::uint8_t>(o.max_delta_counter);
  c.safe_action = o.safe_action;
  c.safe_field_pu = o.safe_field_pu;
  c.safe_ramp_pu_per_s = o.safe_ramp_pu_per_s;
  c.field_min_pu = o.field_min_set ? o.field_min_pu : (design_out_min_pu > vf.min ? design_out_min_pu : vf.min);
  c.field_max_pu = o.field_max_set ? o.field_max_pu : (design_out_max_pu < vf.max ? design_out_max_pu : vf.max);
  c.setpoint_rate_pu_per_s = o.setpoint_rate_pu_per_s;
  c.initial_setpoint_pu = o.initial_setpoint_pu;
  c.enabled_at_start = o.enabled_at_start;
  c.initial_design = static_cast<std::uint8_t>(o.design);
  c.derivative_on = o.derivative_on;
  c.overrun_budget_us = !o.realtime               ? 0u
                        : o.overrun_budget_us >= 0 ? static_cast<std::uint32_t>(o.overrun_budget_us)
                                                   : period_us;
  return c;
}

}  // namespace fopid::fw
