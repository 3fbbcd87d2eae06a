#pragma once
// The application's command-line flags, bound to AppOptions: names, help, ranges and defaults in
// one place for fopid-ctrl (firmware/board/linux) and for the controller arguments of a SIL
// scenario (hil/runner), which must mean exactly what they mean to fopid-ctrl. Host only (CLI11);
// no board image includes it.
#include <CLI/CLI.hpp>

#include <map>
#include <string>

#include "firmware/app/app_options.hpp"

namespace fopid::fw {

inline void add_app_flags(CLI::App& cli, AppOptions& o) {
  const std::map<std::string, SafeAction> safe{{"hold", SafeAction::hold}, {"ramp", SafeAction::ramp}};
  const std::map<std::string, DerivativeOn> derivative{{"error", DerivativeOn::error},
                                                       {"measurement", DerivativeOn::measurement}};
  cli.add_option("--design", o.design, "initial design index in the file")->check(CLI::Range(0, 15));
  cli.add_option("--timeout-periods", o.timeout_periods, "periods without a valid measurement before FAULT")
      ->check(CLI::Range(1, 255));
  cli.add_option("--recovery", o.recovery_valid_measurements,
                 "automatic recovery after N valid measurements; 0 = enable toggle only")
      ->check(CLI::Range(0, 65535));
  cli.add_option("--max-delta", o.max_delta_counter, "largest accepted E2E counter step (1 = no frame loss tolerated)")
      ->check(CLI::Range(1, 15));
  cli.add_option("--safe", o.safe_action, "field command outside RUN: hold (last value) or ramp (to --safe-level)")
      ->transform(CLI::CheckedTransformer(safe).description(""))
      ->type_name("{hold,ramp}")
      ->default_str("hold");
  cli.add_option("--safe-level", o.safe_field_pu, "safe field command, pu");
  cli.add_option("--safe-ramp", o.safe_ramp_pu_per_s, "ramp rate to the safe level, pu/s");
  cli.add_option_function<float>(
      "--field-min", [&o](const float& v) { o.field_min_pu = v, o.field_min_set = true; },
      "field command lower limit, pu (default: design saturation)");
  cli.add_option_function<float>(
      "--field-max", [&o](const float& v) { o.field_max_pu = v, o.field_max_set = true; },
      "field command upper limit, pu (default: design saturation)");
  cli.add_option("--setpoint", o.initial_setpoint_pu, "initial voltage set-point, pu");
  cli.add_option("--setpoint-rate", o.setpoint_rate_pu_per_s, "set-point rate limit, pu/s");
  cli.add_flag("--enable", o.enabled_at_start, "start enabled (otherwise wait for AVR_SetPoint with enable = 1)");
  cli.add_option("--derivative", o.derivative_on, "derivative acts on the error or on the measurement (no set-point kick)")
      ->transform(CLI::CheckedTransformer(derivative).description(""))
      ->type_name("{error,measurement}")
      ->default_str("error");
  cli.add_option("--overrun-budget-us", o.overrun_budget_us,
                 "realtime: loop time above this is an overrun fault (default: one period)")
      ->check(CLI::Range(0L, 10000000L))
      ->default_str("one period");
}

// The flag that sets an AppConfig field, for messages about a configuration first_invalid_field()
// rejects; the field itself when no flag sets it.
inline std::string app_flag_of(const std::string& field) {
  static const std::map<std::string, std::string> flags{
      {"timeout_periods", "--timeout-periods"},  {"max_delta_counter", "--max-delta"},
      {"field_min_pu", "--field-min"},           {"field_max_pu", "--field-max"},
      {"safe_field_pu", "--safe-level"},         {"safe_ramp_pu_per_s", "--safe-ramp"},
      {"setpoint_rate_pu_per_s", "--setpoint-rate"}, {"initial_setpoint_pu", "--setpoint"},
      {"period_us", "ts_s of the coefficient file"}};
  const auto it = flags.find(field);
  return it != flags.end() ? it->second : field;
}

}  // namespace fopid::fw
