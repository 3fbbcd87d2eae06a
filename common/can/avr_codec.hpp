#pragma once
// Typed encode/decode of the fopid-avr messages. encode_* fill the payload, saturate physical
// values to the DBC range and apply E2E protection; decode_* expect a frame that has passed
// E2eReceiver::check (length and CRC) and verify the range of every signal.
#include <cstdint>

#include "common/can/avr_messages.hpp"
#include "common/can/codec.hpp"
#include "common/can/e2e.hpp"
#include "common/can/frame.hpp"
#include "common/can/signal.hpp"

namespace fopid::can::avr {

struct Measurement {
  float terminal_voltage_pu = 0.0f;
};
struct FieldCommand {
  float field_voltage_pu = 0.0f;
  std::uint8_t state = 0;
};
struct SetPoint {
  float voltage_ref_pu = 0.0f;
  bool enable = false;
};
struct DesignSelect {
  std::uint8_t design_index = 0;
};
struct Status {
  std::uint8_t state = 0;
  std::uint8_t fault_flags = 0;
  std::uint8_t bad_frames = 0;
  std::uint8_t stale_frames = 0;
  std::uint8_t missed_frames = 0;
  std::uint8_t overruns = 0;
  std::uint16_t loop_time_us = 0;  // carried in 4 us steps, saturated at 1020 us
};
struct Status2 {
  std::uint8_t active_design = 0;
  std::uint16_t loop_time_max_us = 0;
  std::uint8_t error_frames = 0;
  std::uint8_t tx_failures = 0;
  std::uint8_t rx_dropped = 0;
  std::uint8_t timeouts = 0;
};

// The two halves of a fault record as they are on the wire (fault_report.hpp splits and joins).
struct FaultReport {
  std::uint8_t cause = 0;            // FaultCause code, 1..8
  std::uint32_t pc = 0;
  std::uint16_t cfsr_mem_bus = 0;    // CFSR bits 0..15
};
struct FaultReport2 {
  std::uint8_t hfsr_flags = 0;       // HFSR's defined bits, mapped as the DBC comment says
  std::uint32_t lr = 0;
  std::uint16_t cfsr_usage = 0;      // CFSR bits 16..31
};

enum class DecodeStatus : std::uint8_t { ok, wrong_id, wrong_length, out_of_range };

namespace detail {
constexpr Frame blank(const MessageSpec& m) {
  Frame f{};
  f.id = m.id;
  f.dlc = m.dlc;
  return f;
}
constexpr DecodeStatus precheck(const Frame& f, const MessageSpec& m) {
  if (f.id != m.id || f.extended || f.error) return DecodeStatus::wrong_id;
  if (f.dlc != m.dlc) return DecodeStatus::wrong_length;
  for (std::uint8_t i = 2; i < m.signal_count; ++i) {
    if (!in_range(m.signals[i], physical_get(f, m.signals[i]))) return DecodeStatus::out_of_range;
  }
  return DecodeStatus::ok;
}
constexpr std::uint8_t u8(const Frame& f, const SignalSpec& s) {
  return static_cast<std::uint8_t>(raw_get(f, s));
}
}  // namespace detail

constexpr Frame encode(const Measurement& v, std::uint8_t counter) {
  Frame f = detail::blank(kMeasurement);
  physical_set(f, kMeasTerminalVoltage, v.terminal_voltage_pu);
  e2e_protect(f, kMeasurement, counter);
  return f;
}
constexpr Frame encode(const FieldCommand& v, std::uint8_t counter) {
  Frame f = detail::blank(kFieldCommand);
  raw_set(f, kCmdState, v.state);
  physical_set(f, kCmdFieldVoltage, v.field_voltage_pu);
  e2e_protect(f, kFieldCommand, counter);
  return f;
}
constexpr Frame encode(const SetPoint& v, std::uint8_t counter) {
  Frame f = detail::blank(kSetPoint);
  raw_set(f, kSpEnable, v.enable ? 1u : 0u);
  physical_set(f, kSpVoltageRef, v.voltage_ref_pu);
  e2e_protect(f, kSetPoint, counter);
  return f;
}
constexpr Frame encode(const DesignSelect& v, std::uint8_t counter) {
  Frame f = detail::blank(kDesignSelect);
  raw_set(f, kDsDesignIndex, v.design_index);
  e2e_protect(f, kDesignSelect, counter);
  return f;
}
constexpr Frame encode(const Status& v, std::uint8_t counter) {
  Frame f = detail::blank(kStatus);
  raw_set(f, kStState, v.state);
  raw_set(f, kStFaultFlags, v.fault_flags);
  raw_set(f, kStBadFrames, v.bad_frames);
  raw_set(f, kStStaleFrames, v.stale_frames);
  raw_set(f, kStMissedFrames, v.missed_frames);
  raw_set(f, kStOverruns, v.overruns);
  physical_set(f, kStLoopTime, static_cast<float>(v.loop_time_us));
  e2e_protect(f, kStatus, counter);
  return f;
}
constexpr Frame encode(const Status2& v, std::uint8_t counter) {
  Frame f = detail::blank(kStatus2);
  raw_set(f, kS2ActiveDesign, v.active_design);
  raw_set(f, kS2LoopTimeMax, v.loop_time_max_us);
  raw_set(f, kS2ErrorFrames, v.error_frames);
  raw_set(f, kS2TxFailures, v.tx_failures);
  raw_set(f, kS2RxDropped, v.rx_dropped);
  raw_set(f, kS2Timeouts, v.timeouts);
  e2e_protect(f, kStatus2, counter);
  return f;
}

constexpr Frame encode(const FaultReport& v, std::uint8_t counter) {
  Frame f = detail::blank(kFaultReport);
  raw_set(f, kFrCause, v.cause);
  raw_set(f, kFrPc, v.pc);
  raw_set(f, kFrCfsrMemBus, v.cfsr_mem_bus);
  e2e_protect(f, kFaultReport, counter);
  return f;
}
constexpr Frame encode(const FaultReport2& v, std::uint8_t counter) {
  Frame f = detail::blank(kFaultReport2);
  raw_set(f, kF2HfsrFlags, v.hfsr_flags);
  raw_set(f, kF2Lr, v.lr);
  raw_set(f, kF2CfsrUsage, v.cfsr_usage);
  e2e_protect(f, kFaultReport2, counter);
  return f;
}

constexpr DecodeStatus decode(const Frame& f, Measurement& out) {
  const DecodeStatus s = detail::precheck(f, kMeasurement);
  if (s == DecodeStatus::ok) out.terminal_voltage_pu = physical_get(f, kMeasTerminalVoltage);
  return s;
}
constexpr DecodeStatus decode(const Frame& f, FieldCommand& out) {
  const DecodeStatus s = detail::precheck(f, kFieldCommand);
  if (s == DecodeStatus::ok) {
    out.state = detail::u8(f, kCmdState);
    out.field_voltage_pu = physical_get(f, kCmdFieldVoltage);
  }
  return s;
}
constexpr DecodeStatus decode(const Frame& f, SetPoint& out) {
  const DecodeStatus s = detail::precheck(f, kSetPoint);
  if (s == DecodeStatus::ok) {
    out.enable = raw_get(f, kSpEnable) != 0u;
    out.voltage_ref_pu = physical_get(f, kSpVoltageRef);
  }
  return s;
}
constexpr DecodeStatus decode(const Frame& f, DesignSelect& out) {
  const DecodeStatus s = detail::precheck(f, kDesignSelect);
  if (s == DecodeStatus::ok) out.design_index = detail::u8(f, kDsDesignIndex);
  return s;
}
constexpr DecodeStatus decode(const Frame& f, Status& out) {
  const DecodeStatus s = detail::precheck(f, kStatus);
  if (s == DecodeStatus::ok) {
    out.state = detail::u8(f, kStState);
    out.fault_flags = detail::u8(f, kStFaultFlags);
    out.bad_frames = detail::u8(f, kStBadFrames);
    out.stale_frames = detail::u8(f, kStStaleFrames);
    out.missed_frames = detail::u8(f, kStMissedFrames);
    out.overruns = detail::u8(f, kStOverruns);
    out.loop_time_us = static_cast<std::uint16_t>(physical_get(f, kStLoopTime));
  }
  return s;
}
constexpr DecodeStatus decode(const Frame& f, Status2& out) {
  const DecodeStatus s = detail::precheck(f, kStatus2);
  if (s == DecodeStatus::ok) {
    out.active_design = detail::u8(f, kS2ActiveDesign);
    out.loop_time_max_us = static_cast<std::uint16_t>(raw_get(f, kS2LoopTimeMax));
    out.error_frames = detail::u8(f, kS2ErrorFrames);
    out.tx_failures = detail::u8(f, kS2TxFailures);
    out.rx_dropped = detail::u8(f, kS2RxDropped);
    out.timeouts = detail::u8(f, kS2Timeouts);
  }
  return s;
}

// 32-bit fields are read as raw integers: a float holds only 24 bits of them.
constexpr DecodeStatus decode(const Frame& f, FaultReport& out) {
  const DecodeStatus s = detail::precheck(f, kFaultReport);
  if (s == DecodeStatus::ok) {
    out.cause = detail::u8(f, kFrCause);
    out.pc = raw_get(f, kFrPc);
    out.cfsr_mem_bus = static_cast<std::uint16_t>(raw_get(f, kFrCfsrMemBus));
  }
  return s;
}
constexpr DecodeStatus decode(const Frame& f, FaultReport2& out) {
  const DecodeStatus s = detail::precheck(f, kFaultReport2);
  if (s == DecodeStatus::ok) {
    out.hfsr_flags = detail::u8(f, kF2HfsrFlags);
    out.lr = raw_get(f, kF2Lr);
    out.cfsr_usage = static_cast<std::uint16_t>(raw_get(f, kF2CfsrUsage));
  }
  return s;
}

}  // namespace fopid::can::avr
