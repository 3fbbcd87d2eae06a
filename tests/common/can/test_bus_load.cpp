// Bus load of the protocol on classic CAN at 500 kbit/s with the control loop at 1 kHz.
#include <gtest/gtest.h>

#include "common/can/bus_load.hpp"

namespace {

using namespace fopid::can;

TEST(BusLoad, WorstCaseFrameLengthsMatchDavisEtAl2007) {
  // Published worst cases (Davis et al. 2007, section 3): 135 bits for 8 data bytes with an
  // 11-bit identifier, 160 bits with a 29-bit identifier; 55 bits for 0 data bytes (standard).
  EXPECT_EQ(frame_bits_worst_case(8, false), 135u);
  EXPECT_EQ(frame_bits_worst_case(8, true), 160u);
  EXPECT_EQ(frame_bits_worst_case(0, false), 55u);
  EXPECT_EQ(frame_bits_nominal(8, false), 111u);
}

TEST(BusLoad, ProtocolAt1kHzOn500kbit) {
  // By hand: measurement 5 bytes (105 bits worst case: 8*5 + 47 + floor(73/4)) and command 4 bytes
  // (95 bits), 1000/s: 105000 + 95000; status 8 bytes at 100/s: 13500; status2 8 bytes and
  // set-point 5 bytes at 10/s: 1350 + 1050. Sum 215900 bit/s = 43.18 % of 500 kbit/s worst case;
  // without stuffing 87000 + 79000 + 11100 + 1110 + 870 = 179080 bit/s = 35.816 %.
  EXPECT_EQ(frame_bits_worst_case(5, false), 105u);
  EXPECT_NEAR(avr_bus_load(kDefaultBitrate_bit_s, true), 0.4318, 1e-9);
  EXPECT_NEAR(avr_bus_load(kDefaultBitrate_bit_s, false), 0.35816, 1e-9);
  EXPECT_LT(avr_bus_load(kDefaultBitrate_bit_s, true), 0.5) << "leave half the bus to others";
}

}  // namespace
