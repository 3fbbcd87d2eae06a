#include "hil/runner/run_report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "common/can/avr_enums.hpp"

namespace fopid::hil {

const char* state_name(int state) {
  const char* name = state >= 0 && state < 256 ? can::avr::state_name(static_cast<std::uint8_t>(state)) : nullptr;
  return name != nullptr ? name : "NONE";
}

int state_from_name(const std::string& name) {
  for (std::uint8_t i = 0; i < can::avr::kCtrlStateCount; ++i) {
    if (name == can::avr::state_name(i)) return i;
  }
  return -1;
}

std::vector<std::string> fault_flag_names(int flags) {
  std::vector<std::string> out;
  for (std::uint8_t b = 0; b < can::avr::fault::kBitCount; ++b) {
    if ((flags >> b) & 1) out.emplace_back(can::avr::fault_flag_name(b));
  }
  return out;
}

int fault_flag_from_name(const std::string& name) {
  for (std::uint8_t b = 0; b < can::avr::fault::kBitCount; ++b) {
    if (name == can::avr::fault_flag_name(b)) return 1 << b;
  }
  return 0;
}

ScenarioMetrics compute_metrics(const Scenario& s, const PlantRunResult& r) {
  ScenarioMetrics m;
  {
    std::vector<double> u;
    u.reserve(r.trace.size());
    for (const auto& row : r.trace) u.push_back(row.field_cmd_pu);
    m.command = hosted::command_activity(u, s.ts_s, s.field_limits.min_pu, s.field_limits.max_pu);
  }
  const double t_step = s.setpoint.first_change_s();
  if (t_step < 0.0 || r.trace.empty()) return m;
  // The window ends at the next set-point change or at the end of the run.
  double t_end = r.trace.back().t_s;
  bool after = false;
  for (const auto& [t, v] : s.setpoint.points()) {
    if (after && t > t_step) {
      t_end = std::min(t_end, t - 0.5 * s.ts_s);
      break;
    }
    if (t == t_step) after = true;
  }
  std::vector<double> t, ref, y;
  t.reserve(r.trace.size());
  for (const auto& row : r.trace) {
    t.push_back(row.t_s);
    ref.push_back(row.setpoint_pu);
    y.push_back(row.terminal_voltage_pu);
  }
  m.has_step = true;
  m.step = hosted::step_metrics(t, ref, y, hosted::StepWindow{.step_time_s = t_step, .end_s = t_end});
  return m;
}

std::vector<AssertionResult> evaluate_assertions(const Scenario& s, const PlantRunResult& r, const ScenarioMetrics& m) {
  std::vector<AssertionResult> out;
  const AssertionSpec& a = s.assertions;
  const auto& c = r.ctrl;

  out.push_back({"run_completed", r.ok, r.ok ? "" : r.error});
  {
    const auto [lo, hi] = a.field_cmd_within_pu.value_or(std::pair{s.field_limits.min_pu, s.field_limits.max_pu});
    const bool ok = c.any_command && c.cmd_min_pu >= lo && c.cmd_max_pu <= hi;
    out.push_back({"field_cmd_within_limits", ok,
                   c.any_command ? fmt::format("commands in [{:.6g}, {:.6g}], limits [{:.6g}, {:.6g}]", c.cmd_min_pu,
                                               c.cmd_max_pu, lo, hi)
                                 : "no valid field command received"});
  }
  // Verdicts in the order of the keys' names, as the file's object lists them.
  const auto counters = [&](const std::vector<CounterBound>& bounds, bool is_min) {
    const std::string key = is_min ? "controller_counters_min" : "controller_counters_max";
    for (const auto& b : bounds) {
      const std::uint64_t v = b.counter == "bad_frames"      ? c.bad_frames
                              : b.counter == "stale_frames"  ? c.stale_frames
                              : b.counter == "missed_frames" ? c.missed_frames
                              : b.counter == "overruns"      ? c.overruns
                              : b.counter == "error_frames"  ? c.error_frames
                              : b.counter == "timeouts"      ? c.timeouts
                                                             : c.rx_dropped;
      out.push_back({key + "." + b.counter, is_min ? v >= b.bound : v <= b.bound,
                     fmt::format("{} = {}, {} {}", b.counter, v, is_min ? "min" : "max", b.bound)});
    }
  };
  const auto flag_bits = [](const std::vector<std::string>& names) {
    int bits = 0;
    for (const auto& n : names) bits |= fault_flag_from_name(n);
    return bits;
  };
  counters(a.counters_max, false);
  counters(a.counters_min, true);
  for (const auto& e : a.enter) {
    const int want = state_from_name(e.state);
    double at = -1.0;
    for (const auto& ch : c.changes) {
      if (ch.state == want && ch.t_s >= e.from_s && ch.t_s <= e.to_s) {
        at = ch.t_s;
        break;
      }
    }
    bool ok = at >= 0.0;
    std::string detail = ok ? fmt::format("entered {} at t = {:.4f} s", e.state, at)
                            : fmt::format("no entry into {} within [{}, {}] s", e.state, e.from_s, e.to_s);
    for (const auto& fl : e.flags) {
      if ((c.fault_flags_seen & fault_flag_from_name(fl)) == 0) {
        ok = false;
        detail += fmt::format("; fault flag '{}' not reported", fl);
      }
    }
    out.push_back({"enter." + e.state, ok, detail});
  }
  if (a.fault_flags_never) {
    out.push_back({"fault_flags_never", (c.fault_flags_seen & flag_bits(*a.fault_flags_never)) == 0,
                   fmt::format("seen {}", nlohmann::json(fault_flag_names(c.fault_flags_seen)).dump())});
  }
  if (a.fault_flags_seen) {
    const int want = flag_bits(*a.fault_flags_seen);
    out.push_back({"fault_flags_seen", (c.fault_flags_seen & want) == want,
                   fmt::format("seen {}", nlohmann::json(fault_flag_names(c.fault_flags_seen)).dump())});
  }
  if (a.final_terminal_voltage_pu) {
    const double v = r.trace.empty() ? std::nan("") : r.trace.back().terminal_voltage_pu;
    const auto [target, tol] = *a.final_terminal_voltage_pu;
    out.push_back({"final_terminal_voltage_pu", std::abs(v - target) <= tol,
                   fmt::format("{:.6g}, expected {} +- {}", v, target, tol)});
  }
  for (const auto& b : a.metrics) {
    const std::string name = "metrics." + b.metric;
    const bool of_command = b.metric == "command_rms_pu" || b.metric == "saturation_time_s";
    if (!m.has_step && !of_command) {
      out.push_back({name, false, "the set-point never changes: no step metrics"});
      continue;
    }
    const double v = b.metric == "command_rms_pu"    ? m.command.rms_about_mean_pu
                     : b.metric == "saturation_time_s" ? m.command.at_limits_s
                     : b.metric == "overshoot_pct"     ? m.step.overshoot_pct
                     : b.metric == "rise_time_s"     ? m.step.rise_time_s
                     : b.metric == "settling_time_s" ? m.step.settling_time_s
                     : b.metric == "iae"             ? m.step.iae
                     : b.metric == "itse"            ? m.step.itse
                                                     : m.step.steady_state_error;
    // A metric the run does not determine (NaN) never satisfies a bound.
    const bool ok = !std::isnan(v) && (!b.min || v >= *b.min) && (!b.max || v <= *b.max) &&
                    (!b.abs_max || std::abs(v) <= *b.abs_max);
    out.push_back({name, ok, fmt::format("{} = {:.6g}, bounds {}", b.metric, v, b.as_written)});
  }
  for (const auto& st : a.never) {
    const int want = state_from_name(st);
    bool seen = false;
    for (const auto& ch : c.changes) seen = seen || ch.state == want;
    out.push_back({"never." + st, !seen, seen ? "state was entered" : "state never entered"});
  }
  if (a.replies_missing_max) {
    out.push_back({"replies_missing_max", c.replies_missing <= *a.replies_missing_max,
                   fmt::format("{} missing", c.replies_missing)});
  }
  for (const auto& e : a.state_at) {
    int state = -1;
    for (const auto& ch : c.changes) {
      if (ch.t_s <= e.t_s) state = ch.state;
    }
    out.push_back({fmt::format("state_at.{}", e.t_s), state == state_from_name(e.state) && state >= 0,
                   fmt::format("state at t = {} s is {}, expected {}", e.t_s, state_name(state), e.state)});
  }
  return out;
}

std::string trace_csv(const PlantRunResult& r) {
  std::string out =
      "t_s,setpoint_pu,terminal_voltage_pu,measured_pu,field_cmd_pu,applied_field_pu,field_voltage_pu,load_pu,"
      "ctrl_state,fault_flags,meas_faulted\n";
  for (const auto& row : r.trace) {
    out += fmt::format("{:.6f},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{},{},{}\n", row.t_s,
                       row.setpoint_pu, row.terminal_voltage_pu, row.measured_pu, row.field_cmd_pu,
                       row.applied_field_pu, row.field_voltage_pu, row.load_pu, state_name(row.ctrl_state),
                       row.fault_flags, row.meas_faulted ? 1 : 0);
  }
  return out;
}

std::string frames_log(const PlantRunResult& r) {
  std::string out;
  for (const auto& f : r.frames) {
    out += format_candump_line(f.time_us, f.iface, f.frame);
    out += '\n';
  }
  return out;
}

}  // namespace fopid::hil
