#include "host/realize/discrete_options.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "host/design/input_error.hpp"

namespace fopid::realize {

void validate_sample_time(double ts_s) {
  if (!std::isfinite(ts_s) || !(ts_s > 0.0)) {
    throw design::InputError("ts_s", fmt::format("`ts_s` must be a positive sample time in seconds, got {}", ts_s));
  }
  if (ts_s < kMinSampleTime_s) {
    throw design::InputError("ts_s", fmt::format("`ts_s` {:g} s is below {:g} s: no controller runs a loop that fast, "
                                                 "and the discretisation loses its digits there",
                                                 ts_s, kMinSampleTime_s));
  }
}

DiscreteOptions discrete_options_from(const hosted::DeploymentProfile& p) {
  DiscreteOptions o;
  o.ts_s = p.ts_s;
  o.realization = parse_realization(p.realization);
  o.method = p.method == "matched" ? Method::matched : Method::tustin;
  o.prewarp_rad_s = p.prewarp_rad_s;
  o.rolloff_rad_s = p.rolloff_rad_s;
  o.delay_samples = p.delay_samples;
  o.scaling = {p.error_full_scale_pu, p.command_full_scale_pu};
  o.limits = {p.limit_min_pu, p.limit_max_pu};
  validate(o);
  return o;
}

void validate(const DiscreteOptions& d) {
  using design::InputError;
  validate_sample_time(d.ts_s);
  if (!(d.prewarp_rad_s >= 0.0)) throw InputError("prewarp_rad_s", "`prewarp_rad_s` must be >= 0");
  if (!(d.rolloff_rad_s >= 0.0)) throw InputError("rolloff_rad_s", "`rolloff_rad_s` must be >= 0");
  if (d.delay_samples < 0 || d.delay_samples > kMaxDelaySamples) {
    throw InputError("delay_samples", fmt::format("`delay_samples` must be in [0, {}] samples", kMaxDelaySamples));
  }
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(d.scaling.error_full_scale) || !positive(d.scaling.command_full_scale)) {
    throw InputError(positive(d.scaling.error_full_scale) ? "scaling.command_full_scale" : "scaling.error_full_scale",
                     "`scaling.error_full_scale` and `scaling.command_full_scale` must be > 0");
  }
  if (!std::isfinite(d.limits.out_min) || !std::isfinite(d.limits.out_max) || !(d.limits.out_min < d.limits.out_max)) {
    throw InputError("limits", "`limits` must be finite with out_min < out_max");
  }
}

void validate_band_below_nyquist(double wh_rad_s, double ts_s) {
  const double nyquist_rad_s = std::numbers::pi / ts_s;
  if (wh_rad_s >= nyquist_rad_s) {
    throw design::InputError("band", fmt::format("`band`: upper edge wh = {} rad/s is at or beyond Nyquist pi/Ts = {:.6g} rad/s",
                                                 wh_rad_s, nyquist_rad_s));
  }
}

}  // namespace fopid::realize
