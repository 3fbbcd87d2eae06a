#pragma once
// Reads a CAN socket in batches: recvmmsg(2) returns every queued frame with its kernel receive
// timestamp in one system call. A whole-bus recorder that reads frame by frame (candump) makes
// two system calls and one process switch per frame; in a UML guest that is about 140 us a
// frame, which took a 10 s lockstep SIL run from 4.3 s to 7.3 s. Reading in batches between
// short sleeps costs three system calls per batch, whatever the bus load, as long as the socket's
// receive queue holds one batch: the queue is enlarged, and the kernel's drop counter
// (SO_RXQ_OVFL) says whether it did.
#include <cstdint>
#include <string>
#include <vector>

#include "hil/can/candump_log.hpp"
#include "common/hosted/socketcan.hpp"

namespace fopid::hil {

class BatchReader {
 public:
  static constexpr unsigned kBatch = 256;

  // `sock` must be open; its SO_TIMESTAMP and SO_RXQ_OVFL options are what this reads.
  explicit BatchReader(hosted::SocketCan& sock, std::string iface);

  // Appends up to kBatch frames to `out`. wait_ms < 0: return at once when nothing is queued;
  // otherwise wait up to wait_ms for the first frame. Returns the number of frames appended,
  // or -1 with `error` set.
  int read(std::vector<LoggedFrame>& out, int wait_ms, std::string& error);

  std::uint32_t kernel_drops() const { return drops_; }

 private:
  hosted::SocketCan& sock_;
  std::string iface_;
  std::uint32_t drops_ = 0;
};

}  // namespace fopid::hil
