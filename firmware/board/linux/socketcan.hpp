#pragma once
// SocketCAN raw socket on a named interface for the Linux controller board; reads either poll
// (never block) or wait with a timeout.
// - receive filters (CAN_RAW_FILTER) from the protocol tables
// - error frames enabled (CAN_RAW_ERR_FILTER, all classes) and counted
// - SO_RXQ_OVFL: the kernel's count of frames dropped because the socket queue was full
// - clear error text for: invalid or missing interface, an interface that is not CAN, a kernel
//   without SocketCAN (socket(AF_CAN) fails with EAFNOSUPPORT)
#include <linux/can.h>

#include <cstdint>
#include <string>
#include <vector>

#include "common/can/frame.hpp"

namespace fopid::board::linux_can {

// Conversions between the shared frame type and the kernel's struct can_frame.
can::Frame from_kernel(const struct can_frame& k);
struct can_frame to_kernel(const can::Frame& f);

// Empty when the name is acceptable, else the reason.
std::string check_interface_name(const std::string& name);
// True when the interface exists and its hardware type is ARPHRD_CAN.
bool interface_is_can(const std::string& name);
// Opens socket(AF_CAN, SOCK_RAW, CAN_RAW); -1 and a message (naming EAFNOSUPPORT as a kernel
// without SocketCAN) on failure.
int open_raw_socket(std::string& error);

class SocketCan {
 public:
  SocketCan() = default;
  SocketCan(const SocketCan&) = delete;
  SocketCan& operator=(const SocketCan&) = delete;
  ~SocketCan();

  // False with 'error' set when anything fails; the object then stays closed.
  bool open(const std::string& interface_name, const std::vector<struct can_filter>& filters, std::string& error);
  void close();
  bool is_open() const { return fd_ >= 0; }
  int fd() const { return fd_; }

  enum class Read { frame, empty, failed };
  // One frame if one is queued; never blocks.
  Read read(can::Frame& out);
  // One frame, waiting up to timeout_ms (at least 1) for it: empty on timeout or a signal.
  // One system call per frame (recvmsg with SO_RCVTIMEO, set only when the timeout changes)
  // where poll + read + read-until-empty take three: in a UML guest each one costs about 50 us.
  Read read_wait(can::Frame& out, int timeout_ms);
  // Queues one frame; false when the kernel queue is full (ENOBUFS/EAGAIN) or on error.
  bool write(const can::Frame& f);

  std::uint64_t frames_received() const { return frames_received_; }
  std::uint64_t error_frames() const { return error_frames_; }
  std::uint32_t rx_dropped() const { return rx_dropped_; }
  std::uint64_t tx_failures() const { return tx_failures_; }
  const std::string& last_error() const { return last_error_; }

 private:
  Read receive(can::Frame& out, int flags);

  int fd_ = -1;
  int rcvtimeo_ms_ = -1;
  std::uint64_t frames_received_ = 0;
  std::uint64_t error_frames_ = 0;
  std::uint32_t rx_dropped_ = 0;
  std::uint64_t tx_failures_ = 0;
  std::string last_error_;
};

}  // namespace fopid::board::linux_can
