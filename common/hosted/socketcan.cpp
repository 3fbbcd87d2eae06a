#include "common/hosted/socketcan.hpp"

#include <cstdio>

#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if_arp.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "common/hosted/error_text.hpp"

namespace fopid::hosted {

namespace {

std::string errno_text(int e) { return std::string(std::strerror(e)) + " (errno " + std::to_string(e) + ")"; }

[[noreturn]] void fail(SocketError::Kind kind, const std::string& what) { throw SocketError(kind, what); }

}  // namespace

can::Frame from_kernel(const struct can_frame& k) {
  can::Frame f{};
  f.error = (k.can_id & CAN_ERR_FLAG) != 0;
  f.extended = !f.error && (k.can_id & CAN_EFF_FLAG) != 0;
  f.id = f.error ? (k.can_id & CAN_ERR_MASK) : f.extended ? (k.can_id & CAN_EFF_MASK) : (k.can_id & CAN_SFF_MASK);
  f.dlc = k.len > 8 ? 8 : k.len;
  for (int i = 0; i < 8; ++i) f.data[i] = i < f.dlc ? k.data[i] : 0;
  return f;
}

struct can_frame to_kernel(const can::Frame& f) {
  struct can_frame k {};
  k.can_id = f.error      ? ((f.id & CAN_ERR_MASK) | CAN_ERR_FLAG)
             : f.extended ? ((f.id & CAN_EFF_MASK) | CAN_EFF_FLAG)
                          : (f.id & CAN_SFF_MASK);
  k.len = f.dlc > 8 ? 8 : f.dlc;
  for (int i = 0; i < 8; ++i) k.data[i] = f.data[i];
  return k;
}

std::string check_interface_name(const std::string& name) {
  if (name.empty()) return "CAN interface name is empty";
  if (name.size() >= IFNAMSIZ) {
    return "CAN interface name '" + name + "' is longer than " + std::to_string(IFNAMSIZ - 1) + " characters";
  }
  for (char c : name) {
    if (c == '/' || c == ' ' || c == '\t' || c == '\n' || c == ':') {
      return "CAN interface name '" + name + "' contains an invalid character";
    }
  }
  return {};
}

bool interface_is_can(const std::string& name) {
  // Any socket family answers SIOCGIFHWADDR, so this works even where AF_CAN does not exist.
  const int s = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (s < 0) return false;
  struct ifreq ifr {};
  std::strncpy(ifr.ifr_name, name.c_str(), IFNAMSIZ - 1);
  const bool ok = ::ioctl(s, SIOCGIFHWADDR, &ifr) == 0 && ifr.ifr_hwaddr.sa_family == ARPHRD_CAN;
  ::close(s);
  return ok;
}

int open_raw_socket() {
  // Blocking socket: receive(timeout 0) and send() pass MSG_DONTWAIT, waits use SO_RCVTIMEO.
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd >= 0) return fd;
  const int e = errno;
  if (e == EAFNOSUPPORT) {
    fail(SocketError::Kind::no_socketcan,
         "this kernel has no SocketCAN support: socket(AF_CAN, SOCK_RAW, CAN_RAW) failed with EAFNOSUPPORT (" +
             errno_text(e) + "); load the can and can_raw modules, or run inside the SIL sandbox (fopid-vcan-sandbox)");
  }
  if (e == EPROTONOSUPPORT) {
    fail(SocketError::Kind::no_socketcan, "the CAN_RAW protocol is not available (" + errno_text(e) + "); load the can_raw module");
  }
  fail(SocketError::Kind::system, "socket(AF_CAN, SOCK_RAW, CAN_RAW) failed: " + errno_text(e));
}

SocketCan::~SocketCan() { close(); }

void SocketCan::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  rcvtimeo_ms_ = -1;
}

void SocketCan::open(const std::string& interface_name, const OpenOptions& options) {
  close();
  if (const std::string bad = check_interface_name(interface_name); !bad.empty()) fail(SocketError::Kind::bad_name, bad);
  const unsigned index = ::if_nametoindex(interface_name.c_str());
  if (index == 0) {
    fail(SocketError::Kind::no_interface, "CAN interface '" + interface_name +
                                              "' does not exist (for a virtual bus: ip link add dev " + interface_name +
                                              " type vcan && ip link set up " + interface_name + ")");
  }
  const int fd = open_raw_socket();
  auto give_up = [&](SocketError::Kind kind, const std::string& what) {
    ::close(fd);
    fail(kind, what);
  };
  auto option = [&](int level, int name, const void* value, socklen_t size, const char* what) {
    if (::setsockopt(fd, level, name, value, size) != 0) give_up(SocketError::Kind::system, std::string(what) + ": " + errno_text(errno));
  };
  if (!interface_is_can(interface_name)) give_up(SocketError::Kind::not_can, "interface '" + interface_name + "' is not a CAN interface");
  if (!options.filters.empty()) {
    option(SOL_CAN_RAW, CAN_RAW_FILTER, options.filters.data(),
           static_cast<socklen_t>(options.filters.size() * sizeof(struct can_filter)), "setsockopt(CAN_RAW_FILTER)");
  }
  const can_err_mask_t err_mask = CAN_ERR_MASK;
  option(SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask, "setsockopt(CAN_RAW_ERR_FILTER)");
  const int one = 1;
  option(SOL_SOCKET, SO_RXQ_OVFL, &one, sizeof one, "setsockopt(SO_RXQ_OVFL)");
  if (options.timestamps) option(SOL_SOCKET, SO_TIMESTAMP, &one, sizeof one, "setsockopt(SO_TIMESTAMP)");
  struct sockaddr_can addr {};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(index);
  if (::bind(fd, reinterpret_cast<const struct sockaddr*>(&addr), sizeof addr) != 0) {
    give_up(SocketError::Kind::system, "bind to CAN interface '" + interface_name + "': " + errno_text(errno));
  }
  fd_ = fd;
  blocking_send_ = options.blocking_send;
  rx_dropped_ = 0;
}

bool SocketCan::open(const std::string& interface_name, const OpenOptions& options, std::string& error) {
  return as_error_text<SocketError>(error, [&] { open(interface_name, options); });
}

int SocketCan::open_or_exit_code(const std::string& interface_name, const OpenOptions& options, const char* program) {
  try {
    open(interface_name, options);
  } catch (const SocketError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return e.names_a_bad_interface() ? 2 : 1;
  }
  return 0;
}

bool SocketCan::set_receive_timeout_ms(std::int64_t timeout_ms) {
  if (timeout_ms == rcvtimeo_ms_) return true;
  struct timeval tv {};
  tv.tv_sec = static_cast<time_t>(timeout_ms / 1000);
  tv.tv_usec = static_cast<suseconds_t>((timeout_ms % 1000) * 1000);
  if (::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv) != 0) {
    last_error_ = "setsockopt(SO_RCVTIMEO): " + errno_text(errno);
    return false;
  }
  rcvtimeo_ms_ = timeout_ms;
  return true;
}

RxResult SocketCan::receive(can::Frame& out, std::int64_t timeout_us, std::uint64_t* rx_time_us) {
  if (fd_ < 0) {
    last_error_ = "the CAN socket is not open";
    return RxResult::error;
  }
  const std::int64_t timeout_ms = timeout_us < 0 ? 0 : std::max<std::int64_t>(1, (timeout_us + 999) / 1000);
  if (timeout_us != 0 && !set_receive_timeout_ms(timeout_ms)) return RxResult::error;
  struct can_frame k {};
  struct iovec iov {};
  iov.iov_base = &k;
  iov.iov_len = sizeof k;
  alignas(struct cmsghdr) char control[CMSG_SPACE(sizeof(struct timeval)) + CMSG_SPACE(sizeof(std::uint32_t))];
  struct msghdr msg {};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  ssize_t n = 0;
  do {
    // A short read (truncated, not a classic frame) is skipped, not reported as "no frame": in
    // lockstep "no frame" means silence and would cost an idle step.
    msg.msg_controllen = sizeof control;
    n = ::recvmsg(fd_, &msg, timeout_us == 0 ? MSG_DONTWAIT : 0);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return RxResult::timeout;
      last_error_ = "recvmsg: " + errno_text(errno);
      return RxResult::error;
    }
  } while (static_cast<std::size_t>(n) < sizeof k);
  for (struct cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SO_RXQ_OVFL) {
      std::memcpy(&rx_dropped_, CMSG_DATA(c), sizeof rx_dropped_);
    } else if (c->cmsg_type == SO_TIMESTAMP && rx_time_us != nullptr) {
      struct timeval tv {};
      std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
      *rx_time_us = static_cast<std::uint64_t>(tv.tv_sec) * 1000000u + static_cast<std::uint64_t>(tv.tv_usec);
    }
  }
  out = from_kernel(k);
  ++frames_received_;
  if (out.error) ++error_frames_;
  return RxResult::frame;
}

bool SocketCan::send(const can::Frame& f) {
  if (fd_ < 0) {
    ++tx_failures_;
    return false;
  }
  const struct can_frame k = to_kernel(f);
  const ssize_t n = ::send(fd_, &k, sizeof k, blocking_send_ ? 0 : MSG_DONTWAIT);
  if (n == static_cast<ssize_t>(sizeof k)) return true;
  ++tx_failures_;
  if (blocking_send_ || (n < 0 && errno != EAGAIN && errno != ENOBUFS)) {
    last_error_ = n < 0 ? "send: " + errno_text(errno) : "send: short write";
  }
  return false;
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

}  // namespace fopid::hosted
