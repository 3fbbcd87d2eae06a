#include "hil/runner/plant_loop.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>

#include "common/can/avr_codec.hpp"
#include "common/can/avr_messages.hpp"
#include "common/can/e2e.hpp"
#include "hil/plant/avr_plant_sim.hpp"
#include "common/hosted/measurement_noise.hpp"

namespace fopid::hil {

namespace {

namespace avr = can::avr;

std::uint64_t wall_us() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000u + static_cast<std::uint64_t>(ts.tv_nsec) / 1000u;
}

std::int64_t mono_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

class Session {
 public:
  Session(const Scenario& s, Bus& bus, const PlantLoopOptions& opt)
      : s_(s), bus_(bus), opt_(opt),
        plant_(s.plant, s.loop_gain_multiplier, s.ts_s / s.substeps, s.field_limits),
        noise_(s.noise_std_pu, s.noise_seed), injector_(s.faults),
        rx_cmd_(15), rx_status_(15), rx_status2_(15) {}

  PlantRunResult run() {
    if (s_.realtime) {
      run_realtime();
    } else {
      run_lockstep();
    }
    r_.injected = injector_.counts();
    r_.kernel_drops = bus_.kernel_drops();
    return std::move(r_);
  }

 private:
  std::uint64_t sim_us(std::int64_t k) const {
    return static_cast<std::uint64_t>(std::llround(static_cast<double>(k) * s_.ts_s * 1e6));
  }
  // Frame-log times: simulated in lockstep; in realtime the period's start for sent frames (one
  // clock read a period) and the kernel's receive timestamp for received ones.
  std::uint64_t stamp(std::int64_t k) const { return s_.realtime ? period_wall_us_ : sim_us(k); }

  bool send(const can::Frame& f, std::int64_t k) {
    std::string err;
    if (!bus_.send(f, err)) {
      fail(err);
      return false;
    }
    r_.frames.push_back(LoggedFrame{stamp(k), opt_.iface, f});
    return true;
  }

  void fail(const std::string& e) {
    if (r_.ok) {
      r_.ok = false;
      r_.error = e;
    }
  }

  static std::uint64_t diff8(std::uint8_t now, std::uint8_t& last, bool& have) {
    const std::uint64_t d = have ? static_cast<std::uint8_t>(now - last) : now;
    last = now;
    have = true;
    return d;
  }

  // Returns true for an AVR_FieldCommand (valid or not).
  bool handle_rx(const can::Frame& f, std::int64_t k, std::uint64_t rx_wall_us) {
    r_.frames.push_back(LoggedFrame{s_.realtime && rx_wall_us != 0 ? rx_wall_us : stamp(k), opt_.iface, f});
    if (f.error || f.extended) return false;
    auto& c = r_.ctrl;
    if (f.id == avr::kFieldCommand.id) {
      ++c.commands;
      const auto e2e = rx_cmd_.check(f, avr::kFieldCommand);
      avr::FieldCommand cmd{};
      if (e2e.status == can::E2eStatus::ok && avr::decode(f, cmd) == avr::DecodeStatus::ok) {
        const double u = static_cast<double>(cmd.field_voltage_pu);
        latest_cmd_pu_ = u;
        if (!c.any_command) {
          c.cmd_min_pu = c.cmd_max_pu = u;
          c.any_command = true;
        }
        c.cmd_min_pu = std::min(c.cmd_min_pu, u);
        c.cmd_max_pu = std::max(c.cmd_max_pu, u);
        const int state = cmd.state;
        if (state != c.last_state) c.changes.push_back(StateChange{static_cast<double>(k) * s_.ts_s, state});
        c.last_state = state;
      } else {
        ++c.commands_invalid;
      }
      return true;
    }
    if (f.id == avr::kStatus.id) {
      avr::Status st{};
      if (rx_status_.check(f, avr::kStatus).status == can::E2eStatus::ok && avr::decode(f, st) == avr::DecodeStatus::ok) {
        ++c.status_frames;
        c.fault_flags_seen |= st.fault_flags;
        latest_flags_ = st.fault_flags;
        c.bad_frames += diff8(st.bad_frames, last_bad_, have_status_[0]);
        c.stale_frames += diff8(st.stale_frames, last_stale_, have_status_[1]);
        c.missed_frames += diff8(st.missed_frames, last_missed_, have_status_[2]);
        c.overruns += diff8(st.overruns, last_overruns_, have_status_[3]);
      }
      return false;
    }
    if (f.id == avr::kStatus2.id) {
      avr::Status2 st{};
      if (rx_status2_.check(f, avr::kStatus2).status == can::E2eStatus::ok &&
          avr::decode(f, st) == avr::DecodeStatus::ok) {
        c.error_frames += diff8(st.error_frames, last_err_, have_status_[4]);
        c.timeouts += diff8(st.timeouts, last_timeouts_, have_status_[5]);
        c.rx_dropped += diff8(st.rx_dropped, last_rxdrop_, have_status_[6]);
        c.loop_time_max_us = std::max<std::uint64_t>(c.loop_time_max_us, st.loop_time_max_us);
      }
      return false;
    }
    return false;
  }

  // Handles received frames until the monotonic deadline, then what is still queued (a realtime
  // plant that falls behind has no time left to wait, but must not let its receive queue
  // overflow). A receive timeout only re-checks the deadline: the bus rounds its waits, so a
  // timeout can come back slightly before the deadline.
  void receive_until(std::int64_t deadline_ns, std::int64_t k) {
    bool queue_empty = false;  // the last receive timed out: nothing was queued a moment ago
    for (;;) {
      const std::int64_t left_us = (deadline_ns - mono_ns()) / 1000;
      if (left_us <= 0) {
        if (!queue_empty) drain(k);
        return;
      }
      can::Frame f;
      std::string err;
      std::uint64_t rx_us = 0;
      const hosted::RxResult rr = bus_.receive(f, left_us, err, &rx_us);
      if (rr == hosted::RxResult::error) {
        fail(err);
        return;
      }
      queue_empty = rr == hosted::RxResult::timeout;
      if (rr == hosted::RxResult::frame) handle_rx(f, k, rx_us);
    }
  }

  // Lockstep's wait for the controller's answers; returns how many commands arrived. It is the
  // per-period hot path, and in a UML guest every system call costs about 50 us, so the common
  // case (the command is the next frame) reads no clock and keeps the socket's receive timeout
  // unchanged: every receive waits the full `timeout_us`. The clock is read only after a frame
  // that is not a command (a status frame, every 10th period), and the wait ends once
  // `timeout_us` has passed since the first of those. So the controller is declared silent after
  // `timeout_us` without any frame, and after at most 2 x `timeout_us` while it sends others.
  std::uint64_t await_commands(std::uint64_t commands, std::int64_t timeout_us, std::int64_t k) {
    std::uint64_t got = 0;
    std::int64_t deadline_ns = -1;
    while (got < commands) {
      can::Frame f;
      std::string err;
      const hosted::RxResult rr = bus_.receive(f, timeout_us, err, nullptr);
      if (rr == hosted::RxResult::error) {
        fail(err);
        break;
      }
      if (rr == hosted::RxResult::timeout) break;
      if (handle_rx(f, k, 0)) {
        ++got;
        continue;
      }
      const std::int64_t now_ns = mono_ns();
      if (deadline_ns < 0) {
        deadline_ns = now_ns + timeout_us * 1000;
      } else if (now_ns >= deadline_ns) {
        break;
      }
    }
    return got;
  }

  void listen_for(std::int64_t wait_us, std::int64_t k) { receive_until(mono_ns() + wait_us * 1000, k); }

  // Handles the frames queued now, without waiting (a realtime controller sends every period,
  // so waiting for silence would never end).
  void drain(std::int64_t k) {
    for (;;) {
      can::Frame f;
      std::string err;
      std::uint64_t rx_us = 0;
      const hosted::RxResult rr = bus_.receive(f, 0, err, &rx_us);
      if (rr != hosted::RxResult::frame) {
        if (rr == hosted::RxResult::error) fail(err);
        return;
      }
      handle_rx(f, k, rx_us);
    }
  }

  void send_setpoint_if_due(std::int64_t k) {
    const double t = static_cast<double>(k) * s_.ts_s;
    const double sp = s_.setpoint.at(t);
    const bool en = s_.enable.at(t) >= 0.5;
    const auto period_k = std::max<std::int64_t>(1, std::llround(s_.setpoint_period_s / s_.ts_s));
    const bool changed = !sp_sent_ || sp != last_sp_ || en != last_en_;
    if (!changed && (k - last_sp_k_) < period_k) return;
    send(avr::encode(avr::SetPoint{static_cast<float>(sp), en}, sp_counter_++), k);
    sp_sent_ = true;
    last_sp_ = sp;
    last_en_ = en;
    last_sp_k_ = k;
  }

  void apply_changes(std::int64_t k) {
    for (const auto& c : s_.changes) {
      if (c.at_k == k) plant_.set_params(c.params, c.loop_gain_multiplier);
    }
  }

  // Sends period k's frames; returns the number of measurement-ID frames and whether a fault
  // touched the measurement.
  std::pair<std::uint64_t, bool> send_period_frames(std::int64_t k, double measured_pu) {
    frames_.clear();
    const bool silent = injector_.silent(k);
    if (!silent) send_setpoint_if_due(k);
    injector_.pre_measurement(k, frames_);
    const bool touched = injector_.measurement(k, static_cast<float>(measured_pu), frames_);
    std::uint64_t meas = 0;
    for (const auto& f : frames_) {
      if (!send(f, k)) break;
      if (!f.error && !f.extended && f.id == avr::kMeasurement.id) ++meas;
    }
    r_.measurement_frames_sent += meas;
    return {meas, touched};
  }

  void record(std::int64_t k, double measured, double applied, bool touched) {
    TraceRow row;
    row.t_s = static_cast<double>(k) * s_.ts_s;
    row.setpoint_pu = s_.setpoint.at(row.t_s);
    row.terminal_voltage_pu = plant_.terminal_voltage_pu();
    row.measured_pu = measured;
    row.field_cmd_pu = latest_cmd_pu_;
    row.applied_field_pu = std::clamp(applied, s_.field_limits.min_pu, s_.field_limits.max_pu);
    row.field_voltage_pu = plant_.field_voltage_pu();
    row.load_pu = s_.load.at(row.t_s);
    row.ctrl_state = r_.ctrl.last_state;
    row.fault_flags = latest_flags_;
    row.meas_faulted = touched;
    r_.trace.push_back(row);
  }

  void advance(std::int64_t k, double u) {
    const double h = s_.ts_s / s_.substeps;
    for (int j = 0; j < s_.substeps; ++j) {
      const double t = static_cast<double>(k) * s_.ts_s + j * h;
      plant_.step(u, s_.load.at(t));
    }
  }

  bool handshake() {
    // The resting plant measures 0 pu; repeating that frame cannot disturb the controller.
    send_setpoint_if_due(0);
    for (int attempt = 0; attempt < opt_.handshake_attempts && r_.ok; ++attempt) {
      std::vector<can::Frame> fr;
      injector_.measurement(-1 - attempt, static_cast<float>(plant_.sensor_output_pu()), fr);
      for (const auto& f : fr) send(f, 0);
      ++r_.handshake_frames;
      if (await_commands(1, opt_.handshake_timeout_us, 0) == 1) {
        // Let a slow second answer (for example from an INIT step) arrive, then start clean.
        timespec pause{0, 30000000};
        nanosleep(&pause, nullptr);
        drain(0);
        sp_sent_ = false;  // t = 0 starts with a fresh set-point frame
        return true;
      }
    }
    fail("controller did not answer a measurement frame within " +
         std::to_string(opt_.handshake_attempts * opt_.handshake_timeout_us / 1000) + " ms (is fopid-ctrl running on " +
         opt_.iface + "?)");
    return false;
  }

  void run_lockstep() {
    if (!handshake()) return;
    const std::int64_t n = s_.periods();
    double prev_cmd = latest_cmd_pu_;
    int consecutive_missing = 0;
    for (std::int64_t k = 0; k < n && r_.ok; ++k) {
      apply_changes(k);
      const double measured = plant_.sensor_output_pu() + noise_.next_pu();
      const auto [meas_frames, touched] = send_period_frames(k, measured);
      if (const std::int64_t wait_us = injector_.silent_wall_wait_us(k); wait_us > 0) {
        // A lockstep controller only notices silence through its wall-clock idle steps: give it
        // that wall time once, at the start of the silent window, and record what it sends.
        listen_for(wait_us, k);
      }
      if (meas_frames > 0) {
        // fopid-ctrl steps on every frame with the measurement ID, valid or not, so faulty
        // frames are answered too; the shorter wait only bounds the cost when one is not.
        const std::int64_t timeout = touched ? opt_.faulty_reply_timeout_us : opt_.reply_timeout_us;
        const std::uint64_t got = await_commands(meas_frames, timeout, k);
        if (got < meas_frames && !touched) {
          r_.ctrl.replies_missing += meas_frames - got;
          if (++consecutive_missing >= opt_.max_consecutive_missing) {
            fail("controller stopped answering measurement frames at t = " + std::to_string(static_cast<double>(k) * s_.ts_s) + " s");
          }
        } else {
          consecutive_missing = 0;
        }
      }
      const double u = s_.delay_samples == 0 ? latest_cmd_pu_ : prev_cmd;
      prev_cmd = latest_cmd_pu_;
      record(k, measured, u, touched);
      advance(k, u);
    }
    drain(n);
  }

  void run_realtime() {
    // Give the controller a moment to bind its socket; it waits for our first frame.
    timespec pause{0, 200000000};
    nanosleep(&pause, nullptr);
    drain(0);
    const std::int64_t n = s_.periods();
    const auto period_ns = static_cast<std::int64_t>(std::llround(s_.ts_s * 1e9));
    timespec next{};
    clock_gettime(CLOCK_MONOTONIC, &next);
    std::vector<double> late_us;
    late_us.reserve(static_cast<std::size_t>(n));
    auto to_ns = [](const timespec& ts) { return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec; };
    for (std::int64_t k = 0; k < n && r_.ok; ++k) {
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
      period_wall_us_ = wall_us();
      const std::int64_t lateness = mono_ns() - to_ns(next);
      late_us.push_back(static_cast<double>(lateness) / 1000.0);
      if (lateness > period_ns) ++r_.jitter.missed_deadlines;
      apply_changes(k);
      const double measured = plant_.sensor_output_pu() + noise_.next_pu();
      const auto [meas_frames, touched] = send_period_frames(k, measured);
      (void)meas_frames;
      // Whatever the controller answers before the next period applies from then on.
      const double u = latest_cmd_pu_;
      record(k, measured, u, touched);
      std::int64_t next_ns = to_ns(next) + period_ns;
      next.tv_sec = static_cast<time_t>(next_ns / 1000000000);
      next.tv_nsec = static_cast<long>(next_ns % 1000000000);
      receive_until(next_ns, k);
      advance(k, u);
    }
    drain(n);
    if (!late_us.empty()) {
      std::sort(late_us.begin(), late_us.end());
      r_.jitter.samples = late_us.size();
      r_.jitter.p50_us = late_us[late_us.size() / 2];
      r_.jitter.p99_us = late_us[std::min(late_us.size() - 1, late_us.size() * 99 / 100)];
      r_.jitter.max_us = late_us.back();
    }
  }

  std::uint64_t period_wall_us_ = 0;
  const Scenario& s_;
  Bus& bus_;
  PlantLoopOptions opt_;
  AvrPlantSim plant_;
  hosted::MeasurementNoise noise_;
  FaultInjector injector_;
  can::E2eReceiver rx_cmd_, rx_status_, rx_status2_;
  PlantRunResult r_;
  std::vector<can::Frame> frames_;
  double latest_cmd_pu_ = 0.0;
  int latest_flags_ = 0;
  bool sp_sent_ = false;
  double last_sp_ = 0.0;
  bool last_en_ = false;
  std::int64_t last_sp_k_ = 0;
  std::uint8_t sp_counter_ = 0;
  std::uint8_t last_bad_ = 0, last_stale_ = 0, last_missed_ = 0, last_overruns_ = 0;
  std::uint8_t last_err_ = 0, last_timeouts_ = 0, last_rxdrop_ = 0;
  bool have_status_[7] = {false, false, false, false, false, false, false};
};

}  // namespace

PlantRunResult run_plant_loop(const Scenario& s, Bus& bus, const PlantLoopOptions& opt) {
  Session session(s, bus, opt);
  return session.run();
}

}  // namespace fopid::hil
