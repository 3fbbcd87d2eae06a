#pragma once
// What the control application reports. Its states and fault causes are the bus's
// (common/can/avr_enums.hpp: Cmd_State, St_State, St_FaultFlags of avr.dbc).
#include <cstdint>

#include "common/can/avr_enums.hpp"

namespace fopid::fw {

using State = can::avr::CtrlState;
namespace fault = can::avr::fault;

constexpr const char* state_name(State s) {
  const char* name = can::avr::state_name(s);
  return name != nullptr ? name : "?";
}

// Everything the application reports; counters are 32-bit here and sent modulo 256 on the bus.
struct AppStatus {
  State state = State::init;
  std::uint8_t fault_flags = 0;  // causes of the current (or, after recovery, the last) fault
  std::uint32_t bad_frames = 0;     // wrong length, CRC, counter jump or range
  std::uint32_t stale_frames = 0;   // repeated counter
  std::uint32_t missed_frames = 0;  // frames lost according to counter gaps
  std::uint32_t overruns = 0;
  std::uint32_t timeouts = 0;
  std::uint32_t error_frames = 0;
  std::uint32_t tx_failures = 0;
  std::uint32_t ignored_frames = 0;  // identifiers the controller does not receive
  std::uint32_t faults_entered = 0;
  std::uint32_t loop_time_us = 0;
  std::uint32_t loop_time_max_us = 0;
  std::uint64_t steps = 0;
  std::uint8_t active_design = 0;
  bool enabled = false;
  float measurement_pu = 0.0f;
  float target_setpoint_pu = 0.0f;
  float setpoint_pu = 0.0f;  // after the rate limiter
  float field_cmd_pu = 0.0f;
};

}  // namespace fopid::fw
