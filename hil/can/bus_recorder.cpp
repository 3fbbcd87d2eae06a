#include "hil/can/bus_recorder.hpp"

#include <sys/socket.h>
#include <sys/time.h>

#include <cerrno>
#include <cstring>

namespace fopid::hil {

BatchReader::BatchReader(hosted::SocketCan& sock, std::string iface) : sock_(sock), iface_(std::move(iface)) {}

int BatchReader::read(std::vector<LoggedFrame>& out, int wait_ms, std::string& error) {
  int flags = MSG_DONTWAIT;
  if (wait_ms >= 0) {
    const int ms = wait_ms < 1 ? 1 : wait_ms;
    if (!sock_.set_receive_timeout_ms(ms)) {
      error = sock_.last_error();
      return -1;
    }
    // Blocks (up to SO_RCVTIMEO) for the first frame only, then takes what is queued.
    flags = MSG_WAITFORONE;
  }
  constexpr std::size_t kControl = CMSG_SPACE(sizeof(timeval)) + CMSG_SPACE(sizeof(std::uint32_t));
  can_frame raw[kBatch];
  iovec iov[kBatch];
  alignas(cmsghdr) char control[kBatch][kControl];
  mmsghdr msgs[kBatch];
  std::memset(msgs, 0, sizeof msgs);
  for (unsigned i = 0; i < kBatch; ++i) {
    iov[i] = iovec{&raw[i], sizeof raw[i]};
    msgs[i].msg_hdr.msg_iov = &iov[i];
    msgs[i].msg_hdr.msg_iovlen = 1;
    msgs[i].msg_hdr.msg_control = control[i];
    msgs[i].msg_hdr.msg_controllen = kControl;
  }
  const int n = ::recvmmsg(sock_.fd(), msgs, kBatch, flags, nullptr);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return 0;
    error = std::string("CAN read failed: ") + std::strerror(errno);
    return -1;
  }
  for (int i = 0; i < n; ++i) {
    if (msgs[i].msg_len != sizeof(can_frame)) continue;  // CAN FD frames are not on this bus
    LoggedFrame lf;
    lf.iface = iface_;
    lf.frame = hosted::from_kernel(raw[i]);
    msghdr& h = msgs[i].msg_hdr;
    for (cmsghdr* c = CMSG_FIRSTHDR(&h); c != nullptr; c = CMSG_NXTHDR(&h, c)) {
      if (c->cmsg_level != SOL_SOCKET) continue;
      if (c->cmsg_type == SO_TIMESTAMP) {
        timeval tv{};
        std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
        lf.time_us = static_cast<std::uint64_t>(tv.tv_sec) * 1000000u + static_cast<std::uint64_t>(tv.tv_usec);
      } else if (c->cmsg_type == SO_RXQ_OVFL) {
        std::memcpy(&drops_, CMSG_DATA(c), sizeof drops_);
      }
    }
    out.push_back(std::move(lf));
  }
  return n;
}

}  // namespace fopid::hil
