#include "hil/runner/reference_sim.hpp"

#include <algorithm>
#include <cstdlib>

#include "common/can/avr_codec.hpp"
#include "common/can/avr_messages.hpp"
#include "common/runtime/controller.hpp"
#include "hil/plant/avr_plant_sim.hpp"
#include "hil/plant/measurement_noise.hpp"

namespace fopid::hil {

namespace {

namespace avr = can::avr;

float quantise_measurement(double v) {
  avr::Measurement m{};
  const can::Frame f = avr::encode(avr::Measurement{static_cast<float>(v)}, 0);
  avr::decode(f, m);
  return m.terminal_voltage_pu;
}

double quantise_command(float u) {
  avr::FieldCommand c{};
  const can::Frame f = avr::encode(avr::FieldCommand{u, 2}, 0);
  avr::decode(f, c);
  return static_cast<double>(c.field_voltage_pu);
}

}  // namespace

bool reference_simulation(const Scenario& s, const CoeffFile& coeffs, std::vector<TraceRow>& out, std::string& error) {
  if (!s.faults.empty()) {
    error = "the reference simulation covers fault-free scenarios only";
    return false;
  }
  if (s.realtime) {
    error = "the reference simulation reproduces lockstep runs only";
    return false;
  }
  float rate = 0.5f;  // fopid-ctrl's default --setpoint-rate
  std::size_t design = 0;
  bool on_measurement = false;
  bool have_min = false, have_max = false;
  float fmin = 0.0f, fmax = 0.0f;
  for (std::size_t i = 0; i < s.controller_args.size(); ++i) {
    const std::string& a = s.controller_args[i];
    const bool has_value = i + 1 < s.controller_args.size();
    if (a == "--setpoint-rate" && has_value) {
      rate = std::strtof(s.controller_args[++i].c_str(), nullptr);
    } else if (a == "--field-min" && has_value) {
      fmin = std::strtof(s.controller_args[++i].c_str(), nullptr);
      have_min = true;
    } else if (a == "--field-max" && has_value) {
      fmax = std::strtof(s.controller_args[++i].c_str(), nullptr);
      have_max = true;
    } else if (a == "--design" && has_value) {
      design = static_cast<std::size_t>(std::strtoul(s.controller_args[++i].c_str(), nullptr, 10));
    } else if (a == "--derivative" && has_value) {
      const std::string& where = s.controller_args[++i];
      if (where != "error" && where != "measurement") {
        error = "--derivative must be error or measurement, got '" + where + "'";
        return false;
      }
      on_measurement = where == "measurement";
    } else if (a == "--enable" || a == "--quiet") {
      // no effect on a run that starts enabled from rest
    } else if (a.rfind("--", 0) == 0 && has_value && s.controller_args[i + 1].rfind("--", 0) != 0) {
      ++i;  // options that only matter under faults (timeouts, recovery, safe action)
    }
  }
  if (design >= coeffs.f32.size()) {
    error = "--design " + std::to_string(design) + " is not in the coefficient file";
    return false;
  }
  const auto& d = coeffs.f32[design];
  const auto& vf = avr::kFieldCommandSignals[3];
  const float lo = have_min ? fmin : std::max(vf.min, d.out_min);
  const float hi = have_max ? fmax : std::min(vf.max, d.out_max);
  // As the application computes its period: whole microseconds, times 1e-6f in float.
  const auto period_us = static_cast<std::uint32_t>(coeffs.ts_s * 1e6 + 0.5);
  const float ts = static_cast<float>(period_us) * 1e-6f;

  AvrPlantSim plant(s.plant, s.loop_gain_multiplier, s.ts_s / s.substeps, s.field_limits);
  MeasurementNoise noise(s.noise_std_pu, s.noise_seed);
  // Derivative on the measurement as fopid-ctrl builds it: the law without its derivative branch,
  // and the derivative branch alone (limits that never bind) on the measurement's change.
  runtime::Design<runtime::Float32> pi_only = d, d_only{};
  pi_only.n_branches = 0;
  d_only.n_branches = 1;
  d_only.out_min = -1e30f;
  d_only.out_max = 1e30f;
  d_only.branches[0].kind = runtime::BranchKind::proportional;  // zero gain unless a derivative exists
  d_only.branches[0].gain = 0.0f;
  for (std::size_t b = 0; b < d.n_branches; ++b) {
    if (d.branches[b].kind == runtime::BranchKind::derivative) {
      d_only.branches[0] = d.branches[b];
    } else {
      pi_only.branches[pi_only.n_branches++] = d.branches[b];
    }
  }
  for (std::size_t b = pi_only.n_branches; b < runtime::kMaxBranches; ++b) pi_only.branches[b] = {};
  runtime::Controller<runtime::Float32> law(on_measurement ? pi_only : d);
  runtime::Controller<runtime::Float32> deriv(d_only);
  law.start(0.0f, 0.0f);  // RUN entered from rest: command 0, set-point = measurement = 0
  float meas_at_start = 0.0f;
  bool first = true;
  float sp = 0.0f;
  double cmd = 0.0, prev_cmd = 0.0;
  out.clear();
  const std::int64_t n = s.periods();
  for (std::int64_t k = 0; k < n; ++k) {
    for (const auto& c : s.changes) {
      if (c.at_k == k) plant.set_params(c.params, c.loop_gain_multiplier);
    }
    const double t = static_cast<double>(k) * s.ts_s;
    const double measured = plant.sensor_output_pu() + noise.next_pu();
    const float meas_q = quantise_measurement(measured);
    const float target = quantise_measurement(s.setpoint.at(t));  // same 2^-22 pu scaling on the wire
    const float max_step = rate * ts;
    sp += std::clamp(target - sp, -max_step, max_step);
    if (first) meas_at_start = meas_q;  // the app enters RUN on the first measurement
    first = false;
    float u_law = law.step(sp - meas_q);
    if (on_measurement) u_law -= deriv.step(meas_q - meas_at_start);
    const float u = std::clamp(u_law, lo, hi);
    cmd = quantise_command(u);
    const double applied = s.delay_samples == 0 ? cmd : prev_cmd;
    prev_cmd = cmd;
    TraceRow row;
    row.t_s = t;
    row.setpoint_pu = s.setpoint.at(t);
    row.terminal_voltage_pu = plant.terminal_voltage_pu();
    row.measured_pu = measured;
    row.field_cmd_pu = cmd;
    row.applied_field_pu = std::clamp(applied, s.field_limits.min_pu, s.field_limits.max_pu);
    row.field_voltage_pu = plant.field_voltage_pu();
    row.load_pu = s.load.at(t);
    row.ctrl_state = 2;
    out.push_back(row);
    const double h = s.ts_s / s.substeps;
    for (int j = 0; j < s.substeps; ++j) plant.step(applied, s.load.at(t + j * h));
  }
  return true;
}

}  // namespace fopid::hil
