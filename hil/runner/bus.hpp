#pragma once
// What the plant loop needs from a CAN bus. SocketCanBus puts it on a real (v)can interface;
// tests connect the loop to an in-process peer.
#include <cstdint>
#include <string>

#include "common/can/frame.hpp"
#include "common/hosted/socketcan.hpp"

namespace fopid::hil {

class Bus {
 public:
  virtual bool send(const can::Frame& frame, std::string& error) = 0;
  // Waits up to timeout_us (0: only what is queued now) for one frame. `rx_time_us`, when the bus
  // has one, gets the kernel's receive time (CLOCK_REALTIME); 0 when it has none.
  virtual hosted::RxResult receive(can::Frame& out, std::int64_t timeout_us, std::string& error, std::uint64_t* rx_time_us) = 0;
  virtual std::uint32_t kernel_drops() const = 0;

 protected:
  Bus() = default;
  Bus(const Bus&) = default;
  Bus& operator=(const Bus&) = default;
  ~Bus() = default;
};

class SocketCanBus final : public Bus {
 public:
  explicit SocketCanBus(hosted::SocketCan& sock) : sock_(sock) {}
  bool send(const can::Frame& frame, std::string& error) override {
    if (sock_.send(frame)) return true;
    error = sock_.last_error();
    return false;
  }
  hosted::RxResult receive(can::Frame& out, std::int64_t timeout_us, std::string& error,
                           std::uint64_t* rx_time_us) override {
    const hosted::RxResult r = sock_.receive(out, timeout_us, rx_time_us);
    if (r == hosted::RxResult::error) error = sock_.last_error();
    return r;
  }
  std::uint32_t kernel_drops() const override { return sock_.rx_dropped(); }

 private:
  hosted::SocketCan& sock_;
};

}  // namespace fopid::hil
