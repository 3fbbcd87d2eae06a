#pragma once
// The firmware's application as the device under test of the plant loop, in process: the
// portable ControlApp (firmware/app) with the laws of a coefficient file, behind a simulated HAL,
// stepped as fopid-ctrl steps it in lockstep (once at start, then once per frame with the
// measurement ID, on a step clock of k * period). The plant loop talks to it through its Bus
// interface, so it sees exactly what it sees of fopid-ctrl over vcan, minus the kernel.
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "common/can/avr_messages.hpp"
#include "common/hosted/socketcan.hpp"
#include "common/runtime/table.hpp"
#include "firmware/app/app_config.hpp"
#include "firmware/app/control_app.hpp"
#include "firmware/app/law_set.hpp"
#include "hil/runner/bus.hpp"

namespace fopid::hil {

template <class R>
class DeviceUnderTest final : public Bus {
 public:
  DeviceUnderTest(const std::vector<runtime::Design<R>>& designs, const fw::AppConfig& config, float error_full_scale,
                  float command_full_scale)
      : laws_(std::make_unique<fw::LawSet<R>>(designs.data(), static_cast<std::uint8_t>(designs.size()),
                                              config.derivative_on, error_full_scale, command_full_scale)),
        hal_(*this), app_(hal_, config, laws_->designs(), laws_->count()), period_us_(config.period_us) {
    step();  // INIT before the first frame, as fopid-ctrl's lockstep runner
  }
  DeviceUnderTest(const DeviceUnderTest&) = delete;
  DeviceUnderTest& operator=(const DeviceUnderTest&) = delete;

  bool send(const can::Frame& frame, std::string&) override {
    // The Linux HAL's ring holds 256 frames; beyond that a frame is lost and counted.
    if (to_app_.size() < kRing) {
      to_app_.push_back(frame);
    } else {
      ++dropped_;
    }
    if (!frame.error && !frame.extended && frame.id == can::avr::kMeasurement.id) step();
    return true;
  }
  hosted::RxResult receive(can::Frame& out, std::int64_t, std::string&, std::uint64_t* rx_time_us) override {
    if (rx_time_us != nullptr) *rx_time_us = 0;
    if (from_app_.empty()) return hosted::RxResult::timeout;
    out = from_app_.front();
    from_app_.pop_front();
    return hosted::RxResult::frame;
  }
  std::uint32_t kernel_drops() const override { return 0; }

  const fw::AppStatus& status() const { return app_.status(); }

 private:
  static constexpr std::size_t kRing = 256;

  class SimHal final : public fw::Hal {
   public:
    explicit SimHal(DeviceUnderTest& d) : d_(d) {}
    bool can_receive(can::Frame& out) override {
      if (d_.to_app_.empty()) return false;
      out = d_.to_app_.front();
      d_.to_app_.pop_front();
      return true;
    }
    bool can_transmit(const can::Frame& frame) override {
      d_.from_app_.push_back(frame);
      return true;
    }
    std::uint64_t now_us() const override { return d_.step_us_; }  // the step clock: loop time 0
    void watchdog_kick() override {}
    std::uint32_t rx_dropped() const override { return d_.dropped_; }

   private:
    DeviceUnderTest& d_;
  };

  void step() {
    app_.step(step_us_);
    step_us_ += period_us_;
  }

  std::unique_ptr<fw::LawSet<R>> laws_;
  SimHal hal_;
  fw::ControlApp<typename fw::LawSet<R>::Law> app_;
  std::uint32_t period_us_;
  std::uint64_t step_us_ = 0;
  std::uint32_t dropped_ = 0;
  std::deque<can::Frame> to_app_;
  std::deque<can::Frame> from_app_;
};

}  // namespace fopid::hil
