#pragma once
// The controller as it is deployed: sample time, arithmetic, discretisation, computation delay,
// Q31 scaling and command limits; and the one check of them that every user of these options
// (evaluate_discrete, DeployedEvaluator, the tuner's configuration, the command line) calls.
#include "common/hosted/deployment_profile.hpp"
#include "host/realize/discretize.hpp"
#include "host/realize/quantize.hpp"

namespace fopid::realize {

inline constexpr int kMaxDelaySamples = 100;
// 1 MHz: far beyond any AVR controller, and where a double still resolves the pole offsets.
inline constexpr double kMinSampleTime_s = 1e-6;

struct DiscreteOptions {
  double ts_s = 1e-3;
  Realization realization = Realization::float64;
  Method method = Method::tustin;
  double prewarp_rad_s = 0.0;
  double rolloff_rad_s = 0.0;  // <= 0: default_rolloff_rad_s(wh, Ts)
  int delay_samples = 1;
  Scaling scaling{};
  Limits limits{-10.0, 10.0};
  double step_horizon_s = 10.0;
  bool accuracy = true;  // compute the frequency-response deviations (skip in the tuner's loop)
};

// Throws hosted::InputError with field "ts_s" unless the sample time is finite and > 0.
void validate_sample_time(double ts_s);

// Throws hosted::InputError naming the field: ts_s (validate_sample_time), prewarp_rad_s and
// rolloff_rad_s (>= 0), delay_samples ([0, kMaxDelaySamples]), scaling.error_full_scale and
// scaling.command_full_scale (finite, > 0), limits (finite, out_min < out_max).
void validate(const DiscreteOptions& options);

// The deployed controller a profile describes (its Oustaloup order and band are the design core's
// and its derivative placement the controller application's concern); validated as below.
DiscreteOptions discrete_options_from(const hosted::DeploymentProfile& profile);

// Throws hosted::InputError with field "band" unless the approximation band ends below the
// Nyquist frequency pi/Ts, where the discretisation can still place its corners.
void validate_band_below_nyquist(double wh_rad_s, double ts_s);

}  // namespace fopid::realize
