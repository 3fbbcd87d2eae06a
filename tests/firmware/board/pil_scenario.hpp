#pragma once
// A closed-loop scenario for PIL, run on the host with the host build of the application: the
// AVR plant of Pan & Das (common/model/avr_plant.hpp, each first-order block discretised exactly
// under zero-order hold at the control period) closes the loop through the real CAN frames.
// Every frame the controller received is recorded with its bus time (the PIL input stream), and
// every frame it sent (the expected PIL output). Events exercise the paths the target must
// reproduce: WAIT until enabled, RUN, a set-point step, a corrupted frame (FAULT, ramp to the
// safe value), recovery by an enable toggle.
#include <cmath>
#include <cstdint>
#include <deque>
#include <vector>

#include "common/can/avr_codec.hpp"
#include "common/can/frame.hpp"
#include "common/model/avr_plant.hpp"
#include "firmware/app/hal.hpp"
#include "firmware/board/common/app_instance.hpp"
#include "firmware/board/pil/frame_record.hpp"
#include "tests/firmware/app/fake_hal.hpp"

namespace fopid::test {

class LoopHal final : public fw::Hal {
 public:
  std::deque<can::Frame> rx;
  std::vector<board::pil::FrameRecord> tx;
  std::uint64_t now = 0;
  bool can_receive(can::Frame& out) override { return fw::test::pop_frame(rx, out); }
  bool can_transmit(const can::Frame& f) override {
    tx.push_back({static_cast<std::uint32_t>(now), f});
    return true;
  }
  std::uint64_t now_us() const override { return now; }
  void watchdog_kick() override {}
};

struct FirstOrder {
  double gain, a, x = 0.0;  // a = exp(-Ts / tau)
  double step(double u) {
    x = a * x + (1.0 - a) * gain * u;
    return x;
  }
};

struct Scenario {
  std::vector<board::pil::FrameRecord> input;     // frames the controller received
  std::vector<board::pil::FrameRecord> expected;  // frames the host build transmitted
  std::vector<double> measurement_pu;
  std::vector<std::uint8_t> command_state;  // Cmd_State of each step's field command
};

inline Scenario record_closed_loop(std::uint32_t steps) {
  const fw::AppConfig cfg = board::board_app_config();
  const double ts = cfg.period_us * 1e-6;
  const model::AvrPlantParams p{};
  auto block = [ts](const model::FirstOrderBlock& b) { return FirstOrder{b.gain, std::exp(-ts / b.tau_s)}; };
  FirstOrder amp = block(p.amplifier), exc = block(p.exciter), gen = block(p.generator), sen = block(p.sensor);

  LoopHal hal;
  board::AppInstance app(hal, cfg);
  Scenario sc;
  std::uint8_t meas_counter = 0, sp_counter = 0;
  double field_pu = 0.0;
  for (std::uint32_t k = 0; k < steps; ++k) {
    const std::uint64_t t = static_cast<std::uint64_t>(k) * cfg.period_us;
    hal.now = t;
    auto send = [&](const can::Frame& f) {
      hal.rx.push_back(f);
      sc.input.push_back({static_cast<std::uint32_t>(t), f});
    };
    const double ms = static_cast<double>(t) / 1000.0;
    // Operator: enabled from 20 ms, off at 3500 ms, on again at 3600 ms; set-point 1.0 pu (reached
    // through the application's 0.5 pu/s rate limit), then 1.05 pu from 3000 ms; every 10 ms.
    if (k % 10 == 0) {
      can::avr::SetPoint sp;
      sp.enable = ms >= 20.0 && !(ms >= 3500.0 && ms < 3600.0);
      sp.voltage_ref_pu = ms >= 3000.0 ? 1.05f : 1.0f;
      send(can::avr::encode(sp, sp_counter));
      sp_counter = static_cast<std::uint8_t>((sp_counter + 1) & 0x0F);
    }
    // Plant: measurement of the sensor output, every period; one corrupted CRC at 3300 ms.
    const double y = sen.x;
    sc.measurement_pu.push_back(y);
    can::avr::Measurement m;
    m.terminal_voltage_pu = static_cast<float>(y);
    can::Frame mf = can::avr::encode(m, meas_counter);
    meas_counter = static_cast<std::uint8_t>((meas_counter + 1) & 0x0F);
    if (k == 3300) mf.data[0] = static_cast<std::uint8_t>(mf.data[0] ^ 0x5A);
    send(mf);

    const std::size_t before = hal.tx.size();
    app.step(t);
    for (std::size_t i = before; i < hal.tx.size(); ++i) {
      can::avr::FieldCommand cmd;
      if (can::avr::decode(hal.tx[i].frame, cmd) == can::avr::DecodeStatus::ok) {
        field_pu = cmd.field_voltage_pu;
        sc.command_state.push_back(cmd.state);
      }
    }
    // Field command held over the period (ZOH) through amplifier, exciter, generator, sensor.
    sen.step(gen.step(exc.step(amp.step(field_pu))));
  }
  sc.expected = hal.tx;
  return sc;
}

}  // namespace fopid::test
