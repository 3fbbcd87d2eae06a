#pragma once
// fopid::fw::Hal on Linux: SocketCAN for frames; time from CLOCK_MONOTONIC (realtime) or from the
// runner's step clock (lockstep). Frames read by the loop runner wait in a fixed-size ring until
// the application's step drains them, so that in lockstep the step sees exactly the frames up to
// and including the measurement that caused it.
//
// Why lockstep has no wall clock: its outputs must not depend on the machine's speed, and the
// loop time goes on the bus (AVR_Status2.St_LoopTimeMax). With the step clock the loop time
// reads 0 and no loop-time overrun can occur; loop time is a realtime-mode measurement. It also
// saves two clock_gettime calls per step, each a 45 us system call in a UML guest.
#include <array>
#include <cstddef>
#include <cstdint>

#include "common/can/frame.hpp"
#include "firmware/app/hal.hpp"
#include "common/hosted/socketcan.hpp"

namespace fopid::board::linux_can {

std::uint64_t monotonic_us();

class LinuxHal final : public fw::Hal {
 public:
  enum class Clock { monotonic, step };
  explicit LinuxHal(hosted::SocketCan& bus, Clock clock = Clock::monotonic)
      : bus_(bus), clock_(clock), t0_us_(clock == Clock::monotonic ? monotonic_us() : 0u) {}

  // Step clock only: the release time of the step about to run.
  void set_step_time_us(std::uint64_t t_us) { step_us_ = t_us; }

  // Buffers a frame for the next step; false (frame counted as dropped) when the ring is full.
  bool push(const can::Frame& f);
  std::size_t queued() const { return count_; }

  bool can_receive(can::Frame& out) override;
  bool can_transmit(const can::Frame& frame) override { return bus_.send(frame); }
  std::uint64_t now_us() const override { return clock_ == Clock::step ? step_us_ : monotonic_us() - t0_us_; }
  void watchdog_kick() override { ++kicks_; }
  std::uint32_t rx_dropped() const override { return bus_.rx_dropped() + ring_dropped_; }

  std::uint64_t kicks() const { return kicks_; }
  std::uint64_t start_us() const { return t0_us_; }

 private:
  static constexpr std::size_t kRing = 256;
  hosted::SocketCan& bus_;
  Clock clock_;
  std::uint64_t t0_us_;
  std::uint64_t step_us_ = 0;
  std::array<can::Frame, kRing> ring_{};
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  std::uint32_t ring_dropped_ = 0;
  std::uint64_t kicks_ = 0;
};

}  // namespace fopid::board::linux_can
