#pragma once
// A raw SocketCAN endpoint on a named interface, for every process on the bus: the Linux
// controller, the plant simulator, the bus recorder and the probe.
// - receive filters (CAN_RAW_FILTER), or every frame when none are given
// - error frames enabled (CAN_RAW_ERR_FILTER, all classes), counted, and sent with CAN_ERR_FLAG
// - SO_RXQ_OVFL: the kernel's count of frames dropped because the socket queue was full
// - optional SO_TIMESTAMP: the kernel's receive time of every frame
// - clear errors, with a kind, for: an invalid or missing interface, an interface that is not
//   CAN, a kernel without SocketCAN (socket(AF_CAN) fails with EAFNOSUPPORT)
// Own frames are not looped back to the sending socket.
#include <linux/can.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/can/frame.hpp"

namespace fopid::hosted {

// Conversions between the shared frame type and the kernel's struct can_frame.
can::Frame from_kernel(const struct can_frame& k);
struct can_frame to_kernel(const can::Frame& f);

// Empty when the name is acceptable, else the reason.
std::string check_interface_name(const std::string& name);
// True when the interface exists and its hardware type is ARPHRD_CAN.
bool interface_is_can(const std::string& name);

struct SocketError : std::runtime_error {
  enum class Kind {
    bad_name,      // not a usable interface name
    no_interface,  // no interface of that name
    not_can,       // the interface exists but is not CAN
    no_socketcan,  // the kernel has no AF_CAN or CAN_RAW
    system,        // any other system call failure
  };
  SocketError(Kind k, const std::string& what) : std::runtime_error(what), kind(k) {}
  // The interface named is wrong (a usage error), as opposed to the machine lacking CAN.
  bool names_a_bad_interface() const { return kind == Kind::bad_name || kind == Kind::no_interface || kind == Kind::not_can; }
  Kind kind;
};

// Opens socket(AF_CAN, SOCK_RAW, CAN_RAW); throws SocketError (no_socketcan naming EAFNOSUPPORT).
int open_raw_socket();

enum class RxResult { frame, timeout, error };

struct OpenOptions {
  std::vector<struct can_filter> filters;  // empty: every frame
  bool timestamps = false;                 // SO_TIMESTAMP, for receive()'s rx_time_us
  bool blocking_send = false;              // send() waits for queue space instead of failing
};

class SocketCan {
 public:
  SocketCan() = default;
  SocketCan(const SocketCan&) = delete;
  SocketCan& operator=(const SocketCan&) = delete;
  ~SocketCan();

  // Throws SocketError; the object then stays closed.
  void open(const std::string& interface_name, const OpenOptions& options = {});
  // The same for callers that report errors as text: false and the message in `error`.
  bool open(const std::string& interface_name, const OpenOptions& options, std::string& error);
  // For a program's main: 0 once open; otherwise prints "program: message" on stderr and gives
  // the exit code, 2 when the interface named is wrong (bad name, missing, not CAN), else 1.
  int open_or_exit_code(const std::string& interface_name, const OpenOptions& options, const char* program);
  void close();
  bool is_open() const { return fd_ >= 0; }
  int fd() const { return fd_; }

  // One frame: timeout_us 0 takes only what is queued now, < 0 waits without limit, otherwise
  // waits up to timeout_us, rounded up to whole milliseconds (at least 1 ms). One system call per
  // frame (recvmsg with SO_RCVTIMEO, set only when the timeout changes) where poll + read take
  // two: in a UML guest each one costs about 50 us. A signal ends the wait as a timeout. With
  // timestamps on, rx_time_us gets the kernel's receive time (CLOCK_REALTIME, microseconds).
  RxResult receive(can::Frame& out, std::int64_t timeout_us, std::uint64_t* rx_time_us = nullptr);
  // Queues one frame; false when the kernel queue is full (ENOBUFS/EAGAIN, without
  // blocking_send) or on error (last_error() says which).
  bool send(const can::Frame& f);

  // Asks for a receive queue of `bytes` (SO_RCVBUFFORCE when privileged, as root in the UML
  // guest, else SO_RCVBUF up to the system limit); returns the size the kernel granted.
  int enlarge_receive_queue(int bytes);
  // Sets SO_RCVTIMEO (0: block forever) unless it already has this value: the hot loops call it
  // every receive, and in a UML guest a setsockopt is a 50 us system call.
  bool set_receive_timeout_ms(std::int64_t timeout_ms);

  std::uint64_t frames_received() const { return frames_received_; }
  std::uint64_t error_frames() const { return error_frames_; }
  std::uint32_t rx_dropped() const { return rx_dropped_; }  // the kernel's SO_RXQ_OVFL count
  std::uint64_t tx_failures() const { return tx_failures_; }
  const std::string& last_error() const { return last_error_; }

 private:
  int fd_ = -1;
  bool blocking_send_ = false;
  std::int64_t rcvtimeo_ms_ = -1;  // SO_RCVTIMEO now set on the socket (0: block forever), -1 unknown
  std::uint64_t frames_received_ = 0;
  std::uint64_t error_frames_ = 0;
  std::uint32_t rx_dropped_ = 0;
  std::uint64_t tx_failures_ = 0;
  std::string last_error_;
};

}  // namespace fopid::hosted
