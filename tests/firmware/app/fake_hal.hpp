#pragma once
// Test doubles for the control application: a HAL with a scripted receive queue, a recorded
// transmit list and a controllable clock; and small controllers written from their textbook
// difference equations (independent of the runtime in common/runtime).
#include <cstdint>
#include <deque>
#include <vector>

#include "common/can/frame.hpp"
#include "firmware/app/hal.hpp"

namespace fopid::fw::test {

// Hal::can_receive on a queue the test fills: the oldest frame first.
inline bool pop_frame(std::deque<can::Frame>& queue, can::Frame& out) {
  if (queue.empty()) return false;
  out = queue.front();
  queue.pop_front();
  return true;
}

class FakeHal final : public Hal {
 public:
  bool can_receive(can::Frame& out) override { return pop_frame(rx, out); }
  bool can_transmit(const can::Frame& frame) override {
    if (!tx_ok) return false;
    tx.push_back(frame);
    return true;
  }
  std::uint64_t now_us() const override {
    clock_us += advance_per_call_us;
    return clock_us;
  }
  void watchdog_kick() override { ++kicks; }
  std::uint32_t rx_dropped() const override { return dropped; }

  std::deque<can::Frame> rx;
  std::vector<can::Frame> tx;
  mutable std::uint64_t clock_us = 0;
  std::uint64_t advance_per_call_us = 0;  // models the time one step takes
  int kicks = 0;
  bool tx_ok = true;
  std::uint32_t dropped = 0;
};

// PI with clamping anti-windup: u = kp e + x, x += ki Ts e only while u is not saturated.
struct TestPi {
  float kp = 1.0f;
  float ki = 10.0f;
  float ts_s = 0.001f;
  float umin = -1e30f;
  float umax = 1e30f;
  float x = 0.0f;
  float step(float e) {
    float u = kp * e + x;
    if (u > umax) {
      u = umax;
    } else if (u < umin) {
      u = umin;
    } else {
      x += ki * ts_s * e;
    }
    return u;
  }
  void reset() { x = 0.0f; }
  void start(float u, float e) { x = u - kp * e; }
};

// Backward-difference derivative kd (e[k] - e[k-1]) / Ts, optionally plus a proportional part.
struct TestPd {
  float kp = 0.0f;
  float kd = 0.01f;
  float ts_s = 0.001f;
  float prev = 0.0f;
  float offset = 0.0f;
  bool primed = false;
  float step(float e) {
    const float d = primed ? kd * (e - prev) / ts_s : 0.0f;
    prev = e;
    primed = true;
    return offset + kp * e + d;
  }
  void reset() {
    prev = 0.0f;
    primed = false;
    offset = 0.0f;
  }
  void start(float u, float e) {
    offset = u - kp * e;
    prev = e;
    primed = true;
  }
};

// Returns a fixed output (for example far beyond the limits, or NaN) whatever the input.
struct TestConstant {
  float value = 0.0f;
  float step(float) { return value; }
  void reset() {}
  void start(float, float) {}
};

}  // namespace fopid::fw::test
