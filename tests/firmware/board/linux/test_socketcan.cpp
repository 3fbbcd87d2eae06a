// SocketCAN driver error paths and frame conversion. The build machines' kernel has no AF_CAN:
// there the driver must say so clearly; on a kernel with CAN the same tests check the other branch.
#include <gtest/gtest.h>

#include <linux/can.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <string>

#include "firmware/board/linux/rx_filters.hpp"
#include "firmware/board/linux/socketcan.hpp"

namespace {

using namespace fopid::board::linux_can;

// Independent probe of the kernel, not through the driver.
bool kernel_has_af_can() {
  const int fd = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd >= 0) {
    ::close(fd);
    return true;
  }
  return errno != EAFNOSUPPORT;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(SocketCan, InvalidInterfaceNamesAreRejected) {
  EXPECT_TRUE(contains(check_interface_name(""), "empty"));
  EXPECT_TRUE(contains(check_interface_name("averyveryverylongname0"), "longer than 15"));
  EXPECT_TRUE(contains(check_interface_name("vcan/0"), "invalid character"));
  EXPECT_TRUE(check_interface_name("vcan0").empty());
  SocketCan bus;
  std::string err;
  EXPECT_FALSE(bus.open("", controller_rx_filters(), err));
  EXPECT_TRUE(contains(err, "empty")) << err;
  EXPECT_FALSE(bus.is_open());
}

TEST(SocketCan, MissingInterfaceIsNamedInTheError) {
  SocketCan bus;
  std::string err;
  EXPECT_FALSE(bus.open("fopidnone7", controller_rx_filters(), err));
  EXPECT_TRUE(contains(err, "'fopidnone7' does not exist")) << err;
  EXPECT_TRUE(contains(err, "type vcan")) << err;
  EXPECT_FALSE(bus.is_open());
}

TEST(SocketCan, KernelWithoutAfCanGivesAClearError) {
  std::string err;
  const int fd = open_raw_socket(err);
  if (kernel_has_af_can()) {
    EXPECT_GE(fd, 0) << err;
    if (fd >= 0) ::close(fd);
  } else {
    EXPECT_EQ(fd, -1);
    EXPECT_TRUE(contains(err, "no SocketCAN support")) << err;
    EXPECT_TRUE(contains(err, "EAFNOSUPPORT")) << err;
  }
}

TEST(SocketCan, LoopbackIsNotACanInterface) {
  EXPECT_FALSE(interface_is_can("lo"));
  SocketCan bus;
  std::string err;
  EXPECT_FALSE(bus.open("lo", controller_rx_filters(), err));
  if (kernel_has_af_can()) {
    EXPECT_TRUE(contains(err, "'lo' is not a CAN interface")) << err;
  } else {
    EXPECT_TRUE(contains(err, "no SocketCAN support")) << err;
  }
}

TEST(SocketCan, ClosedSocketNeverBlocksOrPretends) {
  SocketCan bus;
  fopid::can::Frame f{};
  EXPECT_EQ(bus.read(f), SocketCan::Read::failed);
  EXPECT_FALSE(bus.write(f));
  EXPECT_EQ(bus.read_wait(f, 50), SocketCan::Read::failed);
}

TEST(SocketCan, FrameConversionBothWays) {
  fopid::can::Frame f{};
  f.id = 0x140;
  f.dlc = 8;
  for (int i = 0; i < 8; ++i) f.data[i] = static_cast<std::uint8_t>(0x11 * (i + 1));
  const struct can_frame k = to_kernel(f);
  EXPECT_EQ(k.can_id, 0x140u);
  EXPECT_EQ(k.len, 8);
  const auto back = from_kernel(k);
  EXPECT_EQ(back.id, 0x140u);
  EXPECT_FALSE(back.extended);
  EXPECT_FALSE(back.error);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(back.data[i], f.data[i]);

  f.extended = true;
  f.id = 0x1ABCDEF;
  f.dlc = 2;
  const struct can_frame ke = to_kernel(f);
  EXPECT_EQ(ke.can_id, 0x1ABCDEFu | CAN_EFF_FLAG);
  const auto be = from_kernel(ke);
  EXPECT_TRUE(be.extended);
  EXPECT_EQ(be.id, 0x1ABCDEFu);
  EXPECT_EQ(be.dlc, 2);
  EXPECT_EQ(be.data[2], 0) << "bytes beyond the DLC are cleared";

  struct can_frame err {};
  err.can_id = CAN_ERR_FLAG | 0x004;  // controller problems
  err.len = 8;
  const auto ef = from_kernel(err);
  EXPECT_TRUE(ef.error);
  EXPECT_EQ(ef.id, 0x004u);

  struct can_frame big {};
  big.can_id = 0x100;
  big.len = 15;  // malformed length from a buggy driver
  EXPECT_EQ(from_kernel(big).dlc, 8);
}

}  // namespace
