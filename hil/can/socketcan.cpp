#include "hil/can/socketcan.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <vector>

namespace fopid::hil {

namespace {
std::string errno_text(int err) { return std::string(std::strerror(err)); }
}  // namespace

can::Frame frame_from_kernel(const can_frame& raw) {
  can::Frame out{};
  out.error = (raw.can_id & CAN_ERR_FLAG) != 0;
  out.extended = !out.error && (raw.can_id & CAN_EFF_FLAG) != 0;
  out.id = out.error ? (raw.can_id & CAN_ERR_MASK) : out.extended ? (raw.can_id & CAN_EFF_MASK) : (raw.can_id & CAN_SFF_MASK);
  out.dlc = raw.len > 8 ? 8 : raw.len;
  std::memcpy(out.data, raw.data, 8);
  return out;
}

SocketCan::SocketCan(SocketCan&& other) noexcept
    : fd_(other.fd_), drops_(other.drops_), rcvtimeo_ms_(other.rcvtimeo_ms_) {
  other.fd_ = -1;
}

SocketCan& SocketCan::operator=(SocketCan&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    drops_ = other.drops_;
    rcvtimeo_ms_ = other.rcvtimeo_ms_;
    other.fd_ = -1;
  }
  return *this;
}

SocketCan::~SocketCan() {
  if (fd_ >= 0) ::close(fd_);
}

bool SocketCan::open(const std::string& iface, std::string& error) {
  if (iface.empty() || iface.size() >= IFNAMSIZ) {
    error = "CAN interface name '" + iface + "' is empty or longer than 15 characters";
    return false;
  }
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    const int err = errno;
    error = "socket(AF_CAN) failed: " + errno_text(err) +
            (err == EAFNOSUPPORT ? " (this kernel has no CAN; run inside fopid-vcan-sandbox)" : "");
    return false;
  }
  const unsigned int index = ::if_nametoindex(iface.c_str());
  if (index == 0) {
    error = "CAN interface '" + iface + "' does not exist";
    ::close(fd);
    return false;
  }
  const can_err_mask_t err_mask = CAN_ERR_MASK;
  const int on = 1;
  if (::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) != 0 ||
      ::setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on) != 0 ||
      ::setsockopt(fd, SOL_SOCKET, SO_TIMESTAMP, &on, sizeof on) != 0) {
    error = "setsockopt on CAN socket failed: " + errno_text(errno);
    ::close(fd);
    return false;
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(index);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    error = "bind to CAN interface '" + iface + "' failed: " + errno_text(errno);
    ::close(fd);
    return false;
  }
  if (fd_ >= 0) ::close(fd_);
  fd_ = fd;
  drops_ = 0;
  rcvtimeo_ms_ = -1;
  return true;
}

bool SocketCan::set_filter(const std::uint32_t* ids, std::size_t count, std::string& error) {
  std::vector<can_filter> filters(count);
  for (std::size_t i = 0; i < count; ++i) {
    filters[i].can_id = ids[i];
    filters[i].can_mask = CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG;
  }
  const void* data = count == 0 ? nullptr : filters.data();
  const auto len = static_cast<socklen_t>(count * sizeof(can_filter));
  if (count == 0) {
    // One filter with mask 0 accepts every frame.
    can_filter all{};
    if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, &all, sizeof all) != 0) {
      error = "CAN_RAW_FILTER failed: " + errno_text(errno);
      return false;
    }
    return true;
  }
  if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, data, len) != 0) {
    error = "CAN_RAW_FILTER failed: " + errno_text(errno);
    return false;
  }
  return true;
}

bool SocketCan::send(const can::Frame& frame, std::string& error) {
  can_frame raw{};
  raw.can_id = frame.extended ? ((frame.id & CAN_EFF_MASK) | CAN_EFF_FLAG) : (frame.id & CAN_SFF_MASK);
  if (frame.error) raw.can_id = (frame.id & CAN_ERR_MASK) | CAN_ERR_FLAG;
  raw.len = frame.dlc > 8 ? 8 : frame.dlc;
  std::memcpy(raw.data, frame.data, 8);
  const ssize_t n = ::write(fd_, &raw, sizeof raw);
  if (n != static_cast<ssize_t>(sizeof raw)) {
    error = "CAN write failed: " + errno_text(errno);
    return false;
  }
  return true;
}

int SocketCan::enlarge_receive_queue(int bytes) {
  if (::setsockopt(fd_, SOL_SOCKET, SO_RCVBUFFORCE, &bytes, sizeof bytes) != 0) {
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof bytes);
  }
  int granted = 0;
  socklen_t len = sizeof granted;
  ::getsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &granted, &len);
  return granted;
}

bool SocketCan::set_receive_timeout_ms(std::int64_t timeout_ms, std::string& error) {
  if (timeout_ms == rcvtimeo_ms_) return true;
  timeval tv{};
  tv.tv_sec = static_cast<time_t>(timeout_ms / 1000);
  tv.tv_usec = static_cast<suseconds_t>((timeout_ms % 1000) * 1000);
  if (::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv) != 0) {
    error = "SO_RCVTIMEO on CAN socket failed: " + errno_text(errno);
    return false;
  }
  rcvtimeo_ms_ = timeout_ms;
  return true;
}

RxResult SocketCan::receive(can::Frame& out, std::int64_t timeout_us, std::string& error,
                            std::uint64_t* rx_time_us) {
  // One blocking recvmsg with SO_RCVTIMEO instead of poll + recvmsg: every syscall of a UML
  // guest is a ptrace round trip of the host, and lockstep spends most of its time in them. The
  // timeout is rounded up to whole milliseconds (at least 1 ms) and set only when that value
  // changes (set_receive_timeout_ms).
  // timeout_us == 0 reads only what is queued (MSG_DONTWAIT), leaving SO_RCVTIMEO alone.
  const std::int64_t timeout_ms = timeout_us < 0 ? 0 : std::max<std::int64_t>(1, (timeout_us + 999) / 1000);
  if (timeout_us != 0 && !set_receive_timeout_ms(timeout_ms, error)) return RxResult::error;
  can_frame raw{};
  iovec iov{&raw, sizeof raw};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timeval)) + CMSG_SPACE(sizeof(std::uint32_t))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  ssize_t n = -1;
  do {
    msg.msg_controllen = sizeof control;
    n = ::recvmsg(fd_, &msg, timeout_us == 0 ? MSG_DONTWAIT : 0);
  } while (n < 0 && errno == EINTR);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK) return RxResult::timeout;
    error = "CAN read failed: " + errno_text(errno);
    return RxResult::error;
  }
  if (n != static_cast<ssize_t>(sizeof raw)) {
    error = "CAN read returned a short frame";
    return RxResult::error;
  }
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SO_RXQ_OVFL) {
      std::memcpy(&drops_, CMSG_DATA(c), sizeof drops_);
    } else if (c->cmsg_type == SO_TIMESTAMP && rx_time_us != nullptr) {
      timeval tv{};
      std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
      *rx_time_us = static_cast<std::uint64_t>(tv.tv_sec) * 1000000u + static_cast<std::uint64_t>(tv.tv_usec);
    }
  }
  out = frame_from_kernel(raw);
  return RxResult::frame;
}

}  // namespace fopid::hil
