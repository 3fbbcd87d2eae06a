#pragma once
// Drives a ControlApp through the fake HAL: queues protected frames, steps with simulated time
// and decodes what the application sent.
#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "common/can/avr_codec.hpp"
#include "firmware/app/control_app.hpp"
#include "tests/firmware/app/fake_hal.hpp"

namespace fopid::fw::test {

template <class C>
struct Rig {
  FakeHal hal;
  AppConfig cfg;
  std::vector<C> laws;
  std::vector<C> derivs;
  std::vector<Design<C>> designs;
  std::optional<ControlApp<C>> app;
  std::uint8_t meas_ctr = 0;
  std::uint8_t sp_ctr = 0;
  std::uint8_t ds_ctr = 0;
  std::uint64_t t_us = 0;

  explicit Rig(std::size_t n_designs = 1, C proto = C{}) : laws(n_designs, proto), derivs(n_designs, proto) {}

  void build(bool with_derivative = false) {
    designs.clear();
    for (std::size_t i = 0; i < laws.size(); ++i) {
      designs.push_back(Design<C>{&laws[i], with_derivative ? &derivs[i] : nullptr});
    }
    app.emplace(hal, cfg, designs.data(), static_cast<std::uint8_t>(designs.size()));
  }

  void meas(float v_pu) { hal.rx.push_back(can::avr::encode(can::avr::Measurement{v_pu}, meas_ctr++)); }
  void setpoint(float v_pu, bool enable) {
    hal.rx.push_back(can::avr::encode(can::avr::SetPoint{v_pu, enable}, sp_ctr++));
  }
  void design(std::uint8_t index) { hal.rx.push_back(can::avr::encode(can::avr::DesignSelect{index}, ds_ctr++)); }
  void step() {
    app->step(t_us);
    t_us += cfg.period_us;
  }
  void step_meas(float v_pu) {
    meas(v_pu);
    step();
  }
  // One step on a frame the test built or damaged itself.
  void step_frame(const can::Frame& f) {
    hal.rx.push_back(f);
    step();
  }
  // The next measurement frame, E2E-protected with the next counter, not yet queued.
  can::Frame meas_frame(float v_pu) { return can::avr::encode(can::avr::Measurement{v_pu}, meas_ctr++); }
  State state() const { return app->status().state; }
  std::uint8_t flags() const { return app->status().fault_flags; }

  // Initialised, enabled, running on a first measurement of v_pu.
  void start_running(float v_pu = 1.0f) {
    build();
    step();  // INIT -> WAIT
    setpoint(cfg.initial_setpoint_pu, true);
    step_meas(v_pu);
    ASSERT_EQ(state(), State::run);
  }

  std::vector<can::avr::FieldCommand> commands() const {
    std::vector<can::avr::FieldCommand> out;
    for (const auto& f : hal.tx) {
      can::avr::FieldCommand c{};
      if (f.id == can::avr::kFieldCommand.id) {
        EXPECT_EQ(can::avr::decode(f, c), can::avr::DecodeStatus::ok);
        out.push_back(c);
      }
    }
    return out;
  }
  can::avr::FieldCommand last_command() const {
    const auto c = commands();
    EXPECT_FALSE(c.empty());
    return c.empty() ? can::avr::FieldCommand{} : c.back();
  }
};

}  // namespace fopid::fw::test
