// The Linux HAL's frame ring (order, bounded size, drops counted) and its clock.
#include <gtest/gtest.h>

#include <cstdint>

#include "firmware/board/linux/linux_hal.hpp"
#include "common/hosted/socketcan.hpp"

namespace {

using namespace fopid::board::linux_can;
using fopid::hosted::SocketCan;

TEST(LinuxHal, RingKeepsOrderAndCountsOverflowAsDropped) {
  SocketCan bus;  // closed: transmit fails, counted by the caller
  LinuxHal hal(bus);
  fopid::can::Frame f{};
  int pushed = 0;
  for (std::uint32_t i = 0; i < 300; ++i) {
    f.id = i;
    pushed += hal.push(f) ? 1 : 0;
  }
  EXPECT_EQ(pushed, 256);
  EXPECT_EQ(hal.rx_dropped(), 44u);
  fopid::can::Frame out{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    ASSERT_TRUE(hal.can_receive(out));
    ASSERT_EQ(out.id, i);
  }
  EXPECT_FALSE(hal.can_receive(out));
  EXPECT_FALSE(hal.can_transmit(f));
}

TEST(LinuxHal, ClockIsMonotonicMicroseconds) {
  SocketCan bus;
  LinuxHal hal(bus);
  const std::uint64_t a = hal.now_us();
  std::uint64_t b = a;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t c = hal.now_us();
    ASSERT_GE(c, b);
    b = c;
  }
  EXPECT_LT(a, 10u * 1000000u) << "time counts from construction";
  hal.watchdog_kick();
  EXPECT_EQ(hal.kicks(), 1u);
}

TEST(LinuxHal, StepClockIsTheRunnersTimeNotTheWallClock) {
  SocketCan bus;
  LinuxHal hal(bus, LinuxHal::Clock::step);
  EXPECT_EQ(hal.now_us(), 0u);
  hal.set_step_time_us(123000);
  // However long the machine takes between two reads, the step clock does not move: a lockstep
  // step's loop time is exactly 0.
  const std::uint64_t a = hal.now_us();
  const std::uint64_t wall0 = monotonic_us();
  while (monotonic_us() - wall0 < 2000) {
  }
  EXPECT_EQ(hal.now_us(), a);
  EXPECT_EQ(a, 123000u);
}

}  // namespace
