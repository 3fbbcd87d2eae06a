#include "host/design/evaluate.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <string>
#include <utility>

#include "host/design/argument_principle.hpp"
#include "host/design/closed_loop.hpp"
#include "host/design/input_error.hpp"
#include "host/design/poles.hpp"

namespace fopid::design {

namespace {

using cd = std::complex<double>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct LoopPair {
  cd chosen;
  cd loop_sensor;
};

inline LoopPair loops_at(const ControllerModel& c, const AvrPlantParams& plant, LoopKind kind,
                         double w) {
  const PlantResponse p = plant_response(plant, w);
  const cd l = c.response(w) * p.forward;
  const cd ls = l * p.sensor;
  if (kind == LoopKind::sensor) return {ls, ls};
  // l / (1 + l (S - 1)) written out: std::complex division is the slow NaN-safe library call
  const cd den = 1.0 + l * (p.sensor - 1.0);
  return {l * std::conj(den) / std::norm(den), ls};
}

}  // namespace

const char* to_string(LoopKind loop) { return loop == LoopKind::effective ? "effective" : "sensor"; }

LoopKind loop_from_string(const std::string& name) {
  if (name == "effective") return LoopKind::effective;
  if (name == "sensor") return LoopKind::sensor;
  throw InputError(fmt::format("unknown loop '{}' (effective, sensor)", name));
}

cd loop_response(const ControllerModel& c, const AvrPlantParams& plant, LoopKind loop, double w) {
  return loops_at(c, plant, loop, w).chosen;
}

EvalReport margins_report(const LoopMargins& m, const SensitivityPeak& sp) {
  return EvalReport{.wgc_rad_s = m.wgc_rad_s,
                    .pm_deg = m.pm_deg,
                    .wpc_rad_s = m.wpc_rad_s,
                    .gm_db = m.gm_db,
                    .min_pm_deg = m.min_pm_deg,
                    .ms = sp.ms,
                    .ms_w_rad_s = sp.w_rad_s,
                    .stability_checked = false,
                    .closed_loop_stable = false,
                    .rhp_pole_count = 0,
                    .slowest_pole_re = kNaN,
                    .slowest_pole_im = kNaN,
                    .stability_method = "",
                    .gain_crossovers = m.gain_crossovers,
                    .phase_crossovers = m.phase_crossovers,
                    .step = std::nullopt};
}

EvalReport not_evaluable_report(std::string reason) {
  EvalReport r = margins_report(LoopMargins{.gain_crossovers = {}, .phase_crossovers = {}, .wgc_rad_s = kNaN,
                                            .pm_deg = kNaN, .wpc_rad_s = kNaN, .gm_db = kNaN, .min_pm_deg = kNaN},
                                SensitivityPeak{.ms = kNaN, .w_rad_s = kNaN});
  r.stability_checked = true;
  r.closed_loop_stable = false;
  r.not_evaluable = std::move(reason);
  return r;
}

EvalReport evaluate(const FopidGains& gains, const AvrPlantParams& plant, const EvalOptions& o) {
  EvalReport r = evaluate(build_controller(gains, o.approx), plant, o);
  // Exact fractional operators have no finite state space to step; the Oustaloup model of the same
  // order and band stands in for them, and the report says so.
  if (o.step && !r.step && r.closed_loop_stable && r.not_evaluable.empty() && o.approx.method == Approx::exact) {
    ApproxOptions ou = o.approx;
    ou.method = Approx::oustaloup;
    validate(ou);
    const ClosedLoopModel cl = closed_loop_model(build_controller(gains, ou), plant);
    if (cl.a.allFinite() && poles_of(cl.a).stable) {
      r.step = closed_loop_step(cl, o.step_options);
      r.step_model = describe(ou);
    }
  }
  return r;
}

EvalReport evaluate(const ControllerModel& c, const AvrPlantParams& plant, const EvalOptions& o) {
  validate(plant);
  if (!(o.grid.w_min_rad_s > 0.0) || !(o.grid.w_max_rad_s > o.grid.w_min_rad_s) ||
      o.grid.points_per_decade < 2) {
    throw InputError("analysis grid needs 0 < w_min < w_max and >= 2 points per decade");
  }
  // Log grid by repeated multiplication: cheaper than one pow per point, and the accumulated
  // rounding (~1e-14 relative) is far below the 1e-10 refinement tolerance.
  const double decades = std::log10(o.grid.w_max_rad_s / o.grid.w_min_rad_s);
  const std::size_t n =
      static_cast<std::size_t>(std::ceil(decades * o.grid.points_per_decade)) + 1;
  const double ratio = std::pow(o.grid.w_max_rad_s / o.grid.w_min_rad_s, 1.0 / double(n - 1));
  std::vector<double> w(n);
  std::vector<cd> chosen(n), ls(n);
  double wi = o.grid.w_min_rad_s;
  for (std::size_t i = 0; i < n; ++i) {
    w[i] = wi;
    const LoopPair lp = loops_at(c, plant, o.loop, wi);
    chosen[i] = lp.chosen;
    ls[i] = lp.loop_sensor;
    wi *= ratio;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(chosen[i].real()) || !std::isfinite(chosen[i].imag()) || !std::isfinite(ls[i].real()) ||
        !std::isfinite(ls[i].imag())) {
      return not_evaluable_report(fmt::format("the loop response is not finite at w = {:g} rad/s (a gain too large "
                                              "for double precision?)",
                                              w[i]));
    }
  }
  const LoopKind kind = o.loop;
  const FrequencyResponse chosen_fn = [&](double x) { return loops_at(c, plant, kind, x).chosen; };
  const FrequencyResponse sensor_fn = [&](double x) {
    return loops_at(c, plant, LoopKind::sensor, x).chosen;
  };

  const LoopMargins m = loop_margins(chosen_fn, w, chosen);
  const SensitivityPeak sp = sensitivity_peak(sensor_fn, w, ls);

  EvalReport r = margins_report(m, sp);
  if (!o.stability && !o.step) return r;

  r.stability_checked = true;
  if (o.stability_method == StabilityMethod::eigenvalues && !c.rational()) {
    throw InputError("approx", "eigenvalue stability test needs a rational controller (not `approx` exact "
                              "with fractional exponents)");
  }
  const bool use_eigen = c.rational() && (o.stability_method != StabilityMethod::argument_principle ||
                                          o.step);
  if (use_eigen) {
    const ClosedLoopModel cl = closed_loop_model(c, plant);
    if (!cl.a.allFinite()) return not_evaluable_report("the closed-loop state matrix is not finite");
    const PoleSummary ps = poles_of(cl.a);
    r.stability_method = "eigenvalues";
    r.closed_loop_stable = ps.stable;
    r.rhp_pole_count = ps.rhp_count;
    r.slowest_pole_re = ps.slowest.real();
    r.slowest_pole_im = std::fabs(ps.slowest.imag());
    if (o.step && ps.stable) r.step = closed_loop_step(cl, o.step_options);
  } else {
    const LoopAtS at_s = [&](cd s) {
      const PlantResponse p = plant_at(plant, s);
      return c.at(s) * p.forward * p.sensor;
    };
    const WindingResult wr = rhp_zeros_of_one_plus(at_s, sensor_fn, w, ls);
    if (!wr.finite) return not_evaluable_report("1 + L(s) is not finite on the stability contour");
    r.stability_method = "argument-principle";
    r.rhp_pole_count = wr.rhp_zero_count;
    r.closed_loop_stable = wr.resolved && wr.rhp_zero_count == 0;
  }
  return r;
}

}  // namespace fopid::design
