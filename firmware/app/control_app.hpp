#pragma once
// The portable AVR control application: one step() per sample period, all storage inside the
// object (no allocation at all), hardware only through Hal.
//
// Controller concept (satisfied by fopid::runtime::Controller<Float32> and, through
// firmware/app/q31_law.hpp, by Controller<Q31>; the tests use small doubles):
//   float step(float error)            one sample; returns the saturated command
//   void  reset()                      zero state
//   void  start(float u, float error)  bumpless start: state such that step(error) returns u
//
// State machine
//   INIT                  first step: validates the configuration -> WAIT_FOR_MEASUREMENT
//                         (or FAULT with invalid_config, permanently)
//   WAIT_FOR_MEASUREMENT  safe command; -> RUN on a valid measurement while enabled. The
//                         rate-limited set-point starts at the measurement and the controller
//                         starts from the present command, so the start is bumpless.
//   RUN                   command = controller; -> WAIT on enable = 0; -> FAULT on any fault
//   FAULT                 safe command (hold or ramp); recovery -> RUN after N consecutive valid
//                         measurements (recovery_valid_measurements > 0) or, with N = 0, only
//                         after enable goes 0 (-> WAIT) and back to 1.
// Faults: measurement timeout (RUN only), E2E failure of any received frame (wrong length, CRC,
// counter jump), out-of-range value, non-finite controller output, loop overrun.
// A repeated counter is stale data: counted, ignored, and caught by the timeout if it persists.
#include <cstddef>
#include <cstdint>

#include "common/can/avr_codec.hpp"
#include "common/can/avr_messages.hpp"
#include "common/can/e2e.hpp"
#include "common/can/frame.hpp"
#include "firmware/app/app_config.hpp"
#include "firmware/app/app_state.hpp"
#include "firmware/app/hal.hpp"

namespace fopid::fw {

// One selectable design. With DerivativeOn::error, 'law' realises the whole C(s) on the error.
// With DerivativeOn::measurement, 'law' realises C without its derivative term (P and I, with the
// design's limits) and 'derivative' the derivative term alone (Kd s^mu, limits that never bind),
// driven by the measurement's change since RUN was entered: u = C_PI(r - y) - D(y - y0). The
// set-point never reaches the derivative, so a step has no kick, and no saturated partial sum is
// ever compensated afterwards (a FOPID kick of ~1e5 pu clipped inside the law cannot be undone).
template <class Controller>
struct Design {
  Controller* law = nullptr;
  Controller* derivative = nullptr;
};

inline constexpr std::uint8_t kMaxDesigns = 16;  // Ds_DesignIndex range in avr.dbc

template <class Controller>
class ControlApp {
 public:
  ControlApp(Hal& hal, const AppConfig& config, const Design<Controller>* designs, std::uint8_t design_count)
      : hal_(hal), cfg_(config), designs_(designs), design_count_(design_count),
        rx_meas_(config.max_delta_counter), rx_setpoint_(config.max_delta_counter),
        rx_design_(config.max_delta_counter) {}

  // One control period. now_us: release time of this period on the board's clock (or simulated
  // time in lockstep); a gap of more than 1.5 periods since the last step counts as an overrun.
  void step(std::uint64_t now_us) {
    const std::uint64_t t0 = hal_.now_us();
    events_ = 0;
    fresh_measurement_ = false;
    if (st_.state == State::init) {
      enter_from_init();
    } else {
      check_timing(now_us);
      receive();
      supervise();
    }
    compute_command();
    transmit(t0);
    last_now_us_ = now_us;
    has_last_now_ = true;
    ++st_.steps;
    hal_.watchdog_kick();
  }

  const AppStatus& status() const { return st_; }
  const AppConfig& config() const { return cfg_; }

 private:
  static constexpr float clampf(float x, float lo, float hi) { return x < lo ? lo : (x > hi ? hi : x); }
  float ts_s() const { return static_cast<float>(cfg_.period_us) * 1e-6f; }

  bool designs_valid() const {
    if (designs_ == nullptr || design_count_ < 1 || design_count_ > kMaxDesigns) return false;
    if (cfg_.initial_design >= design_count_) return false;
    for (std::uint8_t i = 0; i < design_count_; ++i) {
      if (designs_[i].law == nullptr) return false;
      if (cfg_.derivative_on == DerivativeOn::measurement && designs_[i].derivative == nullptr) return false;
    }
    return true;
  }

  void enter_from_init() {
    config_ok_ = first_invalid_field(cfg_) == nullptr && designs_valid();
    if (config_ok_) {
      st_.field_cmd_pu = cfg_.safe_field_pu;
      st_.enabled = cfg_.enabled_at_start;
      st_.target_setpoint_pu = cfg_.initial_setpoint_pu;
      st_.setpoint_pu = cfg_.initial_setpoint_pu;
      st_.active_design = cfg_.initial_design;
      st_.state = State::wait_for_measurement;
    } else {
      // Nothing in the configuration can be trusted: command zero, clamped to the DBC range.
      st_.field_cmd_pu = 0.0f;
      enter_fault(fault::invalid_config);
    }
  }

  void check_timing(std::uint64_t now_us) {
    if (has_last_now_ && now_us > last_now_us_ &&
        (now_us - last_now_us_) * 2u > 3u * static_cast<std::uint64_t>(cfg_.period_us)) {
      ++st_.overruns;
      events_ |= fault::overrun;
    }
    if (cfg_.overrun_budget_us != 0 && last_loop_over_budget_) {
      last_loop_over_budget_ = false;
      ++st_.overruns;
      events_ |= fault::overrun;
    }
  }

  void count_e2e(const can::E2eResult& r) {
    if (r.status == can::E2eStatus::repeated) {
      ++st_.stale_frames;
    } else if (r.status != can::E2eStatus::ok) {
      ++st_.bad_frames;
      events_ |= fault::e2e;
    } else {
      st_.missed_frames += r.lost;
    }
  }

  // A protocol frame through its E2E check and its decoder; a frame that decodes but whose
  // value the application does not accept (in_range false) is a bad frame and an out-of-range
  // event. False when the frame is not to be used.
  template <class Message, class InRange>
  bool accept(const can::Frame& f, can::E2eReceiver& rx, const can::MessageSpec& spec, Message& out, InRange in_range) {
    const auto r = rx.check(f, spec);
    count_e2e(r);
    if (r.status != can::E2eStatus::ok) return false;
    if (can::avr::decode(f, out) != can::avr::DecodeStatus::ok || !in_range(out)) {
      ++st_.bad_frames;
      events_ |= fault::out_of_range;
      return false;
    }
    return true;
  }

  void on_measurement(const can::Frame& f) {
    can::avr::Measurement m{};
    const auto in_range = [this](const can::avr::Measurement& v) {
      return !(v.terminal_voltage_pu < cfg_.measurement_min_pu || v.terminal_voltage_pu > cfg_.measurement_max_pu);
    };
    if (!accept(f, rx_meas_, can::avr::kMeasurement, m, in_range)) return;
    st_.measurement_pu = m.terminal_voltage_pu;
    fresh_measurement_ = true;
  }

  void on_setpoint(const can::Frame& f) {
    can::avr::SetPoint sp{};
    const auto in_range = [this](const can::avr::SetPoint& v) {
      return !(v.voltage_ref_pu < cfg_.setpoint_min_pu || v.voltage_ref_pu > cfg_.setpoint_max_pu);
    };
    if (!accept(f, rx_setpoint_, can::avr::kSetPoint, sp, in_range)) return;
    st_.target_setpoint_pu = sp.voltage_ref_pu;
    if (!sp.enable) saw_disable_ = true;
    st_.enabled = sp.enable;
  }

  void on_design(const can::Frame& f) {
    can::avr::DesignSelect ds{};
    const auto in_range = [this](const can::avr::DesignSelect& v) { return v.design_index < design_count_; };
    if (!accept(f, rx_design_, can::avr::kDesignSelect, ds, in_range)) return;
    requested_design_ = ds.design_index;
    design_requested_ = true;
  }

  void receive() {
    can::Frame f{};
    for (std::uint8_t n = 0; n < cfg_.rx_frames_per_step && hal_.can_receive(f); ++n) {
      if (f.error) {
        ++st_.error_frames;
      } else if (f.extended) {
        ++st_.ignored_frames;
      } else if (f.id == can::avr::kMeasurement.id) {
        on_measurement(f);
      } else if (f.id == can::avr::kSetPoint.id) {
        on_setpoint(f);
      } else if (f.id == can::avr::kDesignSelect.id) {
        on_design(f);
      } else {
        ++st_.ignored_frames;
      }
    }
    if (fresh_measurement_) {
      periods_without_measurement_ = 0;
    } else if (periods_without_measurement_ < 0xFFFFu) {
      ++periods_without_measurement_;
    }
  }

  const Design<Controller>& active() const { return designs_[st_.active_design]; }

  void start_run() {
    // Bumpless: the ramped set-point starts at the measurement (zero error), the controller at
    // the present command, the measurement derivative at zero input.
    st_.setpoint_pu = clampf(st_.measurement_pu, cfg_.setpoint_min_pu, cfg_.setpoint_max_pu);
    measurement_at_start_pu_ = st_.measurement_pu;
    const Design<Controller>& d = active();
    d.law->reset();
    d.law->start(st_.field_cmd_pu, st_.setpoint_pu - st_.measurement_pu);
    if (d.derivative != nullptr) d.derivative->reset();
    st_.state = State::run;
  }

  void enter_fault(std::uint8_t causes) {
    if (st_.state != State::fault) {
      st_.fault_flags = 0;
      ++st_.faults_entered;
    }
    st_.fault_flags = static_cast<std::uint8_t>(st_.fault_flags | causes);
    st_.state = State::fault;
    valid_in_fault_ = 0;
    saw_disable_ = false;
  }

  void apply_design_request() {
    if (!design_requested_) return;
    design_requested_ = false;
    if (requested_design_ == st_.active_design) return;
    st_.active_design = requested_design_;
    if (st_.state == State::run) {
      // Bumpless switch: the new law continues from the last command.
      const Design<Controller>& d = active();
      d.law->reset();
      d.law->start(st_.field_cmd_pu, st_.setpoint_pu - st_.measurement_pu);
      measurement_at_start_pu_ = st_.measurement_pu;
      if (d.derivative != nullptr) d.derivative->reset();
    }
  }

  void supervise() {
    if (st_.state == State::run && periods_without_measurement_ >= cfg_.timeout_periods) {
      ++st_.timeouts;
      events_ |= fault::timeout;
    }
    if (events_ != 0) {
      enter_fault(events_);
      return;
    }
    apply_design_request();
    switch (st_.state) {
      case State::wait_for_measurement:
        if (st_.enabled && fresh_measurement_) start_run();
        break;
      case State::run:
        if (!st_.enabled) st_.state = State::wait_for_measurement;
        break;
      case State::fault:
        if (!config_ok_) break;
        if (cfg_.recovery_valid_measurements > 0) {
          if (fresh_measurement_) ++valid_in_fault_;
          if (periods_without_measurement_ >= cfg_.timeout_periods) valid_in_fault_ = 0;
          if (valid_in_fault_ >= cfg_.recovery_valid_measurements) {
            if (st_.enabled) {
              start_run();
            } else {
              st_.state = State::wait_for_measurement;
            }
          }
        } else if (saw_disable_ && !st_.enabled) {
          st_.state = State::wait_for_measurement;
        }
        break;
      case State::init:
        break;
    }
  }

  void compute_command() {
    const float lo = config_ok_ ? cfg_.field_min_pu : 0.0f;
    const float hi = config_ok_ ? cfg_.field_max_pu : 0.0f;
    if (st_.state == State::run) {
      const float max_step = cfg_.setpoint_rate_pu_per_s * ts_s();
      st_.setpoint_pu += clampf(st_.target_setpoint_pu - st_.setpoint_pu, -max_step, max_step);
      const Design<Controller>& d = active();
      float u = d.law->step(st_.setpoint_pu - st_.measurement_pu);
      if (cfg_.derivative_on == DerivativeOn::measurement) {
        u -= d.derivative->step(st_.measurement_pu - measurement_at_start_pu_);
      }
      if (!detail::finite(u)) {
        enter_fault(fault::non_finite);
      } else {
        st_.field_cmd_pu = clampf(u, lo, hi);
        return;
      }
    }
    if (config_ok_ && cfg_.safe_action == SafeAction::ramp) {
      const float max_step = cfg_.safe_ramp_pu_per_s * ts_s();
      st_.field_cmd_pu += clampf(cfg_.safe_field_pu - st_.field_cmd_pu, -max_step, max_step);
    }
    st_.field_cmd_pu = clampf(st_.field_cmd_pu, lo, hi);
  }

  void send(const can::Frame& f) {
    if (!hal_.can_transmit(f)) ++st_.tx_failures;
  }

  void transmit(std::uint64_t t0) {
    send(can::avr::encode(can::avr::FieldCommand{st_.field_cmd_pu, static_cast<std::uint8_t>(st_.state)},
                          tx_counter_cmd_++));
    const std::uint64_t t1 = hal_.now_us();
    st_.loop_time_us = static_cast<std::uint32_t>(t1 >= t0 ? t1 - t0 : 0u);
    if (st_.loop_time_us > st_.loop_time_max_us) st_.loop_time_max_us = st_.loop_time_us;
    last_loop_over_budget_ = cfg_.overrun_budget_us != 0 && st_.loop_time_us > cfg_.overrun_budget_us;
    // Countdowns rather than steps % divider: no 64-bit division on 32-bit targets.
    const bool send_status = status_countdown_ == 0;
    const bool send_status2 = status2_countdown_ == 0;
    status_countdown_ = send_status ? static_cast<std::uint16_t>(cfg_.status_divider - 1u)
                                    : static_cast<std::uint16_t>(status_countdown_ - 1u);
    status2_countdown_ = send_status2 ? static_cast<std::uint16_t>(cfg_.status2_divider - 1u)
                                      : static_cast<std::uint16_t>(status2_countdown_ - 1u);
    if (send_status) {
      can::avr::Status s{};
      s.state = static_cast<std::uint8_t>(st_.state);
      s.fault_flags = st_.fault_flags;
      s.bad_frames = static_cast<std::uint8_t>(st_.bad_frames);
      s.stale_frames = static_cast<std::uint8_t>(st_.stale_frames);
      s.missed_frames = static_cast<std::uint8_t>(st_.missed_frames);
      s.overruns = static_cast<std::uint8_t>(st_.overruns);
      s.loop_time_us = static_cast<std::uint16_t>(st_.loop_time_us > 0xFFFFu ? 0xFFFFu : st_.loop_time_us);
      send(can::avr::encode(s, tx_counter_status_++));
    }
    if (send_status2) {
      can::avr::Status2 s{};
      s.active_design = st_.active_design;
      s.loop_time_max_us = static_cast<std::uint16_t>(st_.loop_time_max_us > 0xFFFFu ? 0xFFFFu : st_.loop_time_max_us);
      s.error_frames = static_cast<std::uint8_t>(st_.error_frames);
      s.tx_failures = static_cast<std::uint8_t>(st_.tx_failures);
      s.rx_dropped = static_cast<std::uint8_t>(hal_.rx_dropped());
      s.timeouts = static_cast<std::uint8_t>(st_.timeouts);
      send(can::avr::encode(s, tx_counter_status2_++));
    }
  }

  Hal& hal_;
  AppConfig cfg_;
  const Design<Controller>* designs_;
  std::uint8_t design_count_;
  AppStatus st_{};
  can::E2eReceiver rx_meas_;
  can::E2eReceiver rx_setpoint_;
  can::E2eReceiver rx_design_;
  std::uint64_t last_now_us_ = 0;
  bool has_last_now_ = false;
  bool last_loop_over_budget_ = false;
  bool config_ok_ = false;
  bool fresh_measurement_ = false;
  bool saw_disable_ = false;
  bool design_requested_ = false;
  std::uint8_t requested_design_ = 0;
  std::uint8_t events_ = 0;
  std::uint16_t periods_without_measurement_ = 0;
  std::uint16_t valid_in_fault_ = 0;
  float measurement_at_start_pu_ = 0.0f;
  std::uint8_t tx_counter_cmd_ = 0;
  std::uint8_t tx_counter_status_ = 0;
  std::uint8_t tx_counter_status2_ = 0;
  std::uint16_t status_countdown_ = 0;
  std::uint16_t status2_countdown_ = 0;
};

}  // namespace fopid::fw
