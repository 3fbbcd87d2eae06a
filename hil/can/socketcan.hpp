#pragma once
// The harness's own SocketCAN endpoint (the hil wing may not use the firmware's board driver).
// Raw CAN socket on a named interface: own frames are not looped back to this socket, error
// frames are delivered, and kernel-side drops are counted through SO_RXQ_OVFL.
#include <linux/can.h>

#include <cstdint>
#include <string>

#include "common/can/frame.hpp"

namespace fopid::hil {

enum class RxResult { frame, timeout, error };

// The kernel's frame as the shared frame type (error frames keep their class bits as the ID).
can::Frame frame_from_kernel(const can_frame& raw);

class SocketCan {
 public:
  SocketCan() = default;
  SocketCan(const SocketCan&) = delete;
  SocketCan& operator=(const SocketCan&) = delete;
  SocketCan(SocketCan&& other) noexcept;
  SocketCan& operator=(SocketCan&& other) noexcept;
  ~SocketCan();

  // Opens a raw socket bound to `iface`. On failure returns false and sets `error` to a
  // message that names the interface and the cause (no CAN in the kernel, no such interface).
  bool open(const std::string& iface, std::string& error);
  bool is_open() const { return fd_ >= 0; }

  // Writes one frame (error frames are written with CAN_ERR_FLAG, which vcan forwards).
  bool send(const can::Frame& frame, std::string& error);

  // Waits up to `timeout_us` (negative: forever, 0: only a frame queued now) for one frame. `rx_time_us` is the kernel's
  // receive timestamp (CLOCK_REALTIME, microseconds) when available.
  RxResult receive(can::Frame& out, std::int64_t timeout_us, std::string& error,
                   std::uint64_t* rx_time_us = nullptr);

  // Sets SO_RCVTIMEO (0: block forever) unless it already has this value: the hot loops call it
  // every receive, and in a UML guest a setsockopt is a 50 us system call.
  bool set_receive_timeout_ms(std::int64_t timeout_ms, std::string& error);

  // Asks for a receive queue of `bytes` (SO_RCVBUFFORCE when privileged, as root in the UML
  // guest, else SO_RCVBUF up to the system limit); returns the size the kernel granted.
  int enlarge_receive_queue(int bytes);

  // Frames the kernel dropped because this socket's receive queue was full.
  std::uint32_t kernel_drops() const { return drops_; }

  // Restricts delivery to these standard IDs (empty list: everything). Error frames still pass.
  bool set_filter(const std::uint32_t* ids, std::size_t count, std::string& error);

  int fd() const { return fd_; }

 private:
  int fd_ = -1;
  std::uint32_t drops_ = 0;
  std::int64_t rcvtimeo_ms_ = -1;  // SO_RCVTIMEO now set on the socket (0: block forever), -1 unknown
};

}  // namespace fopid::hil
