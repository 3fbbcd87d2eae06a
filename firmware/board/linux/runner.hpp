#pragma once
// The two timing modes of the Linux controller.
//   lockstep: one application step per received AVR_Measurement frame; the step time is
//             simulated (k * Ts) and is also the HAL's clock (LinuxHal::Clock::step), so a SIL
//             run is deterministic whatever the host's timing.
//             When no measurement arrives for idle_step_ms of wall time, one step is taken
//             anyway so that a plant that goes silent still ends in the measurement-timeout
//             fault. Only after the first measurement: before it there is nothing to time out
//             against, and how long a plant takes to start is the machine's business (seconds
//             in a loaded guest), so an idle step there would put a machine-dependent command
//             frame on the bus.
//   realtime: clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME) on a fixed grid of releases;
//             each step gets its release time; a release already passed when the previous step
//             ends is skipped, counted, and shows as an overrun in the application.
// Both stop on the stop flag (SIGINT/SIGTERM), after max_steps (0: no limit) or after
// duration_s of step time (0: no limit).
#include <time.h>

#include <csignal>
#include <cstdint>

#include "common/can/avr_messages.hpp"
#include "firmware/board/linux/jitter_stats.hpp"
#include "firmware/board/linux/linux_hal.hpp"
#include "common/hosted/socketcan.hpp"

namespace fopid::board::linux_can {

struct RunLimits {
  std::uint32_t period_us = 1000;
  std::uint64_t max_steps = 0;
  double duration_s = 0.0;
  int idle_step_ms = 100;  // lockstep only; 0 disables idle steps
};

struct RunResult {
  std::uint64_t steps = 0;
  std::uint64_t idle_steps = 0;
  bool bus_failed = false;
};

namespace detail {
inline bool done(const RunLimits& lim, std::uint64_t steps) {
  if (lim.max_steps != 0 && steps >= lim.max_steps) return true;
  if (lim.duration_s > 0.0 &&
      static_cast<double>(steps) * static_cast<double>(lim.period_us) * 1e-6 >= lim.duration_s) {
    return true;
  }
  return false;
}
inline std::int64_t ns_of(const struct timespec& t) {
  return static_cast<std::int64_t>(t.tv_sec) * 1000000000 + t.tv_nsec;
}
inline struct timespec ts_of(std::int64_t ns) {
  struct timespec t {};
  t.tv_sec = static_cast<time_t>(ns / 1000000000);
  t.tv_nsec = static_cast<long>(ns % 1000000000);
  return t;
}
}  // namespace detail

template <class App>
RunResult run_lockstep(hosted::SocketCan& bus, LinuxHal& hal, App& app, const RunLimits& lim,
                       const volatile std::sig_atomic_t& stop) {
  RunResult r;
  std::uint64_t sim_us = 0;
  auto step = [&] {
    hal.set_step_time_us(sim_us);
    app.step(sim_us);
    sim_us += lim.period_us;
    ++r.steps;
  };
  step();  // INIT before the first frame, so the first measurement is already processed
  // One blocking receive per frame: a period costs the plant's two system calls and these two
  // (receive, send of the command), which is what bounds a lockstep run's speed in UML.
  const int wait_ms = lim.idle_step_ms > 0 ? lim.idle_step_ms : 1000;
  bool measured = false;
  while (stop == 0 && !detail::done(lim, r.steps)) {
    can::Frame f{};
    const auto got = bus.receive(f, static_cast<std::int64_t>(wait_ms) * 1000);
    if (got == hosted::RxResult::error) {
      r.bus_failed = true;
      return r;
    }
    if (got == hosted::RxResult::timeout) {
      if (stop == 0 && lim.idle_step_ms > 0 && measured) {
        ++r.idle_steps;
        step();
      }
      continue;
    }
    hal.push(f);
    if (!f.error && !f.extended && f.id == can::avr::kMeasurement.id) {
      measured = true;
      step();
    }
  }
  return r;
}

template <class App>
RunResult run_realtime(hosted::SocketCan& bus, LinuxHal& hal, App& app, const RunLimits& lim, JitterStats& jitter,
                       const volatile std::sig_atomic_t& stop) {
  RunResult r;
  const std::int64_t period_ns = static_cast<std::int64_t>(lim.period_us) * 1000;
  struct timespec now {};
  clock_gettime(CLOCK_MONOTONIC, &now);
  const std::int64_t t0 = detail::ns_of(now) + period_ns;
  std::int64_t release = t0;
  while (stop == 0 && !detail::done(lim, r.steps)) {
    const struct timespec rel = detail::ts_of(release);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &rel, nullptr) != 0) {
      if (stop != 0) return r;
    }
    clock_gettime(CLOCK_MONOTONIC, &now);
    jitter.add((detail::ns_of(now) - release) / 1000);
    can::Frame f{};
    for (;;) {
      const auto got = bus.receive(f, 0);
      if (got == hosted::RxResult::error) {
        r.bus_failed = true;
        return r;
      }
      if (got == hosted::RxResult::timeout) break;
      hal.push(f);
    }
    app.step(static_cast<std::uint64_t>((release - t0) / 1000));
    ++r.steps;
    release += period_ns;
    clock_gettime(CLOCK_MONOTONIC, &now);
    if (detail::ns_of(now) > release) {
      const std::int64_t missed = (detail::ns_of(now) - release) / period_ns + 1;
      jitter.add_missed(static_cast<std::uint64_t>(missed));
      release += missed * period_ns;
    }
  }
  return r;
}

}  // namespace fopid::board::linux_can
