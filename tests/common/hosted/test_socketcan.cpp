// SocketCAN endpoint error paths and frame conversion. The build machines' kernel has no AF_CAN:
// there the driver must say so clearly; on a kernel with CAN the same tests check the other branch.
#include <gtest/gtest.h>

#include <linux/can.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <string>

#include "common/hosted/socketcan.hpp"
#include "tests/common/hosted/kernel_can.hpp"

namespace {

using namespace fopid::hosted;

// The controller's filters (firmware/board/linux/rx_filters.cpp) are its business: any list does.
OpenOptions filtered() {
  struct can_filter f {};
  f.can_id = 0x100;
  f.can_mask = CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG;
  return OpenOptions{.filters = {f}, .timestamps = false, .blocking_send = false};
}

using fopid::hosted::test::kernel_has_af_can;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(SocketCan, InvalidInterfaceNamesAreRejected) {
  EXPECT_TRUE(contains(check_interface_name(""), "empty"));
  EXPECT_TRUE(contains(check_interface_name("averyveryverylongname0"), "longer than 15"));
  EXPECT_TRUE(contains(check_interface_name("vcan/0"), "invalid character"));
  EXPECT_TRUE(check_interface_name("vcan0").empty());
  SocketCan bus;
  std::string err;
  EXPECT_FALSE(bus.open("", filtered(), err));
  EXPECT_TRUE(contains(err, "empty")) << err;
  EXPECT_FALSE(bus.is_open());
}

TEST(SocketCan, MissingInterfaceIsNamedInTheError) {
  SocketCan bus;
  std::string err;
  EXPECT_FALSE(bus.open("fopidnone7", filtered(), err));
  EXPECT_TRUE(contains(err, "'fopidnone7' does not exist")) << err;
  EXPECT_TRUE(contains(err, "type vcan")) << err;
  EXPECT_FALSE(bus.is_open());
}

TEST(SocketCan, KernelWithoutAfCanGivesAClearError) {
  if (kernel_has_af_can()) {
    const int fd = open_raw_socket();
    EXPECT_GE(fd, 0);
    if (fd >= 0) ::close(fd);
  } else {
    try {
      open_raw_socket();
      ADD_FAILURE() << "no error without AF_CAN";
    } catch (const SocketError& e) {
      const std::string err = e.what();
      EXPECT_TRUE(contains(err, "no SocketCAN support")) << err;
      EXPECT_TRUE(contains(err, "EAFNOSUPPORT")) << err;
      EXPECT_EQ(e.kind, SocketError::Kind::no_socketcan);
      EXPECT_FALSE(e.names_a_bad_interface()) << "a machine without CAN is not a usage error";
    }
  }
}

TEST(SocketCan, LoopbackIsNotACanInterface) {
  EXPECT_FALSE(interface_is_can("lo"));
  SocketCan bus;
  std::string err;
  EXPECT_FALSE(bus.open("lo", filtered(), err));
  if (kernel_has_af_can()) {
    EXPECT_TRUE(contains(err, "'lo' is not a CAN interface")) << err;
  } else {
    EXPECT_TRUE(contains(err, "no SocketCAN support")) << err;
  }
}

TEST(SocketCan, ClosedSocketNeverBlocksOrPretends) {
  SocketCan bus;
  fopid::can::Frame f{};
  EXPECT_EQ(bus.receive(f, 0), RxResult::error);
  EXPECT_FALSE(bus.send(f));
  EXPECT_EQ(bus.receive(f, 50000), RxResult::error);
  EXPECT_EQ(bus.tx_failures(), 1u);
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
  EXPECT_EQ(to_kernel(ef).can_id, CAN_ERR_FLAG | 0x004u) << "error frames go out as error frames";

  struct can_frame big {};
  big.can_id = 0x100;
  big.len = 15;  // malformed length from a buggy driver
  EXPECT_EQ(from_kernel(big).dlc, 8);
}

TEST(SocketCan, ErrorKindsTellABadInterfaceFromAMachineWithoutCan) {
  SocketCan bus;
  for (const char* name : {"", "vcan/0", "fopidnone8"}) {
    try {
      bus.open(name);
      ADD_FAILURE() << "no error for '" << name << "'";
    } catch (const SocketError& e) {
      EXPECT_TRUE(e.names_a_bad_interface()) << name << ": " << e.what();
    }
  }
  try {
    bus.open("lo");
    ADD_FAILURE() << "no error for lo";
  } catch (const SocketError& e) {
    EXPECT_EQ(e.kind, kernel_has_af_can() ? SocketError::Kind::not_can : SocketError::Kind::no_socketcan) << e.what();
  }
}

}  // namespace
