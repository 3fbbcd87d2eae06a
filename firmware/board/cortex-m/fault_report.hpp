#pragma once
// The fault record of cortex-m/fault.cpp as the bus carries it (AVR_FaultReport and
// AVR_FaultReport2, common/can/fault_report.hpp). Shared by every Cortex-M board that reports the
// previous run's fault after its reset.
#include <cstdint>

#include "common/can/avr_enums.hpp"
#include "common/can/fault_report.hpp"
#include "firmware/board/cortex-m/startup.hpp"

namespace fopid::board {

// The two frames of the report. MMFAR and BFAR stay in RAM: the DBC has no room for them, and
// CFSR's MMARVALID/BFARVALID say when they were valid.
inline can::avr::FaultReportFrames fault_report_frames(const FaultRecord& r) {
  can::avr::BootFault f;
  f.cause = static_cast<std::uint8_t>(r.cause);
  f.pc = r.pc;
  f.lr = r.lr;
  f.cfsr = r.cfsr;
  f.hfsr = r.hfsr;
  // Sent once per boot: no sequence for a receiver to follow (avr.dbc, AVR_FaultReport).
  return can::avr::encode(f, 0);
}

}  // namespace fopid::board
