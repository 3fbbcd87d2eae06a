#pragma once
// A fault record on the bus: cause, PC, LR, CFSR and HFSR of the previous run (132 bits) split over
// AVR_FaultReport and AVR_FaultReport2 (avr.dbc), and joined again by the receiver. CFSR travels
// as two unchanged 16-bit halves; HFSR as a 4-bit flag set, because ARMv7-M defines only three of
// its bits (ARM DDI 0403E B3.2.16: VECTTBL bit 1, FORCED bit 30, DEBUGEVT bit 31). The fourth flag
// says a reserved bit was set, so a value the mapping cannot carry is flagged instead of hidden.
#include <cstdint>

#include "common/can/avr_codec.hpp"
#include "common/can/frame.hpp"

namespace fopid::can::avr {

struct BootFault {
  std::uint8_t cause = 0;  // FaultCause code
  std::uint32_t pc = 0;
  std::uint32_t lr = 0;
  std::uint32_t cfsr = 0;
  std::uint32_t hfsr = 0;
};

inline constexpr std::uint32_t kHfsrVectTbl = 1u << 1;
inline constexpr std::uint32_t kHfsrForced = 1u << 30;
inline constexpr std::uint32_t kHfsrDebugEvt = 1u << 31;
inline constexpr std::uint32_t kHfsrDefined = kHfsrVectTbl | kHfsrForced | kHfsrDebugEvt;

namespace hfsr_flag {
inline constexpr std::uint8_t vecttbl = 1u << 0;
inline constexpr std::uint8_t forced = 1u << 1;
inline constexpr std::uint8_t debugevt = 1u << 2;
inline constexpr std::uint8_t reserved_set = 1u << 3;
}  // namespace hfsr_flag

constexpr std::uint8_t hfsr_flags(std::uint32_t hfsr) {
  std::uint8_t f = 0;
  if ((hfsr & kHfsrVectTbl) != 0u) f |= hfsr_flag::vecttbl;
  if ((hfsr & kHfsrForced) != 0u) f |= hfsr_flag::forced;
  if ((hfsr & kHfsrDebugEvt) != 0u) f |= hfsr_flag::debugevt;
  if ((hfsr & ~kHfsrDefined) != 0u) f |= hfsr_flag::reserved_set;
  return f;
}

// The defined bits back; a reserved bit cannot be restored (see hfsr_flag::reserved_set).
constexpr std::uint32_t hfsr_of_flags(std::uint8_t flags) {
  std::uint32_t h = 0;
  if ((flags & hfsr_flag::vecttbl) != 0u) h |= kHfsrVectTbl;
  if ((flags & hfsr_flag::forced) != 0u) h |= kHfsrForced;
  if ((flags & hfsr_flag::debugevt) != 0u) h |= kHfsrDebugEvt;
  return h;
}

struct FaultReportFrames {
  Frame first;   // AVR_FaultReport
  Frame second;  // AVR_FaultReport2, sent right after the first
};

// Sent once per boot, so both frames carry the same counter (0 on the boards).
constexpr FaultReportFrames encode(const BootFault& v, std::uint8_t counter) {
  FaultReport a;
  a.cause = v.cause;
  a.pc = v.pc;
  a.cfsr_mem_bus = static_cast<std::uint16_t>(v.cfsr & 0xFFFFu);
  FaultReport2 b;
  b.hfsr_flags = hfsr_flags(v.hfsr);
  b.lr = v.lr;
  b.cfsr_usage = static_cast<std::uint16_t>(v.cfsr >> 16);
  return {encode(a, counter), encode(b, counter)};
}

// ok when both frames decode; `out.hfsr` then holds the defined HFSR bits only.
constexpr DecodeStatus decode(const Frame& first, const Frame& second, BootFault& out) {
  FaultReport a;
  DecodeStatus s = decode(first, a);
  if (s != DecodeStatus::ok) return s;
  FaultReport2 b;
  s = decode(second, b);
  if (s != DecodeStatus::ok) return s;
  out.cause = a.cause;
  out.pc = a.pc;
  out.lr = b.lr;
  out.cfsr = static_cast<std::uint32_t>(a.cfsr_mem_bus) | (static_cast<std::uint32_t>(b.cfsr_usage) << 16);
  out.hfsr = hfsr_of_flags(b.hfsr_flags);
  return DecodeStatus::ok;
}

}  // namespace fopid::can::avr
