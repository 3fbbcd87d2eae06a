#include "host/cli/discrete_options.hpp"

#include <fmt/format.h>

#include <cmath>

#include "host/cli/output_format.hpp"
#include "host/cli/usage_error.hpp"
#include "host/design/input_error.hpp"
#include "host/design/report_json.hpp"

namespace fopid::cli {

std::string discrete_text(const realize::DiscreteEvaluation& ev, const realize::DiscreteOptions& o) {
  const auto& r = ev.report;
  std::string s;
  s += fmt::format("deployed: {} at Ts = {} s, {} discretisation, {} sample(s) of computation delay, ZOH\n",
                   realize::to_string(o.realization), o.ts_s, realize::to_string(o.method), o.delay_samples);
  s += fmt::format("sampled loop: gain crossover {} rad/s  phase margin {} deg  phase crossover {} rad/s  gain margin {} dB\n",
                   format_number(r.wgc_rad_s), format_number(r.pm_deg),
                   std::isnan(r.wpc_rad_s) ? std::string("none") : format_number(r.wpc_rad_s),
                   format_number(r.gm_db));
  s += fmt::format("sensitivity peak Ms of L S: {:.6g} at {:.6g} rad/s\n", r.ms, r.ms_w_rad_s);
  if (r.stability_checked) {
    s += fmt::format("closed loop: {} (eigenvalues of the discrete closed loop, spectral radius {:.9f}, "
                     "slowest equivalent pole {:.6g} rad/s)\n",
                     r.closed_loop_stable ? "stable" : "UNSTABLE", ev.spectral_radius, r.slowest_pole_re);
  }
  if (r.step) {
    s += fmt::format("step: overshoot {:.4g} %  rise time {:.4g} s  settling (2 %) {:.4g} s  final value {:.6g} "
                     "(horizon {:.4g} s)\n",
                     r.step->overshoot_pct, r.step->rise_time_s, r.step->settling_time_s, r.step->final_value,
                     r.step->horizon_s);
  }
  s += fmt::format("measurement-noise gain: max |C| above the gain crossover {:.4g} pu/pu at {:.4g} rad/s "
                   "(a 1e-4 pu measurement step moves the command by {:.3g} pu)\n",
                   ev.noise_gain.max_gain, ev.noise_gain.at_rad_s, 1e-4 * ev.noise_gain.max_gain);
  const auto& a = ev.accuracy;
  s += fmt::format("realised vs float64 discrete on [wb, pi/(2 Ts)]: {:.3g} dB {:.3g} deg\n",
                   a.realised_vs_float64.max_db, a.realised_vs_float64.max_deg);
  s += fmt::format("float64 discrete vs continuous (with roll-off) for w <= 0.01 pi/Ts: {:.3g} dB {:.3g} deg\n",
                   a.float64_vs_continuous_low.max_db, a.float64_vs_continuous_low.max_deg);
  for (const auto& d : a.float64_vs_continuous_per_decade) {
    s += fmt::format("  [{:.4g}, {:.4g}] rad/s: {:.3g} dB {:.3g} deg\n", d.w_from_rad_s, d.w_to_rad_s, d.max_db,
                     d.max_deg);
  }
  s += fmt::format("roll-off vs the ideal model for w <= 0.01 pi/Ts: {:.3g} dB {:.3g} deg\n",
                   a.rolloff_vs_ideal_low.max_db, a.rolloff_vs_ideal_low.max_deg);
  return s;
}

nlohmann::json discrete_json(const realize::DiscreteEvaluation& ev, const realize::DiscreteOptions& o) {
  const auto dev = [](const realize::Deviation& d) {
    return nlohmann::json{{"w_from_rad_s", d.w_from_rad_s}, {"w_to_rad_s", d.w_to_rad_s},
                          {"max_db", d.max_db}, {"max_deg", d.max_deg}};
  };
  nlohmann::json j;
  j["ts_s"] = o.ts_s;
  j["realization"] = realize::to_string(o.realization);
  j["method"] = realize::to_string(o.method);
  j["prewarp_rad_s"] = o.prewarp_rad_s;
  j["delay_samples"] = o.delay_samples;
  for (const auto& b : ev.continuous.branches) {
    if (b.s_power == 1) j["rolloff_rad_s"] = b.rolloff_rad_s;
  }
  const auto& r = ev.report;
  j["sampled"] = {{"wgc_rad_s", r.wgc_rad_s}, {"pm_deg", r.pm_deg},   {"wpc_rad_s", r.wpc_rad_s},
                  {"gm_db", r.gm_db},         {"ms", r.ms},           {"closed_loop_stable", r.closed_loop_stable},
                  {"spectral_radius", ev.spectral_radius}};
  j["noise_gain"] = {{"max_gain", ev.noise_gain.max_gain},
                     {"at_rad_s", ev.noise_gain.at_rad_s},
                     {"convention", "max |C(e^{jwTs})| for w from the sampled gain crossover to pi/Ts, "
                                    "command pu per measurement pu"}};
  nlohmann::json per = nlohmann::json::array();
  for (const auto& d : ev.accuracy.float64_vs_continuous_per_decade) per.push_back(dev(d));
  j["accuracy"] = {{"realised_vs_float64", dev(ev.accuracy.realised_vs_float64)},
                   {"float64_vs_continuous_low", dev(ev.accuracy.float64_vs_continuous_low)},
                   {"float64_vs_continuous_per_decade", per},
                   {"rolloff_vs_ideal_low", dev(ev.accuracy.rolloff_vs_ideal_low)}};
  return j;
}

std::string discrete_report(const design::FopidGains& g, const design::AvrPlantParams& plant,
                            const design::EvalOptions& options, const realize::DiscreteOptions& o, bool json) {
  const realize::DiscreteEvaluation ev = realize::evaluate_discrete(g, plant, options, o);
  if (json) {
    nlohmann::json j = design::report_to_json(ev.report, options.step);
    j["gains"] = {{"kp", g.kp}, {"ki", g.ki}, {"kd", g.kd}, {"lambda", g.lambda}, {"mu", g.mu}};
    j["approximation"] = "discrete";
    j["approximation_convention"] = design::describe(options.approx);
    j["loop"] = design::to_string(options.loop);
    j["discrete"] = discrete_json(ev, o);
    return j.dump(2) + "\n";
  }
  std::string s = fmt::format("controller: Kp = {}  Ki = {}  Kd = {}  lambda = {}  mu = {}\n", g.kp, g.ki, g.kd,
                              g.lambda, g.mu);
  s += fmt::format("operators: {}\n", design::describe(options.approx));
  s += fmt::format("loop: {}\n", design::to_string(options.loop));
  return s + discrete_text(ev, o);
}

}  // namespace fopid::cli
