// The fault report on the bus: byte layout of AVR_FaultReport and AVR_FaultReport2 against payloads
// written out by hand (CRCs from an independent bitwise CRC-8/SAE-J1850 over data ID and bytes
// 1..7), the HFSR flag mapping of the DBC comment, and split/join of a record.
#include "common/can/fault_report.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <cstdint>

#include "common/can/avr_codec.hpp"
#include "common/can/avr_messages.hpp"
#include "common/can/e2e.hpp"

namespace {

using namespace fopid::can;
using namespace fopid::can::avr;

// HardFault escalated from a precise bus error with a valid BFAR, after a division by zero had been
// flagged: CFSR = DIVBYZERO (25) | BFARVALID (15) | PRECISERR (9), HFSR = FORCED (30).
constexpr BootFault kRecord{1, 0x12345678u, 0x9ABCDEF1u, 0x02008200u, 0x40000000u};

void expect_frame(const Frame& f, std::uint32_t id, const std::array<std::uint8_t, 8>& expected) {
  EXPECT_EQ(f.id, id);
  EXPECT_EQ(f.dlc, 8);
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(f.data[i], expected[i]) << "byte " << i;
}

TEST(FaultReport, FirstFrameLayout) {
  expect_frame(encode(kRecord, 3).first, 0x150u, {0x92, 0x13, 0x78, 0x56, 0x34, 0x12, 0x00, 0x82});
}

TEST(FaultReport, SecondFrameLayout) {
  expect_frame(encode(kRecord, 3).second, 0x151u, {0x96, 0x23, 0xF1, 0xDE, 0xBC, 0x9A, 0x00, 0x02});
}

TEST(FaultReport, BothFramesPassTheirE2eCheckAndNotEachOthers) {
  const FaultReportFrames f = encode(kRecord, 0);
  E2eReceiver rx;
  EXPECT_EQ(rx.check(f.first, kFaultReport).status, E2eStatus::ok);
  E2eReceiver rx2;
  EXPECT_EQ(rx2.check(f.second, kFaultReport2).status, E2eStatus::ok);
  Frame swapped = f.second;
  swapped.id = kFaultReport.id;
  E2eReceiver rx3;
  EXPECT_EQ(rx3.check(swapped, kFaultReport).status, E2eStatus::wrong_crc);
}

TEST(FaultReport, HfsrFlagsFollowTheDbcMapping) {
  EXPECT_EQ(hfsr_flags(0u), 0u);
  EXPECT_EQ(hfsr_flags(1u << 1), hfsr_flag::vecttbl);
  EXPECT_EQ(hfsr_flags(1u << 30), hfsr_flag::forced);
  EXPECT_EQ(hfsr_flags(1u << 31), hfsr_flag::debugevt);
  EXPECT_EQ(hfsr_flags(0xC0000002u), 0x7u);
  // Bits 0 and 2..29 are reserved: carried as one flag, and not restored.
  EXPECT_EQ(hfsr_flags(1u << 0), hfsr_flag::reserved_set);
  EXPECT_EQ(hfsr_flags((1u << 7) | (1u << 30)), hfsr_flag::reserved_set | hfsr_flag::forced);
  EXPECT_EQ(hfsr_of_flags(0xFu), 0xC0000002u);
}

TEST(FaultReport, JoinGivesTheRecordBack) {
  const FaultReportFrames f = encode(kRecord, 0);
  BootFault back;
  ASSERT_EQ(decode(f.first, f.second, back), DecodeStatus::ok);
  EXPECT_EQ(back.cause, kRecord.cause);
  EXPECT_EQ(back.pc, kRecord.pc);
  EXPECT_EQ(back.lr, kRecord.lr);
  EXPECT_EQ(back.cfsr, kRecord.cfsr);
  EXPECT_EQ(back.hfsr, kRecord.hfsr);
  // Full-scale 32-bit values survive: the codec reads them as integers, not through a float.
  const BootFault ones{8, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xC0000002u};
  const FaultReportFrames g = encode(ones, 0);
  ASSERT_EQ(decode(g.first, g.second, back), DecodeStatus::ok);
  EXPECT_EQ(back.pc, 0xFFFFFFFFu);
  EXPECT_EQ(back.lr, 0xFFFFFFFFu);
  EXPECT_EQ(back.cfsr, 0xFFFFFFFFu);
  EXPECT_EQ(back.hfsr, 0xC0000002u);
}

TEST(FaultReport, CauseOutsideTheValueTableIsRejected) {
  for (const std::uint8_t cause : {std::uint8_t{0}, std::uint8_t{9}, std::uint8_t{15}}) {
    BootFault r = kRecord;
    r.cause = cause;
    const FaultReportFrames f = encode(r, 0);
    BootFault back;
    EXPECT_EQ(decode(f.first, f.second, back), DecodeStatus::out_of_range) << int{cause};
  }
}

TEST(FaultReport, FramesInTheWrongOrderAreRejected) {
  const FaultReportFrames f = encode(kRecord, 0);
  BootFault back;
  EXPECT_EQ(decode(f.second, f.first, back), DecodeStatus::wrong_id);
}

}  // namespace
