#include "firmware/board/linux/socketcan.hpp"

#include <fcntl.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if_arp.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace fopid::board::linux_can {

namespace {

std::string errno_text(int e) { return std::string(std::strerror(e)) + " (errno " + std::to_string(e) + ")"; }

}  // namespace

can::Frame from_kernel(const struct can_frame& k) {
  can::Frame f{};
  f.error = (k.can_id & CAN_ERR_FLAG) != 0;
  f.extended = (k.can_id & CAN_EFF_FLAG) != 0;
  f.id = f.extended ? (k.can_id & CAN_EFF_MASK) : (k.can_id & CAN_SFF_MASK);
  if (f.error) f.id = k.can_id & CAN_ERR_MASK;
  f.dlc = k.len > 8 ? 8 : k.len;
  for (int i = 0; i < 8; ++i) f.data[i] = i < f.dlc ? k.data[i] : 0;
  return f;
}

struct can_frame to_kernel(const can::Frame& f) {
  struct can_frame k {};
  k.can_id = f.extended ? ((f.id & CAN_EFF_MASK) | CAN_EFF_FLAG) : (f.id & CAN_SFF_MASK);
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

int open_raw_socket(std::string& error) {
  // Blocking socket: read() and write() pass MSG_DONTWAIT, read_wait() blocks with SO_RCVTIMEO.
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd >= 0) return fd;
  const int e = errno;
  if (e == EAFNOSUPPORT) {
    error = "this kernel has no SocketCAN support: socket(AF_CAN, SOCK_RAW, CAN_RAW) failed with EAFNOSUPPORT (" +
            errno_text(e) + "); load the can and can_raw modules, or run inside the SIL guest (hil/)";
  } else if (e == EPROTONOSUPPORT) {
    error = "the CAN_RAW protocol is not available (" + errno_text(e) + "); load the can_raw module";
  } else {
    error = "socket(AF_CAN, SOCK_RAW, CAN_RAW) failed: " + errno_text(e);
  }
  return -1;
}

SocketCan::~SocketCan() { close(); }

void SocketCan::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  rcvtimeo_ms_ = -1;
}

bool SocketCan::open(const std::string& interface_name, const std::vector<struct can_filter>& filters,
                     std::string& error) {
  close();
  error = check_interface_name(interface_name);
  if (!error.empty()) return false;
  const unsigned index = ::if_nametoindex(interface_name.c_str());
  if (index == 0) {
    error = "CAN interface '" + interface_name + "' does not exist (for a virtual bus: ip link add dev " +
            interface_name + " type vcan && ip link set up " + interface_name + ")";
    return false;
  }
  const int fd = open_raw_socket(error);
  if (fd < 0) return false;
  auto fail = [&](const std::string& what) {
    error = what + ": " + errno_text(errno);
    ::close(fd);
    return false;
  };
  if (!interface_is_can(interface_name)) {
    ::close(fd);
    error = "interface '" + interface_name + "' is not a CAN interface";
    return false;
  }
  if (::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(),
                   static_cast<socklen_t>(filters.size() * sizeof(struct can_filter))) != 0) {
    return fail("setsockopt(CAN_RAW_FILTER)");
  }
  const can_err_mask_t err_mask = CAN_ERR_MASK;
  if (::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) != 0) {
    return fail("setsockopt(CAN_RAW_ERR_FILTER)");
  }
  const int one = 1;
  if (::setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &one, sizeof one) != 0) return fail("setsockopt(SO_RXQ_OVFL)");
  struct sockaddr_can addr {};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(index);
  if (::bind(fd, reinterpret_cast<const struct sockaddr*>(&addr), sizeof addr) != 0) {
    return fail("bind to CAN interface '" + interface_name + "'");
  }
  fd_ = fd;
  return true;
}

SocketCan::Read SocketCan::receive(can::Frame& out, int flags) {
  if (fd_ < 0) return Read::failed;
  struct can_frame k {};
  struct iovec iov {};
  iov.iov_base = &k;
  iov.iov_len = sizeof k;
  alignas(struct cmsghdr) char control[CMSG_SPACE(sizeof(std::uint32_t))];
  struct msghdr msg {};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  ssize_t n = 0;
  do {
    // A short read (truncated, not a classic frame) is skipped, not reported as "no frame": in
    // lockstep "no frame" means silence and would cost an idle step.
    msg.msg_controllen = sizeof control;
    n = ::recvmsg(fd_, &msg, flags);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return Read::empty;
      last_error_ = "recvmsg: " + errno_text(errno);
      return Read::failed;
    }
  } while (static_cast<std::size_t>(n) < sizeof k);
  for (struct cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
      std::uint32_t dropped = 0;
      std::memcpy(&dropped, CMSG_DATA(c), sizeof dropped);
      rx_dropped_ = dropped;
    }
  }
  out = from_kernel(k);
  ++frames_received_;
  if (out.error) ++error_frames_;
  return Read::frame;
}

SocketCan::Read SocketCan::read(can::Frame& out) { return receive(out, MSG_DONTWAIT); }

SocketCan::Read SocketCan::read_wait(can::Frame& out, int timeout_ms) {
  if (fd_ < 0) return Read::failed;
  const int ms = timeout_ms < 1 ? 1 : timeout_ms;
  if (ms != rcvtimeo_ms_) {
    struct timeval tv {};
    tv.tv_sec = static_cast<time_t>(ms / 1000);
    tv.tv_usec = static_cast<suseconds_t>((ms % 1000) * 1000);
    if (::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv) != 0) {
      last_error_ = "setsockopt(SO_RCVTIMEO): " + errno_text(errno);
      return Read::failed;
    }
    rcvtimeo_ms_ = ms;
  }
  return receive(out, 0);
}

bool SocketCan::write(const can::Frame& f) {
  if (fd_ < 0) return false;
  const struct can_frame k = to_kernel(f);
  const ssize_t n = ::send(fd_, &k, sizeof k, MSG_DONTWAIT);
  if (n == static_cast<ssize_t>(sizeof k)) return true;
  ++tx_failures_;
  if (n < 0 && errno != EAGAIN && errno != ENOBUFS) last_error_ = "send: " + errno_text(errno);
  return false;
}

}  // namespace fopid::board::linux_can
