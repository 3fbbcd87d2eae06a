// Fuzz target: the application's receive path and state machine, with the real runtime
// controller (common/runtime, float32) on a two-design PID table.
// Input: 4 configuration bytes, then operations (queue a measurement / set-point / design
// selection / arbitrary frame, step, step after a gap, change the loop time, toggle TX failure).
// Queued protocol frames get a valid E2E header when bit 7 of the operation is set, so inputs
// reach the range checks and the control law.
// Invariants after every step: the field command is finite and inside the configured limits
// (zero for an invalid configuration), the transmitted command frame agrees with it, the state
// is one of the four, and FAULT always carries a cause.
#include <cstddef>
#include <cstdint>

#include "common/can/avr_codec.hpp"
#include "common/can/avr_messages.hpp"
#include "common/can/e2e.hpp"
#include "common/runtime/controller.hpp"
#include "common/runtime/table.hpp"
#include "firmware/app/control_app.hpp"
#include "tests/common/runtime/design_builder.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

namespace rt = fopid::runtime;
namespace fw = fopid::fw;
namespace can = fopid::can;

// The integral branch has a lag, then a lead (an Oustaloup-like pair); the derivative branch is a
// differentiator with roll-off.
constexpr rt::Design<rt::Float32> make_design(float kp, float gi, float kd, float lo, float hi) {
  return rt::test::DesignBuilder<rt::Float32>(lo, hi)
      .p(kp)
      .i(gi, {{0.002f, 0.5f}, {0.02f, -0.4f}})
      .d(kd, {{0.3f, -1.0f}})
      .design;
}

constexpr rt::Table<rt::Float32, 2> make_table() {
  auto t = rt::test::table_of<rt::Float32, 2>(0.001f, 1.0f, 1.0f);
  t.designs[0] = make_design(0.96f, 0.00018f, 28.0f, -8.0f, 8.0f);
  t.designs[1] = make_design(0.12f, 0.000024f, 180.0f, -12.0f, 12.0f);
  t.checksum = rt::content_checksum(t);
  return t;
}

constexpr rt::Table<rt::Float32, 2> kTable = make_table();
static_assert(rt::validate(kTable) == rt::TableStatus::ok, "fuzz table must be valid");

class FuzzHal final : public fw::Hal {
 public:
  bool can_receive(can::Frame& out) override {
    if (head_ == tail_) return false;
    out = q_[head_++ % kQ];
    return true;
  }
  bool can_transmit(const can::Frame& f) override {
    if (!tx_ok) return false;
    if (f.id == can::avr::kFieldCommand.id) {
      last_cmd = f;
      have_cmd = true;
    }
    return true;
  }
  std::uint64_t now_us() const override {
    clock_us += advance_us;
    return clock_us;
  }
  void watchdog_kick() override { ++kicks; }
  void push(const can::Frame& f) {
    if (tail_ - head_ < kQ) q_[tail_++ % kQ] = f;
  }

  bool tx_ok = true;
  bool have_cmd = false;
  can::Frame last_cmd{};
  mutable std::uint64_t clock_us = 0;
  std::uint64_t advance_us = 0;
  std::uint64_t kicks = 0;

 private:
  static constexpr std::size_t kQ = 64;
  can::Frame q_[kQ]{};
  std::size_t head_ = 0;
  std::size_t tail_ = 0;
};

struct Reader {
  const std::uint8_t* p;
  std::size_t n;
  std::size_t i = 0;
  bool more() const { return i < n; }
  std::uint8_t u8() { return i < n ? p[i++] : 0; }
  std::uint16_t u16() {
    const std::uint16_t lo = u8();
    return static_cast<std::uint16_t>(lo | (u8() << 8));
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in{data, size};
  const std::uint8_t c0 = in.u8();
  const std::uint8_t c1 = in.u8();
  const std::uint8_t c2 = in.u8();
  const std::uint8_t c3 = in.u8();
  fw::AppConfig cfg;
  cfg.safe_action = (c0 & 1u) ? fw::SafeAction::hold : fw::SafeAction::ramp;
  cfg.derivative_on = (c0 & 2u) ? fw::DerivativeOn::measurement : fw::DerivativeOn::error;
  cfg.enabled_at_start = (c0 & 4u) != 0;
  cfg.recovery_valid_measurements = static_cast<std::uint16_t>((c0 >> 3) & 7u);
  cfg.timeout_periods = static_cast<std::uint8_t>(1u + (c1 & 7u));
  cfg.max_delta_counter = static_cast<std::uint8_t>(1u + ((c1 >> 3) & 7u));
  cfg.initial_design = static_cast<std::uint8_t>((c1 >> 6) & 1u);
  cfg.overrun_budget_us = (c1 & 0x80u) ? 0u : 500u;
  cfg.field_min_pu = -static_cast<float>(c2 % 12u);
  cfg.field_max_pu = static_cast<float>(c3 % 12u);
  cfg.safe_field_pu = 0.0f;
  cfg.setpoint_rate_pu_per_s = 0.5f + static_cast<float>(c2 >> 4);
  const bool config_valid = fw::first_invalid_field(cfg) == nullptr;

  rt::Controller<rt::Float32> law0(kTable.designs[0]);
  rt::Controller<rt::Float32> law1(kTable.designs[1]);
  rt::Design<rt::Float32> d0 = kTable.designs[0];
  d0.n_branches = 1;
  d0.branches[0] = kTable.designs[0].branches[2];
  d0.out_min = -1e30f;
  d0.out_max = 1e30f;
  rt::Design<rt::Float32> d1 = d0;
  d1.branches[0] = kTable.designs[1].branches[2];
  rt::Controller<rt::Float32> der0(d0);
  rt::Controller<rt::Float32> der1(d1);
  const fw::Design<rt::Controller<rt::Float32>> designs[2] = {{&law0, &der0}, {&law1, &der1}};

  FuzzHal hal;
  fw::ControlApp<rt::Controller<rt::Float32>> app(hal, cfg, designs, 2);
  std::uint64_t t_us = 0;
  std::uint64_t steps = 0;
  // A counter byte with bit 7 set means "the next counter in sequence", so that random inputs
  // also produce long runs of valid frames and reach RUN; otherwise the byte is the counter.
  std::uint8_t next_meas = 0;
  std::uint8_t next_sp = 0;
  auto counter = [](std::uint8_t b, std::uint8_t& next) {
    const std::uint8_t c = (b & 0x80u) ? next : b;
    next = static_cast<std::uint8_t>(c + 1u);
    return c;
  };

  auto check = [&] {
    const fw::AppStatus& st = app.status();
    const float u = st.field_cmd_pu;
    FOPID_FUZZ_CHECK(u == u && u - u == 0.0f);
    const auto s = static_cast<std::uint8_t>(st.state);
    FOPID_FUZZ_CHECK(s <= 3);
    if (config_valid) {
      FOPID_FUZZ_CHECK(u >= cfg.field_min_pu && u <= cfg.field_max_pu);
    } else {
      FOPID_FUZZ_CHECK(st.state == fw::State::fault && (st.fault_flags & fw::fault::invalid_config) != 0);
      FOPID_FUZZ_CHECK(u == 0.0f);
    }
    if (st.state == fw::State::fault) FOPID_FUZZ_CHECK(st.fault_flags != 0);
    if (hal.have_cmd) {
      can::avr::FieldCommand c{};
      FOPID_FUZZ_CHECK(can::avr::decode(hal.last_cmd, c) == can::avr::DecodeStatus::ok);
      FOPID_FUZZ_CHECK(c.state == s);
      const float d = c.field_voltage_pu - u;
      FOPID_FUZZ_CHECK(d <= 0.0006f && d >= -0.0006f);
    }
  };
  auto step = [&](std::uint64_t gap_periods) {
    t_us += gap_periods * cfg.period_us;
    app.step(t_us);
    ++steps;
    hal.have_cmd = hal.tx_ok && hal.have_cmd;
    check();
  };

  step(1);
  while (in.more() && steps < 4000) {
    const std::uint8_t op = in.u8();
    const bool fix = (op & 0x80u) != 0;
    can::Frame f{};
    switch (op & 7u) {
      case 0: {
        const std::uint16_t raw = in.u16();
        f = can::avr::encode(can::avr::Measurement{}, 0);
        f.data[2] = in.u8();  // 24-bit voltage: the fuzzer's u16 is the upper part (the range matters)
        f.data[3] = static_cast<std::uint8_t>(raw & 0xFFu);
        f.data[4] = static_cast<std::uint8_t>(raw >> 8);
        const std::uint8_t ctr = counter(in.u8(), next_meas);
        if (fix) can::e2e_protect(f, can::avr::kMeasurement, ctr);
        hal.push(f);
        if (op & 0x40u) step(1);
      } break;
      case 1: {
        const std::uint16_t raw = in.u16();
        const std::uint8_t b = in.u8();
        f = can::avr::encode(can::avr::SetPoint{}, 0);
        f.data[1] = static_cast<std::uint8_t>(b & 0xF0u);
        f.data[2] = 0;
        f.data[3] = static_cast<std::uint8_t>(raw & 0xFFu);
        f.data[4] = static_cast<std::uint8_t>(raw >> 8);
        if (fix) can::e2e_protect(f, can::avr::kSetPoint, counter(b, next_sp));
        hal.push(f);
      } break;
      case 2: {
        f = can::avr::encode(can::avr::DesignSelect{}, 0);
        f.data[2] = in.u8();
        if (fix) can::e2e_protect(f, can::avr::kDesignSelect, in.u8());
        hal.push(f);
      } break;
      case 3: {
        const std::uint16_t id = in.u16();
        f.id = id & 0x7FFu;
        f.extended = (id & 0x8000u) != 0;
        f.error = (id & 0x4000u) != 0;
        f.dlc = static_cast<std::uint8_t>(in.u8() % 9u);
        for (auto& b : f.data) b = in.u8();
        hal.push(f);
      } break;
      case 4: step(1); break;
      case 5: step(1u + (in.u8() & 3u)); break;
      case 6: hal.advance_us = in.u8() * 4u; break;
      case 7: hal.tx_ok = !hal.tx_ok; break;
    }
  }
  FOPID_FUZZ_CHECK(hal.kicks == steps);
  return 0;
}
