#include "host/design/report_json.hpp"

#include <cmath>
#include <limits>

namespace fopid::design {

NamedScalars report_scalars(const EvalReport& r, bool with_step) {
  NamedScalars s{
      {"wgc_rad_s", r.wgc_rad_s},
      {"pm_deg", r.pm_deg},
      {"wpc_rad_s", r.wpc_rad_s},
      {"gm_db", r.gm_db},
      {"min_pm_deg", r.min_pm_deg},
      {"ms", r.ms},
      {"ms_w_rad_s", r.ms_w_rad_s},
      {"closed_loop_stable", r.closed_loop_stable},
      {"rhp_pole_count", r.rhp_pole_count},
      {"slowest_pole", r.slowest_pole_re},
      {"slowest_pole_imag", r.slowest_pole_im},
      {"stability_method", r.stability_method},
      {"n_gain_crossovers", static_cast<int>(r.gain_crossovers.size())},
      {"n_phase_crossovers", static_cast<int>(r.phase_crossovers.size())},
  };
  if (with_step) {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    const StepMetrics m = r.step.value_or(StepMetrics{kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN,
                                                      kNaN, kNaN, kNaN});
    s.emplace_back("overshoot_pct", m.overshoot_pct);
    s.emplace_back("peak_value", m.peak_value);
    s.emplace_back("peak_time_s", m.peak_time_s);
    s.emplace_back("rise_time_s", m.rise_time_s);
    s.emplace_back("settling_time_s", m.settling_time_s);
    s.emplace_back("final_value", m.final_value);
    s.emplace_back("steady_state_error", m.steady_state_error);
    s.emplace_back("iae", m.iae);
    s.emplace_back("itse", m.itse);
    s.emplace_back("step_horizon_s", m.horizon_s);
  }
  return s;
}

nlohmann::json scalar_to_json(const ScalarValue& v) {
  return std::visit(
      [](const auto& x) -> nlohmann::json {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, double>) {
          if (!std::isfinite(x)) return nullptr;
          return x;
        } else {
          return x;
        }
      },
      v);
}

nlohmann::json report_to_json(const EvalReport& r, bool with_step) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : report_scalars(r, with_step)) j[k] = scalar_to_json(v);
  j["gain_crossovers"] = nlohmann::json::array();
  for (const auto& c : r.gain_crossovers) {
    j["gain_crossovers"].push_back({{"w_rad_s", c.w_rad_s}, {"pm_deg", c.pm_deg}});
  }
  j["phase_crossovers"] = nlohmann::json::array();
  for (const auto& c : r.phase_crossovers) {
    nlohmann::json pc = {{"w_rad_s", c.w_rad_s}, {"gm_db", scalar_to_json(c.gm_db)}};
    j["phase_crossovers"].push_back(pc);
  }
  if (with_step && !r.step) {
    j["step_error"] = r.closed_loop_stable ? "no step response: the Oustaloup stand-in of the loop is unstable"
                                           : "no step response: the closed loop is unstable";
  }
  if (with_step && r.step && !r.step_model.empty()) j["step_model"] = r.step_model;
  return j;
}

}  // namespace fopid::design
