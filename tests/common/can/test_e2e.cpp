// E2E protection and receiver checks: CRC over data ID + payload, rolling counter with wrap,
// stale (repeated) and jumped counters, lost-frame counting, wrong length, message confusion.
#include <gtest/gtest.h>

#include <cstdint>

#include "common/can/avr_codec.hpp"
#include "common/can/avr_messages.hpp"
#include "common/can/crc8.hpp"
#include "common/can/e2e.hpp"

namespace {

using namespace fopid::can;
using namespace fopid::can::avr;

TEST(E2e, CrcCoversDataIdLowByteFirstThenPayload) {
  const Frame f = encode(Measurement{1.0f}, 5);
  // Independent computation with the plain CRC function over the documented byte sequence.
  const std::uint8_t seq[] = {0x01, 0x11, f.data[1], f.data[2], f.data[3], f.data[4]};
  EXPECT_EQ(f.data[0], crc8_sae_j1850(seq, sizeof seq));
}

TEST(E2e, AcceptsConsecutiveCountersAcrossTheWrap) {
  E2eReceiver rx(1);
  for (int k = 0; k < 40; ++k) {
    const auto r = rx.check(encode(Measurement{1.0f}, static_cast<std::uint8_t>(k % 16)), kMeasurement);
    ASSERT_EQ(r.status, E2eStatus::ok) << k;
    ASSERT_EQ(r.lost, 0) << k;
  }
}

TEST(E2e, WrapFrom15To0IsOneStepAndReportsLoss) {
  E2eReceiver rx(3);
  ASSERT_EQ(rx.check(encode(Measurement{1.0f}, 14), kMeasurement).status, E2eStatus::ok);
  auto r = rx.check(encode(Measurement{1.0f}, 15), kMeasurement);
  EXPECT_EQ(r.status, E2eStatus::ok);
  EXPECT_EQ(r.lost, 0);
  r = rx.check(encode(Measurement{1.0f}, 0), kMeasurement);
  EXPECT_EQ(r.status, E2eStatus::ok);
  EXPECT_EQ(r.lost, 0);
  r = rx.check(encode(Measurement{1.0f}, 3), kMeasurement);  // 1 and 2 lost: delta 3
  EXPECT_EQ(r.status, E2eStatus::ok);
  EXPECT_EQ(r.lost, 2);
  r = rx.check(encode(Measurement{1.0f}, 7), kMeasurement);  // delta 4 > 3
  EXPECT_EQ(r.status, E2eStatus::wrong_sequence);
  r = rx.check(encode(Measurement{1.0f}, 8), kMeasurement);  // resynchronised on 7
  EXPECT_EQ(r.status, E2eStatus::ok);
}

TEST(E2e, RepeatedCounterIsStale) {
  E2eReceiver rx(2);
  ASSERT_EQ(rx.check(encode(Measurement{1.0f}, 9), kMeasurement).status, E2eStatus::ok);
  EXPECT_EQ(rx.check(encode(Measurement{1.1f}, 9), kMeasurement).status, E2eStatus::repeated);
  EXPECT_EQ(rx.check(encode(Measurement{1.1f}, 10), kMeasurement).status, E2eStatus::ok);
}

TEST(E2e, EverySingleBitFlipIsDetected) {
  const Frame good = encode(SetPoint{1.02f, true}, 6);
  for (int byte = 0; byte < good.dlc; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      Frame f = good;
      f.data[byte] = static_cast<std::uint8_t>(f.data[byte] ^ (1u << bit));
      E2eReceiver rx(15);
      EXPECT_EQ(rx.check(f, kSetPoint).status, E2eStatus::wrong_crc) << byte << ":" << bit;
    }
  }
}

TEST(E2e, WrongLengthIsRejectedBeforeCrc) {
  Frame f = encode(Measurement{1.0f}, 0);
  f.dlc = 3;
  E2eReceiver rx;
  EXPECT_EQ(rx.check(f, kMeasurement).status, E2eStatus::wrong_length);
}

TEST(E2e, DataIdSeparatesMessagesWithIdenticalPayload) {
  // A set-point payload presented as a measurement (same DLC) fails on the data ID alone.
  Frame f = encode(SetPoint{1.0f, false}, 1);
  f.id = kMeasurement.id;
  E2eReceiver rx;
  EXPECT_EQ(rx.check(f, kMeasurement).status, E2eStatus::wrong_crc);
}

TEST(E2e, ResetAcceptsAnyCounter) {
  E2eReceiver rx(1);
  ASSERT_EQ(rx.check(encode(Measurement{1.0f}, 2), kMeasurement).status, E2eStatus::ok);
  rx.reset();
  EXPECT_EQ(rx.check(encode(Measurement{1.0f}, 11), kMeasurement).status, E2eStatus::ok);
}

}  // namespace
